-- swarm harness trial log: one SQLite file per trial (WAL mode).
--
-- Schema version 3 (PRAGMA user_version = 3). The recorder (swarm_log,
-- ground_station/log/) creates exactly this; readers (report, dashboard, a
-- user's sqlite3 or pandas) may rely on every table and column below. Later
-- versions only ADD tables and columns; a reader checks user_version >= 1
-- and reads a column added later only from logs that have it.
--
-- Versions
--   1  the tables below without agent_kinds and the columns marked "(v3)"
--   2  agent_kinds
--   3  status.instance_id, agents.instance_id, trial.missing_trial_stop. A
--      recorder continuing an older log (swarm-gs record --resume) adds
--      what it lacks (NULL in the rows written before).
--
-- Conventions
--   * Units are in column names: _m metres, _rad radians, _s seconds, _ns
--     integer nanoseconds. Frames: robot poses (telemetry, events) are in the
--     robot's own dead-reckoned "odom" frame (origin and zero heading where it
--     stood at START); mocap poses are in the mocap (arena) frame.
--   * t_ns is the SOURCE's time: robot clock since START for telemetry/events/
--     status (the sim clock in a simulated trial, so it runs at the speed
--     factor), the mocap clock for mocap. No shared clock is assumed.
--   * recv_ns is the RECORDER's time: CLOCK_REALTIME, ns since the Unix epoch,
--     taken when the sample reached the ground station.
--   * src_ns is the DDS source timestamp (the writer host's wall clock, ns since
--     the epoch) where the middleware gives one, else 0.
--   * Enumerations are stored as TEXT, the IDL enumerator without its prefix:
--     fsm_state 'MOVING', events.kind 'POINT_STORED', obstacle_kind 'ROBOT'.
--   * Every table has an INTEGER PRIMARY KEY `id` (the rowid) that only grows,
--     so a live reader can poll "WHERE id > last_id".
--   * Indexes (telemetry_robot_t, mocap_subject_t, events_robot_t on
--     (robot_id|subject, t_ns)) are created when the recorder closes the log:
--     maintaining them during the trial would halve the ingest rate, and live
--     readers poll by id. A log whose recorder was killed has none (queries
--     still work, just slower; `swarm-gs report` does not need them).
--   * Rows become visible in batched transactions committed at most 100 ms
--     after the sample arrived. A killed recorder loses at most the last
--     uncommitted batch; everything committed stays readable.

-- One row: the trial this log belongs to.
CREATE TABLE IF NOT EXISTS trial (
  id            INTEGER PRIMARY KEY,
  trial_id      TEXT NOT NULL UNIQUE,  -- e.g. 'demo-20261213-112900'
  spec_path     TEXT,                  -- path of the YAML spec as given, '' when recorded without a spec
  spec_text     TEXT,                  -- full YAML text of the spec
  params_json   TEXT,                  -- controller parameters sent with START, SI units (see trial_params)
  seed          INTEGER,               -- trial seed sent with START
  dds_vendor    TEXT,                  -- ground station's vendor: 'fastdds' | 'cyclonedds'
  domain_id     INTEGER,
  sim_speed     REAL,                  -- sim speed factor (0 = as fast as possible), NULL if no sim
  duration_s    REAL,                  -- planned maximum duration, 0 = none
  stop_coverage REAL,                  -- stop when coverage >= this, NULL = none
  arena_json    TEXT,                  -- {"outer":[[x,y],...],"holes":[[[x,y],...]]} mocap frame, metres
  x_min_m REAL, y_min_m REAL, x_max_m REAL, y_max_m REAL,  -- arena bounding box, mocap frame
  created_ns    INTEGER NOT NULL,      -- recorder clock when the log was created
  start_ns      INTEGER,               -- recorder clock when START was sent (or first seen), NULL before
  stop_ns       INTEGER,               -- recorder clock when the trial ended, NULL while running / after a crash
  stop_reason   TEXT,                  -- 'duration' | 'coverage' | 'finished' | 'interrupted' | 'agent_lost' | 'error' | 'external'
  missing_trial_stop TEXT              -- (v3) robots whose TRIAL_STOP event was not in when the recorder
                                       -- closed the log after waiting 5 s (comma-separated; their last
                                       -- events may be missing), NULL when every one was in
);

-- The arena polygon, mocap frame: polygon 0 is the outer boundary
-- (counter-clockwise), 1.. are inner obstacles; vertices in order.
CREATE TABLE IF NOT EXISTS arena (
  id      INTEGER PRIMARY KEY,
  polygon INTEGER NOT NULL,
  vertex  INTEGER NOT NULL,
  x_m     REAL NOT NULL,
  y_m     REAL NOT NULL
);

-- Controller parameters of the trial, one row per field of
-- swarm::msg::ControllerParams (SI units, names as in the IDL).
CREATE TABLE IF NOT EXISTS trial_params (
  id    INTEGER PRIMARY KEY,
  name  TEXT NOT NULL UNIQUE,          -- e.g. 'impact_range_m'
  value TEXT NOT NULL                  -- number as text, or enumerator name ('TURN_BACK')
);

