// The SPI protocol between the e-puck Linux extension board (SPI master) and
// the dsPIC30F6014A on the e-puck mother board (SPI slave), as pure byte
// buffer codecs. Layouts: thesis Figures 2-6 and 2-7 (Liu & Winfield 2011).
//
// One exchange is full duplex: both sides clock 25 16-bit words (50 bytes) at
// once. The Linux side sends
//
//   word 0      cmd          bit field (bit 0 = set_motor ... bit 8 = read_acc)
//   word 1      left_motor   int16, steps/s, + = forward
//   word 2      right_motor  int16, steps/s, + = forward
//   word 3      led_cmd      bit field (bit 0..7 = LED0..7, 8 = body, 9 = front)
//   word 4      led_cycle    int16, blinking rate (firmware units)
//   words 5-23  reserved     zero (makes both buffers 25 words)
//   word 24     dummy        zero; never read by the dsPIC
//
// and receives, in the same exchange,
//
//   words 0-7   ir[8]        proximity, raw 12-bit (LED-on minus LED-off)
//   words 8-10  acc[3]       accelerometer x/y/z, raw ADC
//   words 11-13 mic[3]       microphones 1-3, raw ADC
//   words 14-21 amb[8]       ambient IR, raw 12-bit
//   word 22     tacl         left wheel step counter, int16, wraps
//   word 23     tacr         right wheel step counter, int16, wraps
//   word 24     batt         battery level, raw ADC
//
// The one-word shift: the dsPIC stores the k-th word it receives at index k+1
// of its receive buffer (Figure 2-7 starts with `dummy`), so the Linux buffer
// starts with `cmd` and ends with a `dummy` that falls off the dsPIC's buffer.
// The reply is not shifted (both Figure 2-6's rxbuf and Figure 2-7's txbuf
// start with ir[0]). The dsPIC-side functions below model the slave's view
// so the test double (spi_fake_dspic.h) decodes with Figure 2-7's indices.
//
// Byte order: spidev with 16-bit words transfers arrays of host-order u16;
// every supported board (ARM, x86) is little-endian, so a buffer here holds
// each word low byte first. spi_spidev.cpp refuses to build on big-endian.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace swarm::body::spi {

inline constexpr std::size_t kWords = 25;
inline constexpr std::size_t kBytes = 2 * kWords;
using Frame = std::array<uint8_t, kBytes>;  // one direction of one exchange

// Word indices of the fields in the tables above, in the firmware structs'
// order: each field starts where the one before it ends, and both layouts
// fill the 25 words exactly (checked below).
namespace tx {  // Linux side sends (Figure 2-6)
inline constexpr std::size_t kCmd = 0, kLeftMotor = 1, kRightMotor = 2, kLedCmd = 3, kLedCycle = 4;
inline constexpr std::size_t kReservedFirst = kLedCycle + 1, kReservedCount = 19;
inline constexpr std::size_t kDummy = kReservedFirst + kReservedCount;
}  // namespace tx
namespace rx {  // Linux side receives (Figure 2-6's rxbuf)
inline constexpr std::size_t kIr = 0, kAcc = kIr + 8, kMic = kAcc + 3, kAmb = kMic + 3;
inline constexpr std::size_t kTacl = kAmb + 8, kTacr = kTacl + 1, kBatt = kTacr + 1;
}  // namespace rx
static_assert(tx::kDummy + 1 == kWords, "the command layout must fill the 25 words");
static_assert(rx::kBatt + 1 == kWords, "the sensor layout must fill the 25 words");

// Bits of the cmd word (struct cmd_t: gcc allocates bit fields from bit 0 on
// the little-endian ARM board and on the dsPIC).
namespace cmd_bit {
inline constexpr uint16_t kSetMotor = 1u << 0;
inline constexpr uint16_t kSetLed = 1u << 1;
inline constexpr uint16_t kReset = 1u << 2;
inline constexpr uint16_t kCalIr = 1u << 3;
inline constexpr uint16_t kCalAcc = 1u << 4;
inline constexpr uint16_t kReadIr = 1u << 5;
inline constexpr uint16_t kReadLight = 1u << 6;
inline constexpr uint16_t kReadMic = 1u << 7;
inline constexpr uint16_t kReadAcc = 1u << 8;
inline constexpr uint16_t kKnownMask = 0x01FF;
}  // namespace cmd_bit
// Bits of the led_cmd word (struct led_cmd_t).
namespace led_bit {
inline constexpr uint16_t kRing0 = 1u << 0;  // LED0..LED7 are bits 0..7
inline constexpr uint16_t kBody = 1u << 8;
inline constexpr uint16_t kFront = 1u << 9;
inline constexpr uint16_t kKnownMask = 0x03FF;
}  // namespace led_bit

// Default motor command limit: the stepper drivers are commonly clamped to
// +/-800 steps/s (about 10 cm/s); the e-puck's maximum is about 1000.
inline constexpr int16_t kDefaultMaxStepsPerS = 800;

// What the Linux side asks of the dsPIC in one exchange.
struct Command {
  uint16_t cmd = 0;            // cmd_bit::* flags
  int16_t left_steps_s = 0;    // left wheel, steps/s, + = forward
  int16_t right_steps_s = 0;   // right wheel, steps/s, + = forward
  uint16_t leds = 0;           // led_bit::* flags
  int16_t led_cycle = 0;       // blinking rate, firmware units
  bool operator==(const Command&) const = default;
};

// What the dsPIC reports in one exchange (raw firmware values).
struct Sensors {
  std::array<int16_t, 8> ir{};   // proximity, index = e-puck IR number
  std::array<int16_t, 3> acc{};  // accelerometer x, y, z
  std::array<int16_t, 3> mic{};  // microphones 1, 2, 3
  std::array<int16_t, 8> amb{};  // ambient IR, index = e-puck IR number
  int16_t tacl = 0;              // left wheel steps, wraps at 16 bits
  int16_t tacr = 0;              // right wheel steps
  int16_t batt = 0;              // battery, raw ADC
  bool operator==(const Sensors&) const = default;
};

// Saturates a speed to [-max_steps_s, +max_steps_s]. max_steps_s must be > 0.
int16_t ClampSteps(double steps_s, int16_t max_steps_s);

// Linux side: the 50 bytes to send (Figure 2-6). The motor speeds are
// clamped to +/-max_steps_s here as well, so no caller can put an
// out-of-range speed on the bus. Throws std::invalid_argument if
// max_steps_s <= 0.
Frame EncodeCommand(const Command& command, int16_t max_steps_s = kDefaultMaxStepsPerS);
// Linux side: the sensors in the 50 bytes received (Figure 2-6's rxbuf).
Sensors DecodeSensors(const Frame& received);

// dsPIC side (for the test double and for tests of the shift):
// The dsPIC's 25-word receive buffer after an exchange that clocked in
// `wire` (Figure 2-7's rxbuf): index 0 keeps `previous_word0` (the slave never
// writes it), index k+1 holds wire word k, and wire word 24 is dropped.
std::array<uint16_t, kWords> DspicReceiveBuffer(const Frame& wire, uint16_t previous_word0 = 0);
// The command as the dsPIC reads it from its receive buffer (cmd at index 1).
Command DspicReadCommand(const std::array<uint16_t, kWords>& dspic_rx);
// The bytes the dsPIC clocks out for `sensors` (Figure 2-7's txbuf).
Frame DspicEncodeSensors(const Sensors& sensors);

// Word access in a frame (little-endian words).
uint16_t WordAt(const Frame& frame, std::size_t word_index);
void SetWord(Frame& frame, std::size_t word_index, uint16_t value);

}  // namespace swarm::body::spi
