#include "robot_agent/body/epuck_spi_body.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace swarm::body {

namespace {
// Ask for every sensor group each exchange; the firmware samples them anyway
// and a cleared bit must not silently freeze a reading.
constexpr uint16_t kReadAll =
    spi::cmd_bit::kReadIr | spi::cmd_bit::kReadLight | spi::cmd_bit::kReadMic | spi::cmd_bit::kReadAcc;
constexpr int16_t kIrMax = 4095;  // 12-bit ADC

// One SPI exchange per transaction. A reply of all 0xFFFF (MISO floating
// high) or with an IR value beyond 12 bits is a failed exchange.
class EpuckSpiLink final : public BoardLink {
 public:
  EpuckSpiLink(std::unique_ptr<spi::SpiDevice> device, int16_t limit_steps_s)
      : device_(std::move(device)), limit_steps_s_(limit_steps_s) {}
  // The last good reply as decoded, in firmware units.
  const spi::Sensors& raw() const { return raw_; }
  BoardSensors Transact(int16_t left_steps_s, int16_t right_steps_s) override;

 private:
  std::unique_ptr<spi::SpiDevice> device_;
  int16_t limit_steps_s_;
  spi::Sensors raw_;
};

BoardSensors EpuckSpiLink::Transact(int16_t left_steps_s, int16_t right_steps_s) {
  spi::Command command;
  command.cmd = spi::cmd_bit::kSetMotor | kReadAll;
  command.left_steps_s = left_steps_s;
  command.right_steps_s = right_steps_s;
  const spi::Frame reply = device_->Transfer(spi::EncodeCommand(command, limit_steps_s_));
  if (std::all_of(reply.begin(), reply.end(), [](uint8_t b) { return b == 0xFF; })) {
    throw spi::SpiError(device_->name() + ": reply is all 0xFFFF: the dsPIC is not answering (off, in reset or unplugged)");
  }
  const spi::Sensors sensors = spi::DecodeSensors(reply);
  BoardSensors out;
  for (std::size_t i = 0; i < sensors.ir.size(); ++i) {
    if (sensors.ir[i] > kIrMax || sensors.ir[i] < -kIrMax) {
      throw spi::SpiError(device_->name() + ": implausible reply: ir[" + std::to_string(i) + "] = " +
                          std::to_string(sensors.ir[i]) + " (12-bit sensor): frame out of step?");
    }
    // Proximity is (LED on) - (LED off); noise can make it slightly negative.
    out.ir[i] = static_cast<uint16_t>(std::clamp<int16_t>(sensors.ir[i], 0, kIrMax));
  }
  out.left_steps = sensors.tacl;
  out.right_steps = sensors.tacr;
  raw_ = sensors;
  return out;
}

}  // namespace

EpuckSpiBody::EpuckSpiBody(const EpuckSpiConfig& config, std::unique_ptr<spi::SpiDevice> device,
                           std::unique_ptr<camera::Camera> camera)
    : BoardBody("epuck-spi", config, /*sensor_period_ticks=*/1,
                MakeBoardLink<EpuckSpiLink>(config, std::move(device), "EpuckSpiBody: no SPI device"),
                std::move(camera)) {}

const spi::Sensors& EpuckSpiBody::raw() const { return static_cast<const EpuckSpiLink&>(link()).raw(); }

}  // namespace swarm::body
