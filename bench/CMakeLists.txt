# Benchmarks: each `./swarm bench NAME` runs bench/NAME.sh, which runs binaries
# built here and prints one key=value line per case. Benchmarks assert nothing.
# Each component appends its own target below.