-- One row per robot slot / agent seen (updated in place as the agent changes).
CREATE TABLE IF NOT EXISTS agents (
  id            INTEGER PRIMARY KEY,
  robot_id      TEXT NOT NULL UNIQUE,
  kind          TEXT,                  -- 'REAL' | 'SIM' as the agent reports it, NULL if never seen
  dds_vendor    TEXT,                  -- the agent's vendor
  mocap_subject TEXT,                  -- mocap subject carrying this robot's markers
  slot          TEXT,                  -- spec slot: 'real' | 'sim' | 'auto', NULL if not in the spec
  host          TEXT,
  instance_id   INTEGER,               -- (v3) the agent process's random id (AgentStatus.instance_id), last seen
  state         TEXT,                  -- last AgentStatus state: 'IDLE' 'READY' 'RUNNING' 'FINISHED' 'FAULT' 'LOST'
  t_ns          INTEGER,               -- agent clock of the last status
  recv_ns       INTEGER,               -- recorder clock of the last status
  first_seen_ns INTEGER,               -- recorder clock
  last_seen_ns  INTEGER                -- recorder clock
);

-- Every AgentStatus sample (history; agents holds the latest).
-- Who each robot id was over the trial (schema 2): a row per robot at START,
-- and one per hand-over to a sim stand-in (on_robot_lost: replace), which
-- also writes a HANDOVER event. From t_ns on, the robot is `kind` and its
-- truth is `mocap_subject`'s (a stand-in publishes under '<subject>.standin'
-- while the dead body may still be seen under the old subject).
CREATE TABLE IF NOT EXISTS agent_kinds (
  id            INTEGER PRIMARY KEY,
  robot_id      TEXT NOT NULL,
  kind          TEXT NOT NULL,         -- 'REAL' | 'SIM' from t_ns on
  mocap_subject TEXT NOT NULL,         -- the subject carrying its truth from t_ns on
  t_ns          INTEGER NOT NULL,      -- trial time of the change: ns since start_ns, recorder clock (0 at START)
  recv_ns       INTEGER NOT NULL,      -- recorder clock
  reason        TEXT                   -- 'start' | 'agent lost' | 'sim_agents died'
);

CREATE TABLE IF NOT EXISTS status (
  id        INTEGER PRIMARY KEY,
  robot_id  TEXT NOT NULL,
  kind      TEXT NOT NULL,
  state     TEXT NOT NULL,
  trial_id  TEXT,
  dds_vendor TEXT,
  mocap_subject TEXT,
  host      TEXT,
  t_ns      INTEGER NOT NULL,
  recv_ns   INTEGER NOT NULL,
  src_ns    INTEGER NOT NULL,
  overruns  INTEGER NOT NULL,
  message   TEXT,
  instance_id INTEGER                  -- (v3) random per agent process start, 0 = not set by the agent
);

-- swarm/telemetry: the robot's dead-reckoned pose and controller state.
CREATE TABLE IF NOT EXISTS telemetry (
  id        INTEGER PRIMARY KEY,
  robot_id  TEXT NOT NULL,
  trial_id  TEXT,
  seq       INTEGER NOT NULL,          -- per robot, +1 per sample
  t_ns      INTEGER NOT NULL,          -- robot clock since START
  recv_ns   INTEGER NOT NULL,
  src_ns    INTEGER NOT NULL,
  x_m       REAL NOT NULL,             -- odom frame
  y_m       REAL NOT NULL,
  yaw_rad   REAL NOT NULL,
  fsm_state TEXT NOT NULL,             -- 'CHOOSE_ANGLE' 'TURNING' 'CHOOSE_STEP' 'MOVING' 'DEBOUNCE'
                                       -- 'FACE_OBSTACLE' 'CAMERA_WAIT' 'REPEL_TURN' 'REPEL_MOVE' 'STOPPED'
  ir0 INTEGER, ir1 INTEGER, ir2 INTEGER, ir3 INTEGER,   -- raw IR, index = e-puck sensor number
  ir4 INTEGER, ir5 INTEGER, ir6 INTEGER, ir7 INTEGER,
  wheel_left_m_s  REAL,
  wheel_right_m_s REAL,
  memory_size     INTEGER,
  memory_robot    INTEGER,
  memory_boundary INTEGER,
  odom_distance_m REAL,
  overruns        INTEGER,
  tick            INTEGER
);

-- mocap/pose: ground truth from the Vicon bridge or the simulator.
CREATE TABLE IF NOT EXISTS mocap (
  id       INTEGER PRIMARY KEY,
  subject  TEXT NOT NULL,
  frame    INTEGER NOT NULL,           -- mocap frame number
  t_ns     INTEGER NOT NULL,           -- mocap clock
  recv_ns  INTEGER NOT NULL,
  src_ns   INTEGER NOT NULL,
  x_m      REAL NOT NULL,              -- mocap (arena) frame
  y_m      REAL NOT NULL,
  z_m      REAL NOT NULL,
  yaw_rad  REAL NOT NULL,              -- heading about +z from the quaternion, [-pi, pi]
  occluded INTEGER NOT NULL,           -- 1: pose not valid (x/y/z/yaw/quaternion meaningless)
  qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL, qw REAL NOT NULL
);

