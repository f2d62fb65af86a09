# Odometry calibration trial: a few minutes of the ordinary coverage walk,
# which is all the fit needs (straight runs of 7-50 cm and turns in place of
# 5-180 deg, dozens of each), with few robots in a roomy arena so that few
# runs end in a contact. Record it with motion-capture truth, then fit:
#   swarm-gs run experiments/calibrate.yaml
#   swarm-gs calibrate runs/<trial id>/log.db --out robots.yaml
# and use the file in later trials (`calibration: robots.yaml` in a spec, or
# `robot_agent --calibration robots.yaml` on each robot). With real robots:
# set each slot's mode to real (or leave auto), mocap.source to vicon
# (vicon_bridge/README.md), and run it once per odometry mode you use
# (controller.odometry: time, then encoder): a fit applies to one mode.
trial: calibrate
arena: {shape: rectangle, width_m: 1.5, height_m: 1.0}
robots:
  - {id: epuck1, mode: auto}
  - {id: epuck2, mode: auto}
  - {id: epuck3, mode: auto}
mocap:
  source: sim
  rate_hz: 100
controller:
  repel: turn_back
  odometry: time
stop:
  duration_s: 240        # ~70 straight runs and ~50 usable turns per robot
sim:
  time_factor: 20
  seed: 1
  errors: default
  robot_errors_seed: 2017  # simulated robots keep their drive errors from trial to trial, like real ones
discovery_timeout_s: 3
