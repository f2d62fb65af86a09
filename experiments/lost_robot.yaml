# A trial that survives a dead robot (README "Running a trial"): three robots
# that must be real (here `robot_agent --body sim` processes whose bodies a
# `sim_agents --remote a,b,c` world simulates, standing in for e-pucks and the
# Vicon) and on_robot_lost: replace. Kill a robot agent mid-trial and a sim
# stand-in with its id goes on from its last pose and memory.
# Schema: ground_station/README.md.
trial: lost_robot
arena: {shape: rectangle, width_m: 1.0, height_m: 0.8}
robots:
  - {id: a, mode: real, start: {x_m: 0.2, y_m: 0.4, yaw_deg: 0}}
  - {id: b, mode: real, start: {x_m: 0.8, y_m: 0.4, yaw_deg: 180}}
  - {id: c, mode: real, start: {x_m: 0.5, y_m: 0.2, yaw_deg: 90}}
stop: {duration_s: 120}
sim: {time_factor: 1, seed: 7}
on_robot_lost: replace   # the default; continue | abort
discovery_timeout_s: 20
