# swarm_dds: the vendor-neutral DDS layer (see README.md).
# Everyone links `swarm_dds`; vendor libraries and generated code stay private,
# so no vendor header reaches application code.
add_library(swarm_dds STATIC topics.cpp participant.cpp security.cpp)
target_compile_options(swarm_dds PRIVATE ${SWARM_WARNINGS})
# OpenSSL's libcrypto checks an identity's certificate before a vendor sees it.
find_package(OpenSSL REQUIRED)
target_link_libraries(swarm_dds PUBLIC swarm_wire swarm_common Threads::Threads PRIVATE swarm::spdlog OpenSSL::Crypto)
set_target_properties(swarm_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The DDS command-line flags every executable shares (dds_cli.h).
add_library(swarm_dds_cli STATIC dds_cli.cpp)
target_compile_options(swarm_dds_cli PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_dds_cli PUBLIC swarm_dds swarm_common CLI11::CLI11 PRIVATE swarm::spdlog)

if(SWARM_WITH_FASTDDS)
  target_sources(swarm_dds PRIVATE fastdds/convert.cpp fastdds/fastdds_participant.cpp)
  target_compile_definitions(swarm_dds PRIVATE SWARM_WITH_FASTDDS)
  target_link_libraries(swarm_dds PRIVATE swarm_idl_fastdds)
endif()
if(SWARM_WITH_CYCLONEDDS)
  target_sources(swarm_dds PRIVATE cyclonedds/convert.cpp cyclonedds/cyclonedds_participant.cpp)
  target_compile_definitions(swarm_dds PRIVATE SWARM_WITH_CYCLONEDDS)
  # Cyclone loads its DDS Security plugins by path; Debian puts them in the
  # libddsc0debian folder, outside the linker's search path.
  find_path(SWARM_CYCLONE_SECURITY_DIR libdds_security_auth.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
                  /usr/lib /usr/local/lib
            NO_DEFAULT_PATH)
  if(SWARM_CYCLONE_SECURITY_DIR)
    target_compile_definitions(swarm_dds PRIVATE SWARM_CYCLONE_SECURITY_DIR="${SWARM_CYCLONE_SECURITY_DIR}")
  else()
    message(STATUS "Cyclone DDS Security plugins not found: secured Cyclone participants will fail to start")
  endif()
  target_link_libraries(swarm_dds PRIVATE swarm_idl_cyclone)
endif()

# Tests: real participants on loopback, DDS domains 10-39 (one per test).
if(SWARM_BUILD_TESTS)
  # The writer process the liveliness and config tests start and kill.
  add_executable(swarm_dds_test_writer dds_test_writer.cpp)
  target_compile_options(swarm_dds_test_writer PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(swarm_dds_test_writer PRIVATE swarm_dds)

  swarm_add_test(swarm_dds_test
    SOURCES topics_test.cpp dds_test.cpp dds_cli_test.cpp security_test.cpp
    LIBS swarm_dds swarm_dds_cli
    LABELS dds)
  target_compile_definitions(swarm_dds_test PRIVATE
    SWARM_DDS_TEST_WRITER="$<TARGET_FILE:swarm_dds_test_writer>"
    SWARM_DDS_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
  add_dependencies(swarm_dds_test swarm_dds_test_writer)
  # The conversion tests see the generated types directly.
  if(SWARM_WITH_FASTDDS)
    target_sources(swarm_dds_test PRIVATE fastdds/convert_test.cpp fastdds/convert.cpp writer_teardown_test.cpp)
    target_link_libraries(swarm_dds_test PRIVATE swarm_idl_fastdds swarm_common)
  endif()
  if(SWARM_WITH_CYCLONEDDS)
    target_sources(swarm_dds_test PRIVATE cyclonedds/convert_test.cpp cyclonedds/convert.cpp)
    target_link_libraries(swarm_dds_test PRIVATE swarm_idl_cyclone)
  endif()
endif()
