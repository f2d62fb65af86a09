# Thesis Table 4-1's middle cell (impact range 150 mm, memory time 2 min,
# thesis 593 s) with the thesis robot's IR response (sim.ir_profile: thesis)
# and a 400 ms camera, against the band along the walls that coverage leaves
# out (analysis.wall_clearance_mm). The thesis profile detects a wall from
# about 6 cm, so its bodies stay farther off the walls than the webots
# table's (centre >= 88 mm from a wall in 99 % of samples, against the 30 mm
# band of table4_1.yaml): with 30 mm its coverage levels off at 91.5 % and
# T95 is never reached (table4_1_variants). This sweep measures how T95 of
# the thesis-like robot depends on that band. Otherwise as table4_1.yaml.
#   swarm-gs sweep experiments/table4_1_band.yaml --jobs 1 --out experiments/results/table4_1_band
trial: table4_1_band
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
  speed: max
  seed: 41
  errors: default
  lux: 310
  ir_profile: thesis
  camera_latency_ms: 400
analysis:
  wall_clearance_mm: 30
sweep:
  metric: coverage
  reps: 20
  grid:
    analysis.wall_clearance_mm: [40, 50, 60, 70]
  thesis:
    - {at: [40], value: 593}
    - {at: [50], value: 593}
    - {at: [60], value: 593}
    - {at: [70], value: 593}
