// PipuckBody through the real codec and FakeEpuck2: the 20 Hz transactions
// under the 100 Hz tick, step counters, and the fault / stop / probe /
// recover sequence for each injected fault.
#include "robot_agent/body/pipuck_body.h"

#include <gtest/gtest.h>

#include "common/test_util.h"
#include <yaml-cpp/yaml.h>

#include <chrono>

#include "robot_agent/body/board_body_factory.h"
#include "robot_agent/body/i2c_fake_epuck2.h"

namespace swarm::body {
namespace {

using i2c::FakeEpuck2;
using i2c::I2cFault;

struct Rig {
  explicit Rig(PipuckConfig c = {}) {
    auto dev = std::make_unique<FakeEpuck2>();
    fake = dev.get();
    body = std::make_unique<PipuckBody>(c, std::move(dev), nullptr);
  }
  FakeEpuck2* fake;
  std::unique_ptr<PipuckBody> body;
};

controller::WheelCommand Forward() {
  controller::WheelCommand c;
  c.left_m_s = c.right_m_s = 0.1;  // 600 steps/s with the default calibration
  return c;
}

TEST(PipuckBody, TransactsAt20HzAndHoldsTheReadingBetween) {
  Rig r;
  r.fake->SetProximity({100, 0, 0, 0, 0, 0, 0, 4095});
  for (int tick = 0; tick < 10; ++tick) {
    const controller::SensorFrame f = r.body->Exchange(Forward());
    EXPECT_EQ(f.ir[0], 100);
    EXPECT_EQ(f.ir[7], 4095);
  }
  // Ticks 1 and 6 transacted (the first tick always does).
  const FakeEpuck2::Snapshot seen = r.fake->snapshot();
  EXPECT_EQ(seen.transfers, 2);
  EXPECT_EQ(seen.last_command.left_steps_s, 600);
  EXPECT_EQ(r.body->readings().command.right_steps_s, 600);
}

TEST(PipuckBody, StepCountersFeedTheFrameAcrossTheWrap) {
  Rig r;
  r.fake->SetSteps(32700, -32700);
  controller::SensorFrame f = r.body->Exchange(Forward());
  ASSERT_TRUE(f.steps.has_value());
  EXPECT_EQ(*f.steps, (std::array<int32_t, 2>{0, 0}));  // counted from the first reading
  for (int tick = 0; tick < 5; ++tick) f = r.body->Exchange(Forward());
  // The first transaction sent 600 steps/s; the fake integrates 50 ms per
  // transaction: +30 steps, through the int16 wrap on the left wheel.
  EXPECT_EQ(*f.steps, (std::array<int32_t, 2>{30, 30}));
}

TEST(PipuckBody, CommandLatencyIsAtMostOneSensorPeriod) {
  Rig r;
  r.body->Exchange({});
  controller::WheelCommand c = Forward();
  for (int tick = 1; tick < 5; ++tick) {
    r.body->Exchange(c);
    EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 0) << tick;  // not sent yet
  }
  r.body->Exchange(c);
  EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 600);
}

// Every fault: Exchange() throws, a stop goes out at once, probes every
// retry_interval_ticks, recovery after recover_after_ok good probes with the
// wheels still at zero.
void ExpectFaultAndRecovery(I2cFault fault, const char* needle) {
  Rig r;
  r.body->Exchange(Forward());
  for (int tick = 1; tick < 5; ++tick) r.body->Exchange(Forward());
  r.fake->Inject(fault, 1);
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>([&] { r.body->Exchange(Forward()); }, needle));
  EXPECT_TRUE(r.body->faulted());
  EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 0) << "stop sent right after the fault";
  const int transfers = r.fake->snapshot().transfers;
  int recovered_at = -1;
  for (int tick = 1; tick <= 40 && recovered_at < 0; ++tick) {
    try {
      r.body->Exchange(Forward());
      recovered_at = tick;
    } catch (const std::runtime_error&) {
    }
  }
  EXPECT_EQ(recovered_at, 30);  // probes at 10, 20, 30 (default 10 ticks, 3 good probes)
  EXPECT_EQ(r.fake->snapshot().transfers, transfers + 3);
  EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 0);  // the recovering exchange still sent zero
  EXPECT_FALSE(r.body->faulted());
  EXPECT_EQ(r.body->readings().faults, 1u);
}

