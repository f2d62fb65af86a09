// V4L2 video capture with memory-mapped streaming buffers, straight on the
// kernel interface (no OpenCV videoio): open the device, set the format
// (UYVY by default, as the e-puck's PO3030K/PO6030K deliver), request and
// mmap `buffers` driver buffers, queue them, stream on; each Read() polls,
// dequeues the oldest filled buffer, converts it to 8-bit BGR (OpenCV
// imgproc) and queues it back. All system calls go through V4l2Io, so tests
// run this exact code against a fake device (v4l2_fake_device.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot_agent/camera/camera_config.h"
#include "robot_agent/camera/v4l2_io.h"

namespace swarm::camera {

// The four-character code of a V4L2 pixel format ("UYVY" -> V4L2_PIX_FMT_UYVY).
uint32_t FourCc(const std::string& code);
std::string FourCcName(uint32_t fourcc);
// Formats Read() converts to BGR: UYVY, YUYV, RGB3 (RGB24), BGR3 (BGR24), GREY.
bool CanConvert(uint32_t fourcc);

// What the driver agreed to (it may change the size or refuse the format).
struct V4l2Format {
  // Width of a delivered frame, pixels.
  int width_px = 0;
  // Height of a delivered frame, pixels.
  int height_px = 0;
  // The V4L2 fourcc of its pixels (V4L2_PIX_FMT_*; FourCcName gives "UYVY").
  uint32_t pixel_format = 0;
  // Bytes from the start of one row to the next, padding included.
  int bytes_per_line = 0;
};

class V4l2Capture {
 public:
  // Opens config.device and starts streaming. Throws std::runtime_error
  // "camera.device PATH: WHAT: strerror" on any failure (not a capture device,
  // no streaming, a format this class cannot convert, ...), after undoing
  // what was already set up.
  V4l2Capture(const CaptureConfig& config, V4l2Io& io);
  ~V4l2Capture();  // stream off, unmap, free the buffers, close
  V4l2Capture(const V4l2Capture&) = delete;
  V4l2Capture& operator=(const V4l2Capture&) = delete;

  // The next frame as BGR, waiting at most timeout_ms; false on a timeout, a
  // frame the driver marked as corrupt or a failed ioctl (last_error() says
  // which). The buffer is always queued back.
  bool Read(cv::Mat& bgr, int timeout_ms);
  // Dequeues and requeues `count` frames without converting them.
  void Skip(int count, int timeout_ms);

  const V4l2Format& format() const { return format_; }
  const std::string& last_error() const { return last_error_; }
  uint32_t last_sequence() const { return last_sequence_; }

 private:
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };
  void Setup(const CaptureConfig& config);
  void SetFormat(const CaptureConfig& config);
  void MapBuffers(int count);
  void Teardown() noexcept;
  [[noreturn]] void Fail(const std::string& what) const;
  // Dequeues one filled buffer (index into buffers_), or -1 with last_error_ set.
  int Dequeue(int timeout_ms, uint32_t* bytes_used);
  void Requeue(int index);

  V4l2Io& io_;
  std::string device_;
  int fd_ = -1;
  bool streaming_ = false;
  bool buffers_requested_ = false;
  V4l2Format format_;
  std::vector<Buffer> buffers_;
  std::string last_error_;
  uint32_t last_sequence_ = 0;
};

// Converts one captured buffer to BGR. Returns false if `bytes` is too short
// for the format.
bool ConvertToBgr(const V4l2Format& format, const uint8_t* data, std::size_t bytes, cv::Mat& bgr);

}  // namespace swarm::camera
