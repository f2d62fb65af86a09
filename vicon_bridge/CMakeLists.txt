# vicon_bridge: see README.md
