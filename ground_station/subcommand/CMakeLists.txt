# swarm_subcommand: the interface every swarm-gs subcommand implements
# (subcommand.h), below the folders that implement one.
add_library(swarm_subcommand STATIC subcommand.cpp)
target_compile_options(swarm_subcommand PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_subcommand PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_subcommand PRIVATE CLI11::CLI11)

swarm_add_test(subcommand_test
  SOURCES subcommand_test.cpp
  LIBS swarm_subcommand CLI11::CLI11
  LABELS ground_station
)
