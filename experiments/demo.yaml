# The default trial (./swarm demo): five robots, each real if an agent claims
# its id within the discovery timeout, else simulated, in the thesis's
# 1.5 m x 1 m arena with the thesis's controller defaults. Stops at 95 %
# coverage or after 15 minutes of trial time; the sim runs 20x real time.
# Schema: ground_station/README.md.
trial: demo
arena:
  shape: rectangle
  width_m: 1.5
  height_m: 1.0
robots:
  - {id: epuck1, mode: auto}
  - {id: epuck2, mode: auto}
  - {id: epuck3, mode: auto}
  - {id: epuck4, mode: auto}
  - {id: epuck5, mode: auto}
mocap:
  source: sim
  rate_hz: 100
controller:            # thesis defaults, spelled out (leaving them out gives the same values)
  rho: 0.97
  dead_band_deg: 5
  step_lambda_mm: 150
  step_min_mm: 70
  step_max_mm: 500
  turn_rate_deg_s: 100   # 1 deg per 10 ms tick
  speed_mm_s: 100        # 1 mm per 10 ms tick
  ir_threshold: 200
  debounce_ticks: 4
  impact_range_mm: 150
  memory_time_s: 120
  repel: turn_back
  turn_back_jitter_deg: 30
  odometry: time
stop:
  coverage: 0.95
  duration_s: 900
sim:
  time_factor: 20
  seed: 1
  errors: default
  lux: 310
dds:
  vendor: fastdds
  domain: 0
discovery_timeout_s: 3
