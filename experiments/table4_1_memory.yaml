# Why Table 4-1's T95 barely moves with impact range: impact range acts on
# coverage through the banned areas (a remembered point repels the robot
# within impact range + radius) and the repel step (the robot moves the
# impact range after each repel). This sweep counts, per trial, what the
# memory did until T95 (metric: memory; the robots' own events: points
# stored, banned repels against obstacle repels) and varies how much banning
# there is, independently of impact range:
#   controller.memory_time_s 0.01 = memory off: a robot point is forgotten
#     10 ms after the robot leaves it, so no banned repel from robot points
#     (impact range then changes only the repel step);
#     60 / 120 / 180 = Table 4-1's 1 / 2 / 3 min;
#   controller.banned_repel_boundary true = boundary points are banned too
#     (the appendix's avoidbannedarea(); they never expire), within the
#     same impact range + radius (boundary_distance_m 0).
# With banned_repel_boundary false and 60-180 s these are table4_1.yaml's
# trials exactly (same base seed, same spec: common random numbers).
#   swarm-gs sweep experiments/table4_1_memory.yaml --jobs 2 --out experiments/results/table4_1_memory
trial: table4_1_memory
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
  metric: memory
  reps: 20
  grid:
    controller.impact_range_mm: [100, 150, 200]
    controller.memory_time_s: [0.01, 60, 120, 180]
    controller.banned_repel_boundary: [false, true]
  thesis:                # Table 4-1, seconds (one real trial each), beside both rules
    - {at: [100, 60, false], value: 423}
    - {at: [100, 120, false], value: 492}
    - {at: [100, 180, false], value: 523}
    - {at: [150, 60, false], value: 485}
    - {at: [150, 120, false], value: 593}
    - {at: [150, 180, false], value: 924}
    - {at: [200, 60, false], value: 565}
    - {at: [200, 120, false], value: 835}
    - {at: [200, 180, false], value: 648}
    - {at: [100, 60, true], value: 423}
    - {at: [100, 120, true], value: 492}
    - {at: [100, 180, true], value: 523}
    - {at: [150, 60, true], value: 485}
    - {at: [150, 120, true], value: 593}
    - {at: [150, 180, true], value: 924}
    - {at: [200, 60, true], value: 565}
    - {at: [200, 120, true], value: 835}
    - {at: [200, 180, true], value: 648}
