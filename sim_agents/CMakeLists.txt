# sim_agents: see README.md
