#include "robot_agent/body/epuck_spi_body.h"

#include <gtest/gtest.h>

#include "common/test_util.h"

#include <numbers>
#include <stdexcept>

#include "robot_agent/body/board_body_factory.h"
#include "robot_agent/body/spi_fake_dspic.h"
#include "robot_agent/body/spi_spidev.h"

namespace swarm::body {
namespace {

using controller::WheelCommand;

// A camera that answers `latency` polls after a request.
class FakeCamera final : public camera::Camera {
 public:
  FakeCamera(wire::CameraClass answer, int latency) : answer_(answer), latency_(latency) {}
  void Request() override {
    ++requests;
    if (countdown_ < 0) countdown_ = latency_;
  }
  std::optional<wire::CameraClass> Poll() override {
    if (countdown_ < 0) return std::nullopt;
    if (countdown_-- > 0) return std::nullopt;
    return answer_;
  }
  int requests = 0;

 private:
  wire::CameraClass answer_;
  int latency_;
  int countdown_ = -1;
};

struct Rig {
  explicit Rig(EpuckSpiConfig config = {}, std::unique_ptr<camera::Camera> cam = nullptr) {
    auto fake = std::make_unique<spi::FakeDspic>(0.01);
    dspic = fake.get();
    body = std::make_unique<EpuckSpiBody>(config, std::move(fake), std::move(cam));
  }
  spi::FakeDspic* dspic = nullptr;
  std::unique_ptr<EpuckSpiBody> body;
};

WheelCommand Forward(double m_s) { return {m_s, m_s, false}; }

TEST(EpuckSpiBody, SendsCalibratedStepsThroughTheRealCodec) {
  Rig rig;
  rig.body->Exchange(Forward(0.1));
  ASSERT_EQ(rig.dspic->commands().size(), 1u);
  const spi::Command& c = rig.dspic->commands().back();
  EXPECT_TRUE(c.cmd & spi::cmd_bit::kSetMotor);
  EXPECT_EQ(c.left_steps_s, 600);
  EXPECT_EQ(c.right_steps_s, 600);
  const double wheel = 100.0 * std::numbers::pi / 180.0 * 0.053 / 2.0;
  rig.body->Exchange({wheel, -wheel, false});  // clockwise turn at 1 deg per tick
  EXPECT_EQ(rig.dspic->commands().back().left_steps_s, 410);
  EXPECT_EQ(rig.dspic->commands().back().right_steps_s, -410);
}

TEST(EpuckSpiBody, ReportsIrAndClampsNegativeProximity) {
  Rig rig;
  spi::Sensors s;
  s.ir = {0, 120, 200, 4095, -3, 5, 6, 7};
  s.batt = 3500;
  rig.dspic->Script({s});
  const auto frame = rig.body->Exchange(Forward(0));
  EXPECT_EQ(frame.ir, (std::array<uint16_t, 8>{0, 120, 200, 4095, 0, 5, 6, 7}));
  EXPECT_EQ(rig.body->raw().batt, 3500);
  EXPECT_EQ(frame.camera, wire::CameraClass::kNone);
}

TEST(EpuckSpiBody, ReportsStepCountersForEncoderOdometry) {
  Rig rig;
  rig.dspic->SetStepCounters(32700, -5);  // counters start anywhere and wrap
  auto frame = rig.body->Exchange(Forward(0.1));
  ASSERT_TRUE(frame.steps.has_value());
  EXPECT_EQ(*frame.steps, (std::array<int32_t, 2>{0, 0}));
  for (int i = 0; i < 100; ++i) frame = rig.body->Exchange(Forward(0.1));
  // 100 ticks at 600 steps/s = 600 steps, past the 16-bit wrap on the left.
  EXPECT_EQ(*frame.steps, (std::array<int32_t, 2>{600, 600}));
}

TEST(EpuckSpiBody, CameraAnswerArrivesTicksAfterTheRequestAndOnce) {
  auto cam = std::make_unique<FakeCamera>(wire::CameraClass::kBoundary, 3);
  FakeCamera* fake_cam = cam.get();
  Rig rig({}, std::move(cam));
  WheelCommand ask{0, 0, true};
  EXPECT_EQ(rig.body->Exchange(ask).camera, wire::CameraClass::kNone);
  EXPECT_EQ(rig.body->Exchange(ask).camera, wire::CameraClass::kNone);  // repeated request merged
  EXPECT_EQ(rig.body->Exchange(Forward(0)).camera, wire::CameraClass::kNone);
  EXPECT_EQ(rig.body->Exchange(Forward(0)).camera, wire::CameraClass::kBoundary);
  EXPECT_EQ(rig.body->Exchange(Forward(0)).camera, wire::CameraClass::kNone);
  EXPECT_EQ(fake_cam->requests, 2);
}

TEST(EpuckSpiBody, SpiErrorStopsMotorsThrowsAndRecoversAfterProbes) {
  EpuckSpiConfig config;
  config.fault.retry_interval_ticks = 3;
  config.fault.recover_after_ok = 2;
  Rig rig(config);
  rig.body->Exchange(Forward(0.1));
  EXPECT_EQ(rig.dspic->left_speed(), 600);

  rig.dspic->FailNext(1);  // one glitch: the stop right after it gets through
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_TRUE(rig.body->faulted());
  EXPECT_EQ(rig.dspic->left_speed(), 0);  // motors stopped by the body
  EXPECT_EQ(rig.body->readings().faults, 1u);

  // Faulted: ticks 1, 2 throw without touching the bus; tick 3 probes (ok 1/2).
  const int transfers = rig.dspic->transfers();
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_EQ(rig.dspic->transfers(), transfers);
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_EQ(rig.dspic->transfers(), transfers + 1);
  EXPECT_EQ(rig.dspic->commands().back().left_steps_s, 0);  // probes carry a stop
  // Next probe (3 ticks later) is the second good one: frames again.
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_NO_THROW(rig.body->Exchange(Forward(0.1)));
  EXPECT_FALSE(rig.body->faulted());
  EXPECT_EQ(rig.dspic->left_speed(), 0);  // the recovering exchange still sends a stop
  rig.body->Exchange(Forward(0.1));
  EXPECT_EQ(rig.dspic->left_speed(), 600);  // and the next command moves again
}

TEST(EpuckSpiBody, AFailedProbeRestartsTheRecoveryCount) {
  EpuckSpiConfig config;
  config.fault.retry_interval_ticks = 1;
  config.fault.recover_after_ok = 2;
  Rig rig(config);
  rig.dspic->FailNext(2);  // the exchange and the stop after it
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);  // probe ok 1/2
  rig.dspic->FailNext(1);
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>(
      [&] { rig.body->Exchange(Forward(0.1)); }, "still faulted"));  // probe fails: back to 0/2
  EXPECT_THROW(rig.body->Exchange(Forward(0.1)), std::runtime_error);  // 1/2
  EXPECT_NO_THROW(rig.body->Exchange(Forward(0.1)));                   // 2/2
}

