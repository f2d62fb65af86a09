# Thesis Table 4-3: error ratio of self-scale (the robot's believed arena
# extent / the true one, per axis, and their product) with 1 to 5 robots in a
# 0.75 m x 1 m arena, with the thesis's time-based odometry, and the same with
# encoder odometry (the thesis's future work). 8-minute trials (as the
# simulator's calibration, sim_agents/README.md).
#   swarm-gs sweep experiments/table4_3.yaml --out experiments/results/table4_3
trial: table4_3
arena: {shape: rectangle, width_m: 0.75, height_m: 1.0}
robots:
  - {id: epuck1, mode: sim}
  - {id: epuck2, mode: sim}
  - {id: epuck3, mode: sim}
  - {id: epuck4, mode: sim}
  - {id: epuck5, mode: sim}
mocap: {source: sim, rate_hz: 20}
controller:
  repel: turn_back
stop:
  duration_s: 480
sim:
  time_factor: max
  seed: 43
  errors: default
sweep:
  metric: self_scale
  reps: 20
  grid:
    robots.count: [1, 2, 3, 4, 5]
    controller.odometry: [time, encoder]
  thesis:                # Table 4-3, x * y extent ratio in % (time-based odometry only)
    - {at: [1, time], value: 243}
    - {at: [2, time], value: 243}
    - {at: [3, time], value: 272}
    - {at: [4, time], value: 204}
    - {at: [5, time], value: 185}
