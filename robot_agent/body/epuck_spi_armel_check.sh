#!/usr/bin/env bash
# Builds the e-puck protocol code (SPI codec, dsPIC double, spidev device,
# wheel calibration, the virtual IR mixer) and its unit tests for Debian armel
# (ARMv5TE EABI, the ABI of the e-puck Linux extension board's ARM9) and runs
# them under qemu-arm. Checks what only the target can: byte order and bit
# field layout of the Figure 2-6 structs under the ARM ABI.
#
#   apt-get install crossbuild-essential-armel qemu-user googletest
#   robot_agent/body/epuck_spi_armel_check.sh [WORKDIR]
#
# Needs no sysroot: everything is linked statically (gtest is built from
# Debian's googletest sources). Parts that need yaml-cpp or OpenCV (config
# parsing, the body class, the camera) are not built here.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WORK="${1:-$(mktemp -d)}"
CXX="${CXX_ARM:-arm-linux-gnueabi-g++}"
G=/usr/src/googletest/googletest
command -v "$CXX" >/dev/null || { echo "missing $CXX (apt-get install crossbuild-essential-armel)" >&2; exit 2; }
command -v qemu-arm >/dev/null || { echo "missing qemu-arm (apt-get install qemu-user)" >&2; exit 2; }
[ -f "$G/src/gtest-all.cc" ] || { echo "missing $G (apt-get install googletest)" >&2; exit 2; }
mkdir -p "$WORK"
cd "$WORK"
[ -f gtest-all.o ] || "$CXX" -std=c++20 -O1 -I"$G/include" -I"$G" -c "$G/src/gtest-all.cc" -o gtest-all.o
[ -f gtest_main.o ] || "$CXX" -std=c++20 -O1 -I"$G/include" -c "$G/src/gtest_main.cc" -o gtest_main.o
B="$ROOT/robot_agent/body"
A="$ROOT/robot_agent/agent"
"$CXX" -std=c++20 -O2 -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers -I"$ROOT" -I"$G/include" \
  "$B/spi_codec.cpp" "$B/spi_fake_dspic.cpp" "$B/device_fd.cpp" "$B/spi_spidev.cpp" "$B/epuck_spi_motion.cpp" "$A/virtual_ir_mixer.cpp" \
  "$B/spi_codec_test.cpp" "$B/spi_fake_dspic_test.cpp" "$B/spi_spidev_test.cpp" "$B/epuck_spi_motion_test.cpp" \
  "$A/virtual_ir_mixer_test.cpp" gtest-all.o gtest_main.o -static -pthread -o epuck_spi_armel_test 2>&1 |
  grep -v -e "getaddrinfo" -e "in function .testing::internal::StreamingListener" || true
file epuck_spi_armel_test
qemu-arm ./epuck_spi_armel_test
