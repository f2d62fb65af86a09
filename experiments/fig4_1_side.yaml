# Thesis Figure 4-1 (one robot, 0.75 m x 1 m, 5 minutes): heading-concerning repel
# with and without Figure 2-2's rule that a detection at >= 90 deg from the
# heading (IR2, IR5) is not repelled (controller.heading_side_repel), beside
# turning back: isolates what that rule changes in the figure's comparison.
# Same seed and reps as fig4_1.yaml, so its rows are this sweep's rows.
#   swarm-gs sweep experiments/fig4_1_side.yaml --out experiments/results/fig4_1_side
trial: fig4_1_side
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
  grid:
    controller.repel: [turn_back, heading]
    controller.heading_side_repel: [false, true]
