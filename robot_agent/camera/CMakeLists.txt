# Front camera: V4L2 capture through OpenCV, HSV colour classifier, threshold
# calibration (calibrate-camera) and synthetic frames for tests and benchmarks.
add_library(swarm_camera STATIC
  color_classifier.cpp
  camera_config.cpp
  frame_source.cpp
  async_camera.cpp
  synthetic_frames.cpp
  calibrate.cpp
  calibrate_camera_cli.cpp)
target_compile_options(swarm_camera PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_camera PUBLIC swarm_wire swarm::opencv yaml-cpp spdlog::spdlog CLI11::CLI11 Threads::Threads)

add_executable(epuck_calibrate_camera epuck_calibrate_camera_main.cpp)
target_compile_options(epuck_calibrate_camera PRIVATE ${SWARM_WARNINGS})
target_link_libraries(epuck_calibrate_camera PRIVATE swarm_camera)

# Benchmark driver for bench/camera_classify.sh (prints key=value lines).
add_executable(camera_classify_bench camera_classify_bench.cpp)
target_compile_options(camera_classify_bench PRIVATE ${SWARM_WARNINGS})
target_link_libraries(camera_classify_bench PRIVATE swarm_camera)

swarm_add_test(camera_test
  SOURCES
    color_classifier_test.cpp
    camera_config_test.cpp
    frame_source_test.cpp
    async_camera_test.cpp
    calibrate_test.cpp
  LIBS swarm_camera
  LABELS robot_agent)
