# Thesis Figure 4-1: one robot in a 0.75 m x 1 m arena, turning back (left)
# vs heading-concerning (right) repel; coverage maps side by side (rep 0 of
# each) and coverage statistics over the reps. 5-minute trials.
#   swarm-gs sweep experiments/fig4_1.yaml --out experiments/results/fig4_1
trial: fig4_1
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
  metric: coverage
  reps: 20
  figure: coverage_maps
  grid:
    controller.repel: [turn_back, heading]
