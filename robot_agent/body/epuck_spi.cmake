# The e-puck Linux extension board body (`epuck-spi`) and its tests.
# Included from robot_agent/CMakeLists.txt; paths relative to this file.
set(_ep ${CMAKE_CURRENT_LIST_DIR})

add_library(swarm_epuck_body STATIC
  ${_ep}/spi_codec.cpp
  ${_ep}/device_fd.cpp
  ${_ep}/spi_spidev.cpp
  ${_ep}/spi_fake_dspic.cpp
  ${_ep}/epuck_spi_config.cpp
  ${_ep}/epuck_spi_motion.cpp
  ${_ep}/epuck_spi_body.cpp
  ${_ep}/fault_latch.cpp
  ${_ep}/board_config.cpp
  ${_ep}/board_body.cpp
  ${_ep}/board_body_factory.cpp
  # `pipuck`: e-puck2 + Pi-puck over I2C (a BoardBody like `epuck-spi`)
  ${_ep}/i2c_codec.cpp
  ${_ep}/i2c_dev.cpp
  ${_ep}/i2c_fake_epuck2.cpp
  ${_ep}/pipuck_config.cpp
  ${_ep}/pipuck_body.cpp)
target_compile_options(swarm_epuck_body PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_epuck_body PUBLIC swarm_wire swarm_camera yaml-cpp)

swarm_add_test(epuck_body_test
  SOURCES
    ${_ep}/spi_codec_test.cpp
    ${_ep}/spi_spidev_test.cpp
    ${_ep}/spi_fake_dspic_test.cpp
    ${_ep}/epuck_spi_config_test.cpp
    ${_ep}/epuck_spi_motion_test.cpp
    ${_ep}/epuck_spi_body_test.cpp
    ${_ep}/i2c_codec_test.cpp
    ${_ep}/pipuck_body_test.cpp
  LIBS swarm_epuck_body
  LABELS robot_agent)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(epuck_body_test PRIVATE EPUCK_SPI_EXAMPLE_YAML="${_ep}/epuck_spi_example.yaml")
endif()

