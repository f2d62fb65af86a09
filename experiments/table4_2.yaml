# Thesis Table 4-2: misrecognition of the boundary at 310 and 147 lux, one
# robot doing normal area coverage for 8 minutes. A boundary collision is
# misrecognised when the camera's answer makes the controller take it for a
# robot (judged against truth: no other robot within 15 cm).
#   swarm-gs sweep experiments/table4_2.yaml --out experiments/results/table4_2
trial: table4_2
arena: {shape: rectangle, width_m: 0.75, height_m: 1.0}   # the thesis's single-robot arena (4.1.1)
robots:
  - {id: epuck1, mode: sim}
mocap: {source: sim, rate_hz: 50}
controller:
  repel: turn_back
stop:
  duration_s: 480
sim:
  time_factor: max
  seed: 42
  errors: default
sweep:
  metric: misrecognition
  reps: 20
  grid:
    sim.lux: [310, 147]
  thesis:                # Table 4-2: median of its 5 experiments, % (pooled: 27/92 = 29.3 %, 55/119 = 46.2 %)
    - {at: [310], value: 22}
    - {at: [147], value: 53}
