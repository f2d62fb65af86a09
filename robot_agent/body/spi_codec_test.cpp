#include "robot_agent/body/spi_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace swarm::body::spi {
namespace {

// Every expected buffer below is written out byte by byte from the layout of
// the thesis's Figures 2-6 / 2-7 (words little-endian), not produced by the
// codec, so a wrong index or byte order in the codec fails these tests.

TEST(SpiCodec, SizesMatchTheFigures) {
  EXPECT_EQ(kWords, 25u);  // 5 + 19 reserved + dummy; 8 + 3 + 3 + 8 + 3
  EXPECT_EQ(kBytes, 50u);
}

TEST(SpiCodec, EncodesMotorCommandAtFigure26Offsets) {
  Command c;
  c.cmd = cmd_bit::kSetMotor | cmd_bit::kReadIr;  // 0x0021
  c.left_steps_s = 600;                            // 0x0258
  c.right_steps_s = -410;                          // 0xFE66
  c.leds = led_bit::kBody | 0x05;                  // 0x0105
  c.led_cycle = 3;
  const Frame expected = {
      0x21, 0x00,  // word 0 cmd: set_motor (bit 0) | read_ir (bit 5)
      0x58, 0x02,  // word 1 left_motor 600
      0x66, 0xFE,  // word 2 right_motor -410
      0x05, 0x01,  // word 3 led_cmd: LED0, LED2, body LED (bit 8)
      0x03, 0x00,  // word 4 led_cycle
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  // reserved[0..9]
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,        // reserved[10..18]
      0x00, 0x00,  // word 24 dummy
  };
  EXPECT_EQ(EncodeCommand(c), expected);
}

TEST(SpiCodec, CmdBitsFollowTheStructOrder) {
  // struct cmd_t { set_motor, set_led, reset, cal_ir, cal_acc, read_ir, read_light, read_mic, read_acc }
  const uint16_t bits[] = {cmd_bit::kSetMotor, cmd_bit::kSetLed, cmd_bit::kReset,
                           cmd_bit::kCalIr,    cmd_bit::kCalAcc, cmd_bit::kReadIr,
                           cmd_bit::kReadLight, cmd_bit::kReadMic, cmd_bit::kReadAcc};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(bits[i], 1u << i) << "bit " << i;
  EXPECT_EQ(led_bit::kFront, 0x0200);
}

TEST(SpiCodec, ClampsMotorSpeeds) {
  Command c;
  c.left_steps_s = 1000;
  c.right_steps_s = -1200;
  Frame f = EncodeCommand(c);
  EXPECT_EQ(f[2], 0x20);  // 800 = 0x0320
  EXPECT_EQ(f[3], 0x03);
  EXPECT_EQ(f[4], 0xE0);  // -800 = 0xFCE0
  EXPECT_EQ(f[5], 0xFC);
  f = EncodeCommand(c, 500);  // 500 = 0x01F4, -500 = 0xFE0C
  EXPECT_EQ(f[2], 0xF4);
  EXPECT_EQ(f[3], 0x01);
  EXPECT_EQ(f[4], 0x0C);
  EXPECT_EQ(f[5], 0xFE);
  EXPECT_THROW(EncodeCommand(c, 0), std::invalid_argument);
}

TEST(SpiCodec, ClampStepsRoundsSaturatesAndRejectsNaN) {
  EXPECT_EQ(ClampSteps(599.6, 800), 600);
  EXPECT_EQ(ClampSteps(-0.4, 800), 0);
  EXPECT_EQ(ClampSteps(1e9, 800), 800);
  EXPECT_EQ(ClampSteps(-1e9, 800), -800);
  EXPECT_EQ(ClampSteps(std::nan(""), 800), 0);
  EXPECT_THROW(ClampSteps(1.0, -5), std::invalid_argument);
}

TEST(SpiCodec, DecodesSensorsAtFigure26Offsets) {
  const Frame received = {
      0x01, 0x00, 0x02, 0x00, 0xC8, 0x00, 0xFF, 0x0F,  // ir0..3 = 1, 2, 200, 4095
      0x00, 0x00, 0x10, 0x00, 0xFB, 0xFF, 0x2C, 0x01,  // ir4..7 = 0, 16, -5, 300
      0xE8, 0x07, 0x00, 0x08, 0x18, 0xF8,              // acc = 2024, 2048, -2024
      0x64, 0x00, 0x65, 0x00, 0x66, 0x00,              // mic = 100, 101, 102
      0x10, 0x0F, 0x11, 0x0F, 0x12, 0x0F, 0x13, 0x0F,  // amb0..3 = 3856..3859
      0x14, 0x0F, 0x15, 0x0F, 0x16, 0x0F, 0x17, 0x0F,  // amb4..7 = 3860..3863
      0x39, 0x30,                                      // tacl = 12345
      0xC7, 0xCF,                                      // tacr = -12345
      0x34, 0x0D,                                      // batt = 3380
  };
  const Sensors s = DecodeSensors(received);
  EXPECT_EQ(s.ir, (std::array<int16_t, 8>{1, 2, 200, 4095, 0, 16, -5, 300}));
  EXPECT_EQ(s.acc, (std::array<int16_t, 3>{2024, 2048, -2024}));
  EXPECT_EQ(s.mic, (std::array<int16_t, 3>{100, 101, 102}));
  EXPECT_EQ(s.amb, (std::array<int16_t, 8>{3856, 3857, 3858, 3859, 3860, 3861, 3862, 3863}));
  EXPECT_EQ(s.tacl, 12345);
  EXPECT_EQ(s.tacr, -12345);
  EXPECT_EQ(s.batt, 3380);
}

TEST(SpiCodec, DspicSeesTheLinuxBufferShiftedByOneWord) {
  // Bytes on the wire for cmd = set_motor, left = 600, right = 600.
  Frame wire{};
  wire[0] = 0x01;
  wire[2] = 0x58;
  wire[3] = 0x02;
  wire[4] = 0x58;
  wire[5] = 0x02;
  wire[48] = 0xAA;  // the Linux dummy word: must fall off the dsPIC's buffer
  wire[49] = 0x55;
  const auto dspic = DspicReceiveBuffer(wire, /*previous_word0=*/0x1234);
  EXPECT_EQ(dspic[0], 0x1234);  // Figure 2-7's dummy: never written by this exchange
  EXPECT_EQ(dspic[1], 0x0001);  // cmd
  EXPECT_EQ(dspic[2], 600);     // left_motor
  EXPECT_EQ(dspic[3], 600);     // right_motor
  for (std::size_t i = 4; i < kWords; ++i) EXPECT_EQ(dspic[i], 0) << "word " << i;
  const Command c = DspicReadCommand(dspic);
  EXPECT_EQ(c.cmd, cmd_bit::kSetMotor);
  EXPECT_EQ(c.left_steps_s, 600);
  EXPECT_EQ(c.right_steps_s, 600);
}

TEST(SpiCodec, LinuxEncoderAndDspicDecoderAgreeThroughTheShift) {
  Command c;
  c.cmd = cmd_bit::kSetMotor | cmd_bit::kSetLed;
  c.left_steps_s = -123;
  c.right_steps_s = 456;
  c.leds = led_bit::kFront | led_bit::kRing0;
  c.led_cycle = -7;
  EXPECT_EQ(DspicReadCommand(DspicReceiveBuffer(EncodeCommand(c))), c);
}

TEST(SpiCodec, ABufferLaidOutLikeFigure27WouldBeMisreadByTheDspic) {
  // The classic mistake: writing the dsPIC's own layout (dummy first) on the
  // Linux side. The dsPIC then reads the speed word as its cmd.
  Frame wrong{};
  SetWord(wrong, 1, cmd_bit::kSetMotor);
  SetWord(wrong, 2, 600);
  const Command c = DspicReadCommand(DspicReceiveBuffer(wrong));
  EXPECT_EQ(c.cmd, 0);             // set_motor lost
  EXPECT_EQ(c.left_steps_s, 1);    // the cmd word became the left speed
  EXPECT_EQ(c.right_steps_s, 600);  // the left speed became the right speed
}

TEST(SpiCodec, DspicReplyIsNotShifted) {
  Sensors s;
  s.ir = {10, 20, 30, 40, 50, 60, 70, 80};
  s.acc = {-1, -2, -3};
  s.mic = {7, 8, 9};
  s.amb = {100, 101, 102, 103, 104, 105, 106, 107};
  s.tacl = -32768;
  s.tacr = 32767;
  s.batt = 4000;
  const Frame f = DspicEncodeSensors(s);
  EXPECT_EQ(f[0], 10);    // ir0 in word 0, as the Linux rxbuf expects
  EXPECT_EQ(f[44], 0x00);  // tacl = 0x8000 in word 22
  EXPECT_EQ(f[45], 0x80);
  EXPECT_EQ(f[48], 0xA0);  // batt 4000 = 0x0FA0 in word 24
  EXPECT_EQ(f[49], 0x0F);
  EXPECT_EQ(DecodeSensors(f), s);
}

// The Linux side's structs as the extension board's C code declares them
// (Figure 2-6, bit fields of struct cmd_t / led_cmd_t in declaration order),
// laid out by this compiler's ABI: the codec's bytes must be the same. On an
// ARM build this checks the board's ABI (the EABI allocates bit fields from
// bit 0 and is little-endian, like x86-64).
struct FigCmd {
  uint16_t set_motor : 1, set_led : 1, reset : 1, cal_ir : 1, cal_acc : 1, read_ir : 1, read_light : 1,
      read_mic : 1, read_acc : 1, reserved : 7;
};
struct FigLedCmd {
  uint16_t led0 : 1, led1 : 1, led2 : 1, led3 : 1, led4 : 1, led5 : 1, led6 : 1, led7 : 1, bodyled : 1,
      frontled : 1, reserved : 6;
};
struct FigTxbuf {
  FigCmd cmd;
  int16_t left_motor;
  int16_t right_motor;
  FigLedCmd led_cmd;
  int16_t led_cycle;
  int16_t reserved[19];
  int16_t dummy;
};
struct FigRxbuf {
  int16_t ir[8], acc[3], mic[3], amb[8], tacl, tacr, batt;
};
static_assert(sizeof(FigTxbuf) == kBytes && sizeof(FigRxbuf) == kBytes);

TEST(SpiCodec, MatchesTheFigureStructsAsTheCompilerLaysThemOut) {
  FigTxbuf tx{};
  tx.cmd.set_motor = 1;
  tx.cmd.read_acc = 1;
  tx.cmd.cal_ir = 1;
  tx.left_motor = -321;
  tx.right_motor = 777;
  tx.led_cmd.led3 = 1;
  tx.led_cmd.frontled = 1;
  tx.led_cycle = 12;
  Frame from_struct;
  std::memcpy(from_struct.data(), &tx, kBytes);
  Command c;
  c.cmd = cmd_bit::kSetMotor | cmd_bit::kReadAcc | cmd_bit::kCalIr;
  c.left_steps_s = -321;
  c.right_steps_s = 777;
  c.leds = (led_bit::kRing0 << 3) | led_bit::kFront;
  c.led_cycle = 12;
  EXPECT_EQ(EncodeCommand(c), from_struct);

  FigRxbuf rx{};
  for (int i = 0; i < 8; ++i) rx.ir[i] = static_cast<int16_t>(100 * i - 50);
  rx.acc[2] = -2000;
  rx.mic[1] = 55;
  rx.amb[7] = 3999;
  rx.tacl = -30000;
  rx.tacr = 30000;
  rx.batt = 3210;
  Frame received;
  std::memcpy(received.data(), &rx, kBytes);
  const Sensors s = DecodeSensors(received);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.ir[i], rx.ir[i]);
  EXPECT_EQ(s.acc[2], -2000);
  EXPECT_EQ(s.mic[1], 55);
  EXPECT_EQ(s.amb[7], 3999);
  EXPECT_EQ(s.tacl, -30000);
  EXPECT_EQ(s.tacr, 30000);
  EXPECT_EQ(s.batt, 3210);
}

}  // namespace
}  // namespace swarm::body::spi
