# Thesis Table 4-1's middle cell (impact range 150 mm, memory time 2 min,
# thesis 593 s) under the thesis robot's conditions and with the dead-end
# escape rule: the IR profile (webots table, the thesis robot's response),
# the camera's request-to-answer time (100 ms, and 400 ms: a blocking capture
# on the e-puck's Linux board, which the thesis does not time; our choice),
# and controller.dead_end_escape {off, retreat} (the escape rule must not cost
# Table 4-1 more than 5 % of T95). Otherwise as table4_1.yaml.
#   swarm-gs sweep experiments/table4_1_variants.yaml --jobs 1 --out experiments/results/table4_1_variants
trial: table4_1_variants
arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}
robots:
  - {id: epuck1, mode: sim}
  - {id: epuck2, mode: sim}
  - {id: epuck3, mode: sim}
  - {id: epuck4, mode: sim}
  - {id: epuck5, mode: sim}
mocap:
  source: sim
  rate_hz: 20
controller:
  repel: turn_back
  turn_back_jitter_deg: 30
  impact_range_mm: 150
  memory_time_min: 2
  camera_timeout_ticks: 100   # 1 s: longer than the slowest camera answer swept
stop:
  coverage: 0.95
  duration_s: 1800
sim:
  time_factor: max
  seed: 41
  errors: default
  lux: 310
analysis:
  wall_clearance_mm: 30
sweep:
  metric: coverage
  reps: 20
  grid:
    sim.ir_profile: [webots, thesis]
    sim.camera_latency_ms: [100, 400]
    controller.dead_end_escape: ["off", retreat]
  thesis:
    - {at: [thesis, 400, "off"], value: 593}
