# Front camera. swarm_camera is what the robot runs: V4L2 capture (kernel
# ioctls, mmap streaming; a fake device behind the same calls for tests and
# dry runs), the HSV colour classifier (OpenCV core + imgproc only) and
# synthetic frames. swarm_camera_tools adds what needs image files
# (imgcodecs): calibrate-camera, which never runs on the robot.
add_library(swarm_camera STATIC
  color_classifier.cpp
  confusion_matrix.cpp
  camera_config.cpp
  v4l2_io.cpp
  v4l2_capture.cpp
  v4l2_fake_device.cpp
  frame_source.cpp
  async_camera.cpp
  synthetic_frames.cpp)
target_compile_options(swarm_camera PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_camera PUBLIC swarm_wire swarm::opencv_core yaml-cpp Threads::Threads)

# Robot-side tests: also built by the cross build and run under qemu (label cross).
swarm_add_test(camera_test
  SOURCES
    color_classifier_test.cpp
    camera_config_test.cpp
    frame_source_test.cpp
    v4l2_capture_test.cpp
    async_camera_test.cpp
  LIBS swarm_camera
  LABELS robot_agent)

if(SWARM_OPENCV_IMGCODECS)
  add_library(swarm_camera_tools STATIC calibrate.cpp calibrate_camera_cli.cpp)
  target_compile_options(swarm_camera_tools PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(swarm_camera_tools PUBLIC swarm_camera swarm::opencv_imgcodecs swarm::spdlog CLI11::CLI11)

  add_executable(epuck_calibrate_camera epuck_calibrate_camera_main.cpp)
  target_compile_options(epuck_calibrate_camera PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(epuck_calibrate_camera PRIVATE swarm_camera_tools)

  # Benchmark driver for bench/camera_classify.sh (prints key=value lines).
  add_executable(camera_classify_bench camera_classify_bench.cpp)
  target_compile_options(camera_classify_bench PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(camera_classify_bench PRIVATE swarm_camera_tools)

  swarm_add_test(camera_tools_test SOURCES calibrate_test.cpp LIBS swarm_camera_tools LABELS robot_agent)
endif()
