cmake_minimum_required(VERSION 3.22)
project(swarm_harness VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWARM_WITH_FASTDDS "Build the Fast DDS backend" ON)
option(SWARM_WITH_CYCLONEDDS "Build the Cyclone DDS backend" ON)
option(SWARM_BUILD_TESTS "Build the tests" ON)
option(SWARM_BUILD_BENCH "Build the benchmarks" ON)
option(SWARM_SANITIZE "Build the sanitizer test targets (ASan+UBSan)" ON)
# What the robot runs: robot_agent and the libraries below it (DDS, common,
# controller, bodies, camera) and their tests; no simulator, ground station,
# Vicon bridge, benchmarks, Eigen or SQLite. The cross builds use it
# (`./swarm cross`, cmake/toolchain-arm-linux.cmake).
option(SWARM_ROBOT_ONLY "Build only robot_agent and what it needs" OFF)
if(SWARM_ROBOT_ONLY)
  set(SWARM_BUILD_BENCH OFF)
endif()

# Warnings as errors for project code only (generated code gets its own flags).
set(SWARM_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)

# Every project header is included from the repository root
#   #include "robot_agent/controller/controller.h"
# through the include directory of the bottom libraries (swarm_wire,
# swarm_common), so a target sees the project's headers only by linking the
# project's libraries. Which folder may include which is cmake/layers.txt,
# checked at every build (cmake/LayeringCheck.cmake).

if(NOT SWARM_ROBOT_ONLY)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(SQLite3 REQUIRED)
endif()
find_package(spdlog REQUIRED)
# swarm::spdlog: the robot's build compiles the few spdlog functions it uses
# into the agent (header-only); the shared libspdlog would be ~0.5 MB of an
# idle agent's resident memory (robot_agent/README_hardware.md, Footprint).
add_library(swarm_spdlog INTERFACE)
add_library(swarm::spdlog ALIAS swarm_spdlog)
if(SWARM_ROBOT_ONLY)
  target_link_libraries(swarm_spdlog INTERFACE spdlog::spdlog_header_only)
else()
  target_link_libraries(swarm_spdlog INTERFACE spdlog::spdlog)
endif()
include(cmake/FindYamlCppTarget.cmake)  # yaml-cpp's config, or its library alone (cross builds)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
include(cmake/OpenCVParts.cmake)  # Debian's per-module OpenCV packages ship no CMake config

if(SWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# swarm_add_test(NAME SOURCES... LIBS ... [LABELS label] [TIMEOUT s]): one gtest
# binary, each test a ctest entry. One label: CMake 3.25's gtest_discover_tests
# flattens a list value into separate words. Every entry has a TIMEOUT (default 120 s: the
# slowest gtest takes ~25 s on 2 loaded cores), so a hung test costs minutes,
# not ctest's 600 s per run.
function(swarm_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT AND CMAKE_CROSSCOMPILING)
    set(ARG_TIMEOUT 600)  # under qemu: the slowest takes ~65 s on 2 loaded cores
  elseif(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT SWARM_BUILD_TESTS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# The layer rule (cmake/layers.txt), checked at every build and by ctest;
# the second test shows that the check rejects an upward include.
add_custom_target(layering_check ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/LayeringCheck.cmake
  COMMENT "layering check (cmake/layers.txt)"
  VERBATIM)
if(SWARM_BUILD_TESTS)
  add_test(NAME layering_check
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/LayeringCheck.cmake)
  set(_layering_fixture ${PROJECT_SOURCE_DIR}/cmake/layering_testdata)
  add_test(NAME layering_check_rejects_an_upward_include
    COMMAND ${CMAKE_COMMAND} -DROOT=${_layering_fixture} -DLAYERS=${_layering_fixture}/layers.txt
            -P ${PROJECT_SOURCE_DIR}/cmake/LayeringCheck.cmake)
  set_tests_properties(layering_check layering_check_rejects_an_upward_include PROPERTIES LABELS layering TIMEOUT 60)
  set_tests_properties(layering_check_rejects_an_upward_include PROPERTIES
    PASS_REGULAR_EXPRESSION "low/a.h includes \"high/b.h\": low may not include high")
endif()

# Bottom to top, as cmake/layers.txt orders the folders.
add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(swarm_dds)
add_subdirectory(robot_agent)
if(NOT SWARM_ROBOT_ONLY)
  add_subdirectory(analysis)
  add_subdirectory(sim_agents)
  add_subdirectory(vicon_bridge)
  add_subdirectory(spec)
  add_subdirectory(sim_agents/app)
  add_subdirectory(ground_station)
  add_subdirectory(experiments)
  add_subdirectory(tools/vlab)
endif()

# Link-time optimisation of the controller, the agent core and the simulated
# world: their per-tick calls cross these libraries (world -> agent ->
# controller), and inlining across them made the simulator ~9 % faster
# (sim_agents/README.md "Performance"). Executables that link them run the
# LTO step for this code only; the rest of the project is compiled normally.
option(SWARM_LTO "Link-time optimisation of the controller and simulator libraries (Release)" ON)
if(SWARM_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT swarm_ipo OUTPUT swarm_ipo_output LANGUAGES CXX)
  if(swarm_ipo)
    set_property(TARGET swarm_controller robot_agent_core PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
    if(NOT SWARM_ROBOT_ONLY)
      set_property(TARGET swarm_sim PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
    endif()
  else()
    message(STATUS "SWARM_LTO: link-time optimisation not supported here (${swarm_ipo_output})")
  endif()
endif()
if(SWARM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
