# Wire types. swarm.idl is the single source; both vendors' code is generated
# here at build time into the build tree (never committed).

# Plain value types (wire_types.h), header-only, vendor-free.
add_library(swarm_wire INTERFACE)
target_include_directories(swarm_wire INTERFACE ${PROJECT_SOURCE_DIR})

set(SWARM_IDL ${CMAKE_CURRENT_SOURCE_DIR}/swarm.idl)

if(SWARM_WITH_FASTDDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  set(_fgen ${CMAKE_CURRENT_BINARY_DIR}/gen_fastdds)
  set(_fout ${_fgen}/swarm.h ${_fgen}/swarm.cxx ${_fgen}/swarmPubSubTypes.h ${_fgen}/swarmPubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${_fout}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_fgen}
    COMMAND ${FASTDDSGEN} -replace -d ${_fgen} ${SWARM_IDL}
    DEPENDS ${SWARM_IDL}
    COMMENT "fastddsgen swarm.idl"
    VERBATIM)
  add_library(swarm_idl_fastdds STATIC ${_fgen}/swarm.cxx ${_fgen}/swarmPubSubTypes.cxx)
  target_include_directories(swarm_idl_fastdds SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})  # "gen_fastdds/swarm.h"
  target_link_libraries(swarm_idl_fastdds PUBLIC fastrtps fastcdr)
  set_target_properties(swarm_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(SWARM_WITH_CYCLONEDDS)
  find_package(CycloneDDS REQUIRED)
  find_program(IDLC idlc REQUIRED)
  set(_cgen ${CMAKE_CURRENT_BINARY_DIR}/gen_cyclone)
  add_custom_command(
    OUTPUT ${_cgen}/swarm.h ${_cgen}/swarm.c
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_cgen}
    COMMAND ${IDLC} -o ${_cgen} ${SWARM_IDL}
    DEPENDS ${SWARM_IDL}
    COMMENT "idlc swarm.idl"
    VERBATIM)
  # idlc's .c must be compiled as C: dds_alignof fails in C++.
  add_library(swarm_idl_cyclone STATIC ${_cgen}/swarm.c)
  set_source_files_properties(${_cgen}/swarm.c PROPERTIES LANGUAGE C)
  target_include_directories(swarm_idl_cyclone SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})  # "gen_cyclone/swarm.h"
  target_link_libraries(swarm_idl_cyclone PUBLIC CycloneDDS::ddsc)
  set_target_properties(swarm_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# The enum name tables against swarm.idl itself.
swarm_add_test(idl_test
  SOURCES wire_names_test.cpp
  LIBS swarm_wire)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(idl_test PRIVATE SWARM_IDL_PATH="${SWARM_IDL}")
endif()
