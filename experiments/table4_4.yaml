# Thesis Table 4-4: time to escape a dead end (Figure 4-3) of wedge angle
# theta, turning-back repel. One robot starts in the entry corridor facing
# the dead end; the escape time is the analysis's: from its first obstacle
# confirmation inside the dead end until its true centre is 0.2 m away from
# where it was then. 2-minute trials: a robot still inside is censored
# ("never escaped", the thesis's NA).
#   swarm-gs sweep experiments/table4_4.yaml --out experiments/results/table4_4
trial: table4_4
arena:
  shape: dead_end
  theta_deg: 0
  mouth_width_m: 0.25
  depth_m: 0.30
  entry_length_m: 0.50
robots:
  - {id: epuck1, mode: sim, start: {x_m: -0.15, y_m: 0.0, yaw_deg: 0}}
mocap: {source: sim, rate_hz: 50}
controller:
  repel: turn_back
stop:
  duration_s: 120
sim:
  speed: max
  seed: 44
  errors: default
sweep:
  metric: escape
  reps: 20
  escape_distance_m: 0.2
  grid:
    arena.theta_deg: [0, 10, 20, 40, 60]
  thesis:                # Table 4-4, seconds (60 deg: NA, never escaped)
    - {at: [0], value: 5}
    - {at: [10], value: 5}
    - {at: [20], value: 35}
    - {at: [40], value: 62}
    - {at: [60], value: NA}
