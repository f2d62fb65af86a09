# ground_station: see README.md
