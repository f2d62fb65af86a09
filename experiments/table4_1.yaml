# Thesis Table 4-1: time to 95 % coverage (T95) of five robots in the
# 1.5 m x 1 m arena, impact range {100, 150, 200} mm x memory time {1, 2, 3}
# min, turning-back repel. Each trial stops at 95 % coverage or after 30
# minutes of sim time (then T95 is censored: reported as "> 1800", never dropped).
# Coverage is on the coverable area (see the analysis note below and
# experiments/README.md, "Coverage").
#   swarm-gs sweep experiments/table4_1.yaml --reps 20 --out experiments/results/table4_1
trial: table4_1
arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}
robots:                  # start poses: seeded, uniform in the arena (a new draw per rep)
  - {id: epuck1, mode: sim}
  - {id: epuck2, mode: sim}
  - {id: epuck3, mode: sim}
  - {id: epuck4, mode: sim}
  - {id: epuck5, mode: sim}
mocap:
  source: sim
  rate_hz: 20            # truth for the coverage grid: bodies are swept between samples (5 mm apart)
controller:
  repel: turn_back
  turn_back_jitter_deg: 30
stop:
  coverage: 0.95
  duration_s: 1800       # censoring cap
sim:
  time_factor: max
  seed: 41
  errors: default
  lux: 310
analysis:
  # The IR threshold (200 = 3.5 cm) keeps every body ~3 cm off the walls, so a
  # 3 cm band (9.8 % of this arena) is never under a body: T95 and the stop
  # are on the arena minus that band (the default, spelled out).
  wall_clearance_mm: 30
sweep:
  metric: coverage
  reps: 20
  grid:
    controller.impact_range_mm: [100, 150, 200]
    controller.memory_time_min: [1, 2, 3]
  thesis:                # Table 4-1, seconds (one real trial each)
    - {at: [100, 1], value: 423}
    - {at: [100, 2], value: 492}
    - {at: [100, 3], value: 523}
    - {at: [150, 1], value: 485}
    - {at: [150, 2], value: 593}
    - {at: [150, 3], value: 924}
    - {at: [200, 1], value: 565}
    - {at: [200, 2], value: 835}
    - {at: [200, 3], value: 648}
