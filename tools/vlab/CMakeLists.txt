# The virtual lab (README "Running across several machines"): the userspace
# switch and the scenario tests (label vlab). `tools/vlab/vlab` builds the
# namespaces; `tools/vlab/scenario` runs one trial in them.
add_library(swarm_vlab STATIC link_model.cpp)
target_compile_options(swarm_vlab PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_vlab PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_vlab PUBLIC swarm_common)  # common/strings.h

add_executable(vlab_switch vlab_switch_main.cpp)
target_compile_options(vlab_switch PRIVATE ${SWARM_WARNINGS})
target_link_libraries(vlab_switch PRIVATE swarm_vlab)

swarm_add_test(vlab_test SOURCES link_model_test.cpp LIBS swarm_vlab LABELS vlab_unit)

# Scenario tests: one trial in the lab per case (tools/vlab/scenario --check),
# skipped (exit 77, one line) when not root or no /dev/net/tun. One vendor per
# scenario where the other adds nothing; the whole matrix is `./swarm bench vlab`.
# Each case takes ~30-40 s; they run one at a time (RESOURCE_LOCK): timing
# assertions (loss reported within 1.5 s) must not compete with each other.
if(SWARM_BUILD_TESTS)
  set(SWARM_VLAB_CASES
    clean:fastdds clean:cyclonedds clean:mixed
    server:fastdds peers:cyclonedds peers:mixed
    loss5:mixed loss20:fastdds loss20:cyclonedds
    kill:fastdds kill:cyclonedds linkdown:fastdds partition:mixed
    gskill:cyclonedds dupid:mixed idlekill:fastdds idlekill:cyclonedds coloc:fastdds remote:mixed)
  foreach(case IN LISTS SWARM_VLAB_CASES)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 scenario)
    list(GET parts 1 vendor)
    add_test(NAME vlab.${scenario}.${vendor}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario --check --out ${CMAKE_BINARY_DIR}/vlab/${scenario}-${vendor}
                     ${scenario} ${vendor})
    set_tests_properties(vlab.${scenario}.${vendor} PROPERTIES
      LABELS vlab TIMEOUT 180 SKIP_RETURN_CODE 77 RESOURCE_LOCK vlab
      ENVIRONMENT "SWARM_BUILD_DIR=${CMAKE_BINARY_DIR}")
  endforeach()
  # A cut about as long as the participant leases, between a Cyclone robot
  # and a Fast DDS station: both sides must match again after the heal.
  add_test(NAME vlab.shortcut.mixed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario --check --cut-s 1.1
                   --out ${CMAKE_BINARY_DIR}/vlab/shortcut-mixed partition mixed)
  set_tests_properties(vlab.shortcut.mixed PROPERTIES
    LABELS vlab TIMEOUT 180 SKIP_RETURN_CODE 77 RESOURCE_LOCK vlab
    ENVIRONMENT "SWARM_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()
