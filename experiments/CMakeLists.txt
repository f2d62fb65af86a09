# experiments: see README.md
