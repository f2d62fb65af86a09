# robot_agent: see README.md