-- swarm/events: controller events, plus AGENT_LOST and HANDOVER rows written
-- by the ground station itself (seq 0, t_ns = ns since the trial's start_ns on
-- the recorder clock; a HANDOVER's detail is JSON: from, to, reason,
-- subject_before, subject_after, t_ns (the stand-in's clock), seed, pose_W,
-- pose_odom, memory).
-- A robot's event is here once per (robot_id, trial_id, seq), however often
-- the transient-local topic delivered it, and only events of the log's trial.
CREATE TABLE IF NOT EXISTS events (
  id        INTEGER PRIMARY KEY,
  robot_id  TEXT NOT NULL,
  trial_id  TEXT,
  seq       INTEGER NOT NULL,
  t_ns      INTEGER NOT NULL,
  recv_ns   INTEGER NOT NULL,
  src_ns    INTEGER NOT NULL,
  kind      TEXT NOT NULL,             -- 'OBSTACLE_CONFIRMED' 'CAMERA_RESULT' 'POINT_STORED' 'POINT_DUPLICATE'
                                       -- 'POINT_ESCAPED' 'POINT_FORGOTTEN' 'REPEL_OBSTACLE' 'REPEL_BANNED'
                                       -- 'TRIAL_START' 'TRIAL_STOP' 'AGENT_LOST' 'FAULT' 'HANDOVER'
  x_m       REAL,                      -- robot pose at the event, odom frame
  y_m       REAL,
  yaw_rad   REAL,
  point_x_m REAL,                      -- collision point, odom frame
  point_y_m REAL,
  obstacle_kind TEXT,                  -- 'UNKNOWN' 'ROBOT' 'BOUNDARY'
  camera_class  TEXT,                  -- 'NONE' 'ROBOT' 'BOUNDARY' 'NEITHER'
  sensor    INTEGER,                   -- IR sensor 0-7, -1 none
  angle_rad REAL,
  memory_size INTEGER,
  detail    TEXT
);

-- swarm/trial: every TrialCommand sent or seen.
CREATE TABLE IF NOT EXISTS commands (
  id          INTEGER PRIMARY KEY,
  trial_id    TEXT NOT NULL,
  action      TEXT NOT NULL,           -- 'PREPARE' 'START' 'STOP' 'ABORT'
  seq         INTEGER NOT NULL,
  t_ns        INTEGER NOT NULL,        -- ground station wall clock in the command
  recv_ns     INTEGER NOT NULL,
  robot_ids   TEXT,                    -- comma-separated
  seed        INTEGER,
  duration_s  REAL,
  params_json TEXT
);

-- Coverage series C(t): from the live monitor ('live') or the report ('report').
CREATE TABLE IF NOT EXISTS coverage (
  id       INTEGER PRIMARY KEY,
  source   TEXT NOT NULL,              -- 'live' | 'report'
  t_s      REAL NOT NULL,              -- trial time (s since START on the truth clock)
  coverage REAL NOT NULL,              -- fraction of arena cells covered, [0, 1]
  recv_ns  INTEGER NOT NULL            -- recorder clock when computed
);

-- Per-robot alignment of dead reckoning to truth (docs/design.md section 9, "Analysis definitions").
CREATE TABLE IF NOT EXISTS alignment (
  id             INTEGER PRIMARY KEY,
  robot_id       TEXT NOT NULL,
  source         TEXT NOT NULL,        -- 'live' | 'report'
  scale          REAL,                 -- Sim(2) s in odom ~ s R truth + t
  extent_ratio_x REAL,
  extent_ratio_y REAL,
  ate_rmse_m     REAL,                 -- after the SE(2) fit
  drift_per_m    REAL,
  pairs          INTEGER,              -- associated samples used
  recv_ns        INTEGER NOT NULL
);

-- Any other scalar result: name/value, optionally per robot.
CREATE TABLE IF NOT EXISTS metrics (
  id       INTEGER PRIMARY KEY,
  name     TEXT NOT NULL,              -- e.g. 't95_s', 'coverage_final'
  robot_id TEXT,                       -- NULL for trial-wide metrics
  value    REAL,
  recv_ns  INTEGER NOT NULL
);

-- Recorder health, one row per topic, updated at every commit.
CREATE TABLE IF NOT EXISTS recorder_stats (
  id        INTEGER PRIMARY KEY,
  topic     TEXT NOT NULL UNIQUE,      -- DDS topic name
  received  INTEGER NOT NULL,          -- samples handed to the recorder
  written   INTEGER NOT NULL,          -- rows committed
  malformed INTEGER NOT NULL,          -- rejected whole (empty key, non-finite number, ...): never half written
  recv_ns   INTEGER NOT NULL
);

-- @indexes (executed at close; see the conventions above)
CREATE INDEX IF NOT EXISTS telemetry_robot_t ON telemetry(robot_id, t_ns);
CREATE INDEX IF NOT EXISTS mocap_subject_t ON mocap(subject, t_ns);
CREATE INDEX IF NOT EXISTS events_robot_t ON events(robot_id, t_ns);
