# Example subject map for vicon_bridge --map FILE.yaml.
# Left: the object name as typed in Vicon Tracker. Right: the subject name
# published on mocap/pose, which must equal the robot slot's mocap_subject in
# the trial spec (default: the robot id).
subjects:
  epuck11: epuck-11
  epuck12: epuck-12
  epuck13: epuck-13
# Publish subjects that are not listed above under their Tracker name too.
pass_unmapped: false
