# vicon_bridge: Vicon Tracker UDP object stream / CSV recordings -> mocap/pose. See README.md.

# Pure parsing and conversion, no DDS, no sockets: fuzzable and reusable.
add_library(swarm_vicon STATIC
  tracker_packet.cpp
  rotation.cpp
  subject_map.cpp
  pose_assembler.cpp
  stream_stats.cpp
  csv_recording.cpp
  csv_replay.cpp)
target_compile_options(swarm_vicon PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_vicon PUBLIC swarm_wire PRIVATE swarm_common yaml-cpp)

# The pipelines (UDP socket, replay driver) without DDS.
add_library(swarm_vicon_bridge STATIC bridge.cpp udp_receiver.cpp)
target_compile_options(swarm_vicon_bridge PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_vicon_bridge PUBLIC swarm_vicon Threads::Threads)

set(_vicon_test_sources
  tracker_packet_test.cpp
  rotation_test.cpp
  subject_map_test.cpp
  pose_assembler_test.cpp
  stream_stats_test.cpp
  csv_recording_test.cpp
  csv_replay_test.cpp
  udp_receiver_test.cpp
  bridge_test.cpp)
set(_vicon_test_libs swarm_vicon_bridge)

# The DDS end-to-end tests.
list(APPEND _vicon_test_sources bridge_dds_test.cpp)
list(APPEND _vicon_test_libs swarm_dds swarm_common)
add_executable(vicon_bridge main.cpp)
target_compile_options(vicon_bridge PRIVATE ${SWARM_WARNINGS})
target_link_libraries(vicon_bridge PRIVATE swarm_vicon_bridge swarm_dds swarm_dds_cli swarm_common CLI11::CLI11
                      spdlog::spdlog)

swarm_add_test(vicon_bridge_test SOURCES ${_vicon_test_sources} LIBS ${_vicon_test_libs} LABELS vicon)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(vicon_bridge_test PRIVATE VICON_BRIDGE_EXE="$<TARGET_FILE:vicon_bridge>")
  add_dependencies(vicon_bridge_test vicon_bridge)
endif()

# libFuzzer target (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ ... or
# vicon_bridge/fuzz/build_fuzzer.sh with the default gcc build. With gcc the
# same entry point is built with a small main() that replays corpus files.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(vicon_packet_fuzzer fuzz/tracker_packet_fuzzer.cpp tracker_packet.cpp)
  target_compile_options(vicon_packet_fuzzer PRIVATE ${SWARM_WARNINGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(vicon_packet_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(vicon_packet_fuzzer PRIVATE swarm_wire)
else()
  add_executable(vicon_packet_fuzzer fuzz/tracker_packet_fuzzer.cpp fuzz/replay_main.cpp tracker_packet.cpp)
  target_compile_options(vicon_packet_fuzzer PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(vicon_packet_fuzzer PRIVATE swarm_wire)
endif()

# >= 1 million random / mutated datagrams under ASan + UBSan (ctest).
if(SWARM_SANITIZE AND SWARM_BUILD_TESTS)
  add_executable(vicon_packet_sanitize_test fuzz/tracker_packet_random_test.cpp tracker_packet.cpp)
  target_compile_options(vicon_packet_sanitize_test PRIVATE ${SWARM_WARNINGS} -O1 -g
                         -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(vicon_packet_sanitize_test PRIVATE -fsanitize=address,undefined)
  target_link_libraries(vicon_packet_sanitize_test PRIVATE swarm_wire)
  add_test(NAME vicon_packet_sanitize_test COMMAND vicon_packet_sanitize_test 1000000)
  set_tests_properties(vicon_packet_sanitize_test PROPERTIES LABELS "vicon;sanitize" TIMEOUT 300)
endif()