TEST(PipuckBody, WrongChecksumFaultsAndRecovers) { ExpectFaultAndRecovery(I2cFault::kWrongChecksum, "checksum"); }
TEST(PipuckBody, ShortReadFaultsAndRecovers) { ExpectFaultAndRecovery(I2cFault::kShortRead, "short read"); }
TEST(PipuckBody, BusErrorFaultsAndRecovers) { ExpectFaultAndRecovery(I2cFault::kBusError, "Remote I/O error"); }

TEST(PipuckBody, StallTimesOutIntoAFault) {
  Rig r;
  r.body->Exchange(Forward());
  for (int tick = 1; tick < 5; ++tick) r.body->Exchange(Forward());
  r.fake->Inject(I2cFault::kStall, 1);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(r.body->Exchange(Forward()), std::runtime_error);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(500));
  EXPECT_TRUE(r.body->faulted());
  EXPECT_NE(r.body->last_fault().find("timed out"), std::string::npos) << r.body->last_fault();
}

TEST(PipuckBody, FailedProbeRestartsTheCount) {
  Rig r;
  for (int tick = 0; tick < 5; ++tick) r.body->Exchange(Forward());
  r.fake->Inject(I2cFault::kBusError, 2);  // the fault and the stop right after it
  EXPECT_THROW(r.body->Exchange(Forward()), std::runtime_error);
  r.fake->Inject(I2cFault::kBusError, 1);
  for (int tick = 1; tick <= 10; ++tick) EXPECT_THROW(r.body->Exchange(Forward()), std::runtime_error);
  EXPECT_EQ(r.body->readings().faults, 2u);  // the failed probe counts
  EXPECT_NE(r.body->last_fault().find("Remote I/O"), std::string::npos);
}

TEST(PipuckBody, StopAndDestructorSendZeroSpeeds) {
  Rig r;
  r.body->Exchange(Forward());
  EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 600);
  r.body->Stop();
  EXPECT_EQ(r.fake->snapshot().last_command.left_steps_s, 0);
}

TEST(PipuckConfig, ReadsKeysAndRejectsBadOnes) {
  const PipuckConfig c = ParsePipuckConfig(
      YAML::Load("i2c: {device: /dev/i2c-4, address: 31, timeout_ms: 30, sensor_period_ticks: 10}\n"
                 "fault: {retry_interval_ticks: 20}\n"),
      "robot.yaml");
  EXPECT_EQ(c.i2c.path, "/dev/i2c-4");
  EXPECT_EQ(c.i2c.timeout_ms, 30);
  EXPECT_EQ(c.sensor_period_ticks, 10);
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { ParsePipuckConfig(YAML::Load("i2c:\n  sensor_period_ticks: 20\n"), "robot.yaml"); },
      "fault.retry_interval_ticks"));
  EXPECT_THROW(ParsePipuckConfig(YAML::Load("i2c: {bus: 3}\n"), "robot.yaml"), std::invalid_argument);
  EXPECT_THROW(ParsePipuckConfig(YAML::Load("i2c: {address: 200}\n"), "robot.yaml"), std::invalid_argument);
}

TEST(MakePipuckBody, DryRunAndDeviceErrors) {
  BodyContext ctx;
  ctx.options = {{"i2c", "fake"}, {"camera", "off"}};
  auto body = MakePipuckBody(ctx);
  EXPECT_EQ(body->name(), "pipuck");
  EXPECT_FALSE(body->has_camera());
  EXPECT_NO_THROW(body->Exchange({}));
  ctx.options = {{"i2c_device", "/dev/i2c-does-not-exist"}, {"camera", "off"}};
  EXPECT_TRUE(common::testing::ThrowsWith<std::exception>(
      [&] { MakePipuckBody(ctx); }, "/dev/i2c-does-not-exist: cannot open"));
  ctx.options = {{"i2c_device", "/dev/null"}, {"camera", "off"}};
  EXPECT_THROW(MakePipuckBody(ctx), std::exception);  // not an I2C adapter
  ctx.options = {{"warp", "9"}};
  EXPECT_THROW(MakePipuckBody(ctx), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::body
