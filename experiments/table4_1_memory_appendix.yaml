# table4_1_memory.yaml with the appendix's boundary ban as the thesis's robot
# code has it (avoidbannedarea(): an escaped boundary point is banned within
# BOUNDARYDISTANCE 100 mm + radius, a fixed range; the text bans robot points
# only). The appendix's 100 mm also sets the boundary points' de-duplication
# and escape radius (robot_agent/README.md, items 3-4). Impact range then acts
# through the robot points and the repel step only, as in table4_1_memory's
# text rule, but among boundary bans. Otherwise as table4_1_memory.yaml.
#   swarm-gs sweep experiments/table4_1_memory_appendix.yaml --jobs 2 --out experiments/results/table4_1_memory_appendix
trial: table4_1_memory_appendix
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
  banned_repel_boundary: true   # the appendix's avoidbannedarea(): boundary points banned too,
  boundary_distance_mm: 100     # within its BOUNDARYDISTANCE 100 mm + radius, whatever the impact range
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
  thesis:                # Table 4-1, seconds (one real trial each)
    - {at: [100, 60], value: 423}
    - {at: [100, 120], value: 492}
    - {at: [100, 180], value: 523}
    - {at: [150, 60], value: 485}
    - {at: [150, 120], value: 593}
    - {at: [150, 180], value: 924}
    - {at: [200, 60], value: 565}
    - {at: [200, 120], value: 835}
    - {at: [200, 180], value: 648}
