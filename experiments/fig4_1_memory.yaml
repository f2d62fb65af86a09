# Thesis Figure 4-1's trials (fig4_1_side.yaml: one robot, 0.75 m x 1 m, 5
# minutes, same seed and reps, so the same trials) measured by what the
# controller did: obstacle repels, banned repels and stored points per method
# and side rule (metric memory). Does heading-concerning cover less because it
# meets more obstacles?
#   swarm-gs sweep experiments/fig4_1_memory.yaml --jobs 2 --out experiments/results/fig4_1_memory
trial: fig4_1_memory
arena: {shape: rectangle, width_m: 0.75, height_m: 1.0}
robots:
  - {id: epuck1, mode: sim}
mocap: {source: sim, rate_hz: 20}
stop:
  duration_s: 300
sim:
  time_factor: max
  seed: 45
  errors: default
sweep:
  metric: memory
  reps: 20
  grid:
    controller.repel: [turn_back, heading]
    controller.heading_side_repel: [false, true]
