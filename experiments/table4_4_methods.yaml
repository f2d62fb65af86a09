# Thesis Table 4-4 at theta = 60 deg (the thesis's "never escaped", NA) with
# the thesis robot's IR response, the escape rule off: is there a repel method
# or debounce under which the 60 deg corner traps the robot? Swept: the four
# planned repel methods x the text's and the appendix's debounce. Otherwise as
# table4_4.yaml (same seed, so turn_back / text is its 60 deg, thesis, off cell).
#   swarm-gs sweep experiments/table4_4_methods.yaml --jobs 2 --out experiments/results/table4_4_methods
trial: table4_4_methods
arena:
  shape: dead_end
  theta_deg: 60
  wall_length_m: 1.0
  back_m: 0.5
robots:
  - {id: epuck1, mode: sim, start: {x_m: -0.35, y_m: 0.0, yaw_deg: 0}}
mocap: {source: sim, rate_hz: 50}
controller:
  repel: turn_back
  dead_end_escape: "off"
stop:
  duration_s: 120
sim:
  time_factor: max
  seed: 44
  errors: default
  ir_profile: thesis
sweep:
  metric: escape
  reps: 20
  escape_distance_m: 0.2
  grid:
    controller.repel: [turn_back, heading, sensor_table, random_range]
    controller.debounce: [text, appendix]
