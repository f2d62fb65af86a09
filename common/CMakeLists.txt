# swarm_common: the leaf of the layers (docs/design.md section 3): small
# helpers every folder may use (clocks, logging set-up, clean shutdown on
# signals with its deadline, waiting for child processes, the JSON text
# writer). It includes nothing of the project's but idl/.
add_library(swarm_common STATIC logging.cpp signals.cpp child_process.cpp)
target_compile_options(swarm_common PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_common PUBLIC swarm::spdlog)

# The one JSON text writer (report, dashboard, the spec's params_json).
add_library(swarm_json STATIC json_writer.cpp)
target_compile_options(swarm_json PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_json PUBLIC ${PROJECT_SOURCE_DIR})

swarm_add_test(swarm_common_test
  SOURCES logging_test.cpp signals_test.cpp clock_test.cpp json_writer_test.cpp child_process_test.cpp
          strings_test.cpp
  LIBS swarm_common swarm_json
  LABELS common)
if(SWARM_BUILD_TESTS)
  # The process the shutdown-deadline tests stop.
  add_executable(shutdown_deadline_child shutdown_deadline_child.cpp)
  target_compile_options(shutdown_deadline_child PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(shutdown_deadline_child PRIVATE swarm_common)
  target_compile_definitions(swarm_common_test PRIVATE
    SHUTDOWN_DEADLINE_CHILD="$<TARGET_FILE:shutdown_deadline_child>")
  add_dependencies(swarm_common_test shutdown_deadline_child)
  # Under qemu-user (cross builds) a test cannot start another target program
  # (no binfmt handler in a container) nor see a failed exec (qemu runs
  # posix_spawn's vfork as a fork): those tests skip there, saying so.
  if(CMAKE_CROSSCOMPILING)
    target_compile_definitions(swarm_common_test PRIVATE SWARM_TEST_UNDER_QEMU_USER=1)
  endif()
endif()

# swarm_build_version: BuildVersion() (build_version.h), regenerated at every
# build from git (cmake/BuildVersion.cmake), rewritten only when it changes.
set(swarm_build_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_version.cpp)
add_custom_target(swarm_build_version_gen
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${PROJECT_SOURCE_DIR} -DOUT=${swarm_build_version_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/BuildVersion.cmake
  BYPRODUCTS ${swarm_build_version_cpp}
  VERBATIM)
add_library(swarm_build_version STATIC ${swarm_build_version_cpp})
add_dependencies(swarm_build_version swarm_build_version_gen)
target_include_directories(swarm_build_version PUBLIC ${PROJECT_SOURCE_DIR})