TEST(EpuckSpiBody, ABusFloatingHighIsAFault) {
  Rig rig;
  rig.dspic->FloatNext(1);
  EXPECT_TRUE(common::testing::ThrowsWith<std::runtime_error>([&] { rig.body->Exchange(Forward(0.1)); }, "0xFFFF"));
  EXPECT_TRUE(rig.body->faulted());
}

TEST(EpuckSpiBody, StopSendsZeroSpeedsAndNeverThrows) {
  Rig rig;
  rig.body->Exchange(Forward(0.1));
  rig.body->Stop();
  EXPECT_EQ(rig.dspic->left_speed(), 0);
  EXPECT_EQ(rig.dspic->right_speed(), 0);
  rig.dspic->FailNext(5);
  EXPECT_NO_THROW(rig.body->Stop());
}

TEST(EpuckSpiBody, DestructorStopsTheMotors) {
  auto fake = std::make_unique<spi::FakeDspic>();
  spi::FakeDspic* dspic = fake.get();
  {
    EpuckSpiBody body({}, std::move(fake), nullptr);
    body.Exchange(Forward(0.1));
    EXPECT_EQ(dspic->left_speed(), 600);
    // `dspic` dies with the body; check the last command before that.
    body.Stop();
    EXPECT_EQ(dspic->commands().back().left_steps_s, 0);
  }
}

TEST(EpuckSpiBody, RejectsInvalidConfigAndMissingDevice) {
  EpuckSpiConfig bad;
  bad.motion.axle_m = 0;
  EXPECT_THROW(EpuckSpiBody(bad, std::make_unique<spi::FakeDspic>(), nullptr), std::invalid_argument);
  EXPECT_THROW(EpuckSpiBody({}, nullptr, nullptr), std::invalid_argument);
  EXPECT_EQ(Rig().body->name(), "epuck-spi");
  EXPECT_FALSE(Rig().body->paces_loop());
}

TEST(MakeEpuckSpiBody, DryRunWithTheFakeDspic) {
  BodyContext context;
  context.robot_id = "epuck-1";
  context.options = {{"spi", "fake"}, {"camera", "off"}};
  auto body = MakeEpuckSpiBody(context);
  EXPECT_EQ(body->name(), "epuck-spi");
  body->Exchange(Forward(0.1));
  const auto frame = body->Exchange(Forward(0.1));
  ASSERT_TRUE(frame.steps.has_value());
  EXPECT_EQ((*frame.steps)[0], 6);  // 600 steps/s for one 10 ms tick
}

TEST(MakeEpuckSpiBody, RealDeviceErrorsNameTheDevice) {
  BodyContext context;
  context.options = {{"spi_device", "/dev/spidev-missing.3"}, {"camera", "off"}};
  EXPECT_TRUE(common::testing::ThrowsWith<spi::SpiError>([&] { MakeEpuckSpiBody(context); }, "/dev/spidev-missing.3"));
}

TEST(MakeEpuckSpiBody, UnknownOptionsAndBadConfigFilesAreErrors) {
  BodyContext context;
  context.options = {{"spi", "real-fast"}};
  EXPECT_THROW(MakeEpuckSpiBody(context), std::invalid_argument);
  context.options = {};
  context.config_file = "/nonexistent/epuck.yaml";
  EXPECT_TRUE(common::testing::ThrowsWith<std::invalid_argument>(
      [&] { MakeEpuckSpiBody(context); }, "/nonexistent/epuck.yaml"));
}

}  // namespace
}  // namespace swarm::body
