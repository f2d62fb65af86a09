// FakeV4l2Device: a test double for a V4L2 capture device at the system-call
// boundary (V4l2Io). It plays the kernel's side of the protocol that
// V4l2Capture speaks (QUERYCAP, S_FMT with the driver's adjustments, REQBUFS,
// QUERYBUF + mmap of its own buffers, QBUF/DQBUF in FIFO order, STREAMON/OFF,
// EINVAL/EBUSY for out-of-order calls), filling each dequeued buffer with a
// BGR frame from a generator, encoded in the negotiated pixel format (UYVY /
// YUYV with BT.601 limited-range YCbCr, as the sensor and OpenCV's decoder
// use). Faults: a failing ioctl, a stalled stream (poll times out), a frame
// flagged corrupt. Used by the camera tests and by the agent's
// `--body-opt camera=fake` dry run; the real device is SystemV4l2Io().
#pragma once

#include <linux/videodev2.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot_agent/camera/v4l2_io.h"

namespace swarm::camera {

struct FakeV4l2Options {
  std::string path = "/dev/video0";
  uint32_t capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  // Formats the device delivers; S_FMT keeps the requested one if listed,
  // else answers with the first (as drivers do).
  std::vector<uint32_t> formats = {V4L2_PIX_FMT_UYVY};
  int max_width_px = 640;  // S_FMT clamps the size to this
  int max_height_px = 480;
  int max_buffers = 4;     // REQBUFS clamps the count to this
};

// The BGR frame (any size; it is resized to the negotiated one) for a sequence number.
using FrameGenerator = std::function<cv::Mat(uint32_t sequence)>;

class FakeV4l2Device final : public V4l2Io {
 public:
  FakeV4l2Device(FakeV4l2Options options, FrameGenerator frames);

  int Open(const char* path, int flags) override;
  int Close(int fd) override;
  int Ioctl(int fd, unsigned long request, void* arg) override;
  void* Mmap(std::size_t length, int prot, int flags, int fd, off_t offset) override;
  int Munmap(void* addr, std::size_t length) override;
  int PollIn(int fd, int timeout_ms) override;

  // Faults. The next call of `request` fails with `err` (once).
  void FailNext(unsigned long request, int err);
  // While stalled no frame arrives: DQBUF gives EAGAIN and poll sleeps out its timeout.
  void SetStalled(bool stalled);
  // The next dequeued frame carries V4L2_BUF_FLAG_ERROR.
  void CorruptNextFrame();

  // Inspection: the device's state, read under one lock (one consistent moment).
  struct Snapshot {
    // The ioctl names in call order ("QUERYCAP", "S_FMT", ...).
    std::vector<std::string> calls;
    // Descriptors opened and not yet closed.
    int open_fds = 0;
    // Buffer mappings not yet unmapped.
    int mappings = 0;
    // Between STREAMON and STREAMOFF.
    bool streaming = false;
    // Frames dequeued so far.
    uint32_t frames_delivered = 0;
  };
  Snapshot snapshot() const;

 private:
  struct Buffer {
    std::vector<uint8_t> data;
    bool queued = false;
    int maps = 0;
  };
  int DoIoctl(unsigned long request, void* arg);
  int SetFormat(v4l2_format* f);
  int RequestBuffers(v4l2_requestbuffers* r);
  int Dequeue(v4l2_buffer* b);
  void Fill(Buffer& buffer, uint32_t sequence);

  FakeV4l2Options options_;
  FrameGenerator frames_;
  mutable std::mutex mutex_;
  int next_fd_ = 100;
  std::map<int, bool> fds_;
  v4l2_pix_format format_{};
  std::vector<Buffer> buffers_;
  std::deque<uint32_t> queue_;  // queued buffer indices, oldest first
  bool streaming_ = false;
  bool stalled_ = false;
  bool corrupt_next_ = false;
  uint32_t sequence_ = 0;
  std::map<unsigned long, int> fail_next_;
  std::vector<std::string> calls_;
};

// BGR to packed 4:2:2 (UYVY or YUYV), BT.601 limited range; the inverse of
// OpenCV's COLOR_YUV2BGR_UYVY / _YUYV. `bgr` must have an even width.
void EncodeYuv422(const cv::Mat& bgr, bool uyvy, uint8_t* out, std::size_t bytes_per_line);

}  // namespace swarm::camera
