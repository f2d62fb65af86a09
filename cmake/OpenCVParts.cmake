# Finds the OpenCV modules swarm harness uses (core, imgproc, imgcodecs,
# videoio) from Debian's per-module -dev packages, which ship headers and .so
# files but no OpenCVConfig.cmake. Defines the imported target swarm::opencv.
find_path(SWARM_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(_swarm_cv_libs)
foreach(_m core imgproc imgcodecs videoio)
  find_library(SWARM_OPENCV_${_m}_LIB opencv_${_m} REQUIRED)
  list(APPEND _swarm_cv_libs ${SWARM_OPENCV_${_m}_LIB})
endforeach()
add_library(swarm_opencv INTERFACE)
target_include_directories(swarm_opencv SYSTEM INTERFACE ${SWARM_OPENCV_INCLUDE_DIR})
target_link_libraries(swarm_opencv INTERFACE ${_swarm_cv_libs})
add_library(swarm::opencv ALIAS swarm_opencv)
