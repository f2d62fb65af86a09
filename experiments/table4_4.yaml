# Thesis Table 4-4: time to escape a dead end (Figure 4-3) of angle theta,
# turning-back repel. The dead end as the thesis builds it: a corner whose two
# long walls are each tilted theta from a flat end wall (opening 180 - 2 theta;
# at theta = 0 the robot meets "an obstacle ahead"), no corridor. One robot
# starts 0.35 m before the corner facing it; the escape time is the
# analysis's: from its first obstacle confirmation within 0.35 m of the corner
# until its true centre is 0.2 m away from where it was then. 2-minute trials:
# a robot still there is censored ("never escaped", the thesis's NA).
# Swept beside theta: the IR profile (the webots table, and the thesis robot's
# response, cones, light and spikes) and the dead-end escape rule (off: the
# thesis's controller; retreat: the escape rule of robot_agent/README.md).
#   swarm-gs sweep experiments/table4_4.yaml --jobs 1 --out experiments/results/table4_4
# The earlier wedge behind a 0.25 m corridor is `arena.variant: wedge`.
trial: table4_4
arena:
  shape: dead_end
  theta_deg: 0
  wall_length_m: 1.0
  back_m: 0.5
robots:
  - {id: epuck1, mode: sim, start: {x_m: -0.35, y_m: 0.0, yaw_deg: 0}}
mocap: {source: sim, rate_hz: 50}
controller:
  repel: turn_back
stop:
  duration_s: 120
sim:
  time_factor: max
  seed: 44
  errors: default
sweep:
  metric: escape
  reps: 20
  escape_distance_m: 0.2
  grid:
    arena.theta_deg: [0, 10, 20, 40, 60]
    sim.ir_profile: [webots, thesis]
    controller.dead_end_escape: ["off", retreat]
  thesis:                # Table 4-4, seconds (60 deg: NA, never escaped): its robot, its controller
    - {at: [0, thesis, "off"], value: 5}
    - {at: [10, thesis, "off"], value: 5}
    - {at: [20, thesis, "off"], value: 35}
    - {at: [40, thesis, "off"], value: 62}
    - {at: [60, thesis, "off"], value: NA}
