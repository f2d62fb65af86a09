#include "robot_agent/body/spi_spidev.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <stdexcept>
#include <string>

namespace swarm::body::spi {
namespace {

// The real device needs the extension board; here only the failure paths a
// desktop can reach are checked: they must name the device and the step.

std::string ErrorOf(const SpidevOptions& options) {
  return common::testing::WhatOf<SpiError>([&] { SpidevDevice device(options); });
}

TEST(SpidevDevice, MissingDeviceNamesThePath) {
  SpidevOptions o;
  o.path = "/dev/spidev-does-not-exist.7";
  const std::string what = ErrorOf(o);
  EXPECT_EQ(common::testing::MissingParts(what, {"/dev/spidev-does-not-exist.7", "cannot open"}), "") << what;
}

TEST(SpidevDevice, NonSpiDeviceFailsAtTheModeIoctl) {
  SpidevOptions o;
  o.path = "/dev/null";
  const std::string what = ErrorOf(o);
  EXPECT_EQ(common::testing::MissingParts(what, {"/dev/null", "SPI_IOC_WR_MODE"}), "") << what;
}

TEST(SpidevDevice, ValidateNamesTheField) {
  SpidevOptions o;
  o.mode = 4;
  EXPECT_THROW(Validate(o), std::invalid_argument);
  o = {};
  o.bits_per_word = 12;
  try {
    Validate(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bits_per_word"), std::string::npos);
  }
  o = {};
  o.speed_hz = 0;
  EXPECT_THROW(Validate(o), std::invalid_argument);
  o = {};
  EXPECT_NO_THROW(Validate(o));
  EXPECT_EQ(o.path, "/dev/spidev1.0");
  EXPECT_EQ(o.mode, 1);
  EXPECT_EQ(o.bits_per_word, 16);
}

}  // namespace
}  // namespace swarm::body::spi
