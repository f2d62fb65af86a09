#include "robot_agent/body/spi_fake_dspic.h"

#include <gtest/gtest.h>

namespace swarm::body::spi {
namespace {

Command Motor(int16_t left, int16_t right) {
  Command c;
  c.cmd = cmd_bit::kSetMotor;
  c.left_steps_s = left;
  c.right_steps_s = right;
  return c;
}

TEST(FakeDspic, ReadsCommandsThroughTheShiftAndEchoesThem) {
  FakeDspic dspic;
  dspic.Transfer(EncodeCommand(Motor(600, -600)));
  ASSERT_EQ(dspic.commands().size(), 1u);
  EXPECT_EQ(dspic.commands()[0], Motor(600, -600));
  EXPECT_EQ(dspic.receive_buffers()[0][1], cmd_bit::kSetMotor);  // cmd at Figure 2-7 index 1
  EXPECT_EQ(dspic.left_speed(), 600);
  EXPECT_EQ(dspic.right_speed(), -600);
}

TEST(FakeDspic, StepCountersIntegrateCommandsOneExchangeLate) {
  FakeDspic dspic(0.01);
  // Reply to exchange n carries the motion of the commands before it.
  Sensors s = DecodeSensors(dspic.Transfer(EncodeCommand(Motor(500, 300))));
  EXPECT_EQ(s.tacl, 0);
  s = DecodeSensors(dspic.Transfer(EncodeCommand(Motor(500, 300))));
  EXPECT_EQ(s.tacl, 5);  // 500 steps/s * 10 ms
  EXPECT_EQ(s.tacr, 3);
  for (int i = 0; i < 98; ++i) dspic.Transfer(EncodeCommand(Motor(500, 300)));
  s = DecodeSensors(dspic.Transfer(EncodeCommand(Motor(0, 0))));
  EXPECT_EQ(s.tacl, 500);  // 100 exchanges of 10 ms at 500 steps/s
  EXPECT_EQ(s.tacr, 300);
}

TEST(FakeDspic, CountersWrapAtSixteenBits) {
  FakeDspic dspic(0.01);
  dspic.SetStepCounters(32760, -32765);
  dspic.Transfer(EncodeCommand(Motor(800, -800)));
  const Sensors s = DecodeSensors(dspic.Transfer(EncodeCommand(Motor(0, 0))));
  EXPECT_EQ(s.tacl, -32768);  // 32760 + 8 wraps
  EXPECT_EQ(s.tacr, 32763);   // -32765 - 8 wraps
}

TEST(FakeDspic, ServesScriptedSensorsAndRepeatsTheLast) {
  FakeDspic dspic;
  Sensors a, b;
  a.ir[0] = 100;
  b.ir[0] = 900;
  b.batt = 3000;
  dspic.Script({a, b});
  EXPECT_EQ(DecodeSensors(dspic.Transfer(EncodeCommand({}))).ir[0], 100);
  EXPECT_EQ(DecodeSensors(dspic.Transfer(EncodeCommand({}))).ir[0], 900);
  const Sensors again = DecodeSensors(dspic.Transfer(EncodeCommand({})));
  EXPECT_EQ(again.ir[0], 900);
  EXPECT_EQ(again.batt, 3000);
}

TEST(FakeDspic, InjectedFailuresThrowAndChangeNothing) {
  FakeDspic dspic;
  dspic.FailNext(2);
  EXPECT_THROW(dspic.Transfer(EncodeCommand(Motor(600, 600))), SpiError);
  EXPECT_THROW(dspic.Transfer(EncodeCommand(Motor(600, 600))), SpiError);
  EXPECT_TRUE(dspic.commands().empty());
  EXPECT_EQ(dspic.left_speed(), 0);
  dspic.FloatNext(1);
  const Frame high = dspic.Transfer(EncodeCommand(Motor(600, 600)));
  for (uint8_t byte : high) EXPECT_EQ(byte, 0xFF);
  EXPECT_EQ(dspic.left_speed(), 0);
  dspic.Transfer(EncodeCommand(Motor(600, 600)));
  EXPECT_EQ(dspic.left_speed(), 600);
  EXPECT_EQ(dspic.transfers(), 4);
}

TEST(FakeDspic, ResetBitClearsSpeedsAndCounters) {
  FakeDspic dspic;
  dspic.Transfer(EncodeCommand(Motor(600, 600)));
  Command reset;
  reset.cmd = cmd_bit::kReset;
  dspic.Transfer(EncodeCommand(reset));
  const Sensors s = DecodeSensors(dspic.Transfer(EncodeCommand({})));
  EXPECT_EQ(dspic.left_speed(), 0);
  EXPECT_EQ(s.tacl, 0);
}

}  // namespace
}  // namespace swarm::body::spi
