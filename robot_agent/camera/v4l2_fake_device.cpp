#include "robot_agent/camera/v4l2_fake_device.h"

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include <opencv2/imgproc.hpp>

namespace swarm::camera {

namespace {

// mmap offsets of the buffers (what QUERYBUF reports in m.offset).
constexpr uint32_t kOffsetStep = 1u << 20;

const char* IoctlName(unsigned long request) {
  switch (request) {
    case VIDIOC_QUERYCAP: return "QUERYCAP";
    case VIDIOC_S_FMT: return "S_FMT";
    case VIDIOC_G_FMT: return "G_FMT";
    case VIDIOC_REQBUFS: return "REQBUFS";
    case VIDIOC_QUERYBUF: return "QUERYBUF";
    case VIDIOC_QBUF: return "QBUF";
    case VIDIOC_DQBUF: return "DQBUF";
    case VIDIOC_STREAMON: return "STREAMON";
    case VIDIOC_STREAMOFF: return "STREAMOFF";
    default: return "?";
  }
}

int BytesPerPixel(uint32_t f) {
  if (f == V4L2_PIX_FMT_RGB24 || f == V4L2_PIX_FMT_BGR24) return 3;
  if (f == V4L2_PIX_FMT_GREY) return 1;
  return 2;
}

int Errno(int err) {
  errno = err;
  return -1;
}

uint8_t Clamp8(double v) { return static_cast<uint8_t>(std::clamp(v + 0.5, 0.0, 255.0)); }

}  // namespace

void EncodeYuv422(const cv::Mat& bgr, bool uyvy, uint8_t* out, std::size_t bytes_per_line) {
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    uint8_t* o = out + static_cast<std::size_t>(y) * bytes_per_line;
    for (int x = 0; x + 1 < bgr.cols; x += 2) {
      double yy[2], cb = 0, cr = 0;
      for (int k = 0; k < 2; ++k) {
        const double b = row[x + k][0], g = row[x + k][1], r = row[x + k][2];
        yy[k] = 16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0;
        cb += 128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0;
        cr += 128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0;
      }
      const uint8_t u = Clamp8(cb / 2), v = Clamp8(cr / 2), y0 = Clamp8(yy[0]), y1 = Clamp8(yy[1]);
      if (uyvy) {
        o[0] = u, o[1] = y0, o[2] = v, o[3] = y1;
      } else {
        o[0] = y0, o[1] = u, o[2] = y1, o[3] = v;
      }
      o += 4;
    }
  }
}

FakeV4l2Device::FakeV4l2Device(FakeV4l2Options options, FrameGenerator frames)
    : options_(std::move(options)), frames_(std::move(frames)) {
  format_.width = static_cast<uint32_t>(options_.max_width_px);
  format_.height = static_cast<uint32_t>(options_.max_height_px);
  format_.pixelformat = options_.formats.empty() ? V4L2_PIX_FMT_UYVY : options_.formats.front();
}

int FakeV4l2Device::Open(const char* path, int /*flags*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (options_.path != path) return Errno(ENOENT);
  const int fd = next_fd_++;
  fds_[fd] = true;
  return fd;
}

int FakeV4l2Device::Close(int fd) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fds_.erase(fd)) return Errno(EBADF);
  // Closing the last descriptor ends streaming and frees unmapped buffers.
  if (fds_.empty()) {
    streaming_ = false;
    queue_.clear();
  }
  return 0;
}

void FakeV4l2Device::FailNext(unsigned long request, int err) {
  std::lock_guard<std::mutex> lock(mutex_);
  fail_next_[request] = err;
}

void FakeV4l2Device::SetStalled(bool stalled) {
  std::lock_guard<std::mutex> lock(mutex_);
  stalled_ = stalled;
}

void FakeV4l2Device::CorruptNextFrame() {
  std::lock_guard<std::mutex> lock(mutex_);
  corrupt_next_ = true;
}

int FakeV4l2Device::Ioctl(int fd, unsigned long request, void* arg) {
  std::lock_guard<std::mutex> lock(mutex_);
  calls_.push_back(IoctlName(request));
  if (!fds_.count(fd)) return Errno(EBADF);
  if (auto it = fail_next_.find(request); it != fail_next_.end()) {
    const int err = it->second;
    fail_next_.erase(it);
    return Errno(err);
  }
  return DoIoctl(request, arg);
}

int FakeV4l2Device::DoIoctl(unsigned long request, void* arg) {
  switch (request) {
    case VIDIOC_QUERYCAP: {
      auto* cap = static_cast<v4l2_capability*>(arg);
      *cap = v4l2_capability{};
      std::snprintf(reinterpret_cast<char*>(cap->driver), sizeof cap->driver, "swarm-fake");
      std::snprintf(reinterpret_cast<char*>(cap->card), sizeof cap->card, "fake e-puck camera");
      cap->capabilities = options_.capabilities | V4L2_CAP_DEVICE_CAPS;
      cap->device_caps = options_.capabilities;
      return 0;
    }
    case VIDIOC_S_FMT: return SetFormat(static_cast<v4l2_format*>(arg));
    case VIDIOC_G_FMT: {
      auto* f = static_cast<v4l2_format*>(arg);
      if (f->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return Errno(EINVAL);
      f->fmt.pix = format_;
      return 0;
    }
    case VIDIOC_REQBUFS: return RequestBuffers(static_cast<v4l2_requestbuffers*>(arg));
    case VIDIOC_QUERYBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || b->memory != V4L2_MEMORY_MMAP || b->index >= buffers_.size()) {
        return Errno(EINVAL);
      }
      b->length = static_cast<uint32_t>(buffers_[b->index].data.size());
      b->m.offset = b->index * kOffsetStep;
      b->flags = buffers_[b->index].queued ? V4L2_BUF_FLAG_QUEUED : 0;
      return 0;
    }
    case VIDIOC_QBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || b->memory != V4L2_MEMORY_MMAP || b->index >= buffers_.size() ||
          buffers_[b->index].queued) {
        return Errno(EINVAL);
      }
      buffers_[b->index].queued = true;
      queue_.push_back(b->index);
      return 0;
    }
    case VIDIOC_DQBUF: return Dequeue(static_cast<v4l2_buffer*>(arg));
    case VIDIOC_STREAMON:
      if (*static_cast<int*>(arg) != V4L2_BUF_TYPE_VIDEO_CAPTURE || buffers_.empty()) return Errno(EINVAL);
      streaming_ = true;
      return 0;
    case VIDIOC_STREAMOFF:
      if (*static_cast<int*>(arg) != V4L2_BUF_TYPE_VIDEO_CAPTURE) return Errno(EINVAL);
      // STREAMOFF returns every buffer to the application, dequeued.
      streaming_ = false;
      for (Buffer& b : buffers_) b.queued = false;
      queue_.clear();
      return 0;
    default:
      return Errno(ENOTTY);
  }
}

int FakeV4l2Device::SetFormat(v4l2_format* f) {
  if (f->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return Errno(EINVAL);
  if (!buffers_.empty()) return Errno(EBUSY);  // format is fixed while buffers exist
  v4l2_pix_format& p = f->fmt.pix;
  const auto& fm = options_.formats;
  if (std::find(fm.begin(), fm.end(), p.pixelformat) == fm.end()) p.pixelformat = fm.empty() ? V4L2_PIX_FMT_UYVY : fm.front();
  p.width = std::clamp<uint32_t>(p.width & ~1u, 16, static_cast<uint32_t>(options_.max_width_px));
  p.height = std::clamp<uint32_t>(p.height, 16, static_cast<uint32_t>(options_.max_height_px));
  p.field = V4L2_FIELD_NONE;
  // Rows padded to 32 bytes, as many drivers do: the reader must use bytesperline.
  p.bytesperline = (p.width * static_cast<uint32_t>(BytesPerPixel(p.pixelformat)) + 31u) & ~31u;
  p.sizeimage = p.bytesperline * p.height;
  format_ = p;
  return 0;
}

int FakeV4l2Device::RequestBuffers(v4l2_requestbuffers* r) {
  if (r->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || r->memory != V4L2_MEMORY_MMAP) return Errno(EINVAL);
  if (streaming_) return Errno(EBUSY);
  for (const Buffer& b : buffers_) {
    if (b.maps > 0) return Errno(EBUSY);  // still mapped
  }
  buffers_.clear();
  queue_.clear();
  r->count = std::min<uint32_t>(r->count, static_cast<uint32_t>(options_.max_buffers));
  buffers_.resize(r->count);
  for (Buffer& b : buffers_) b.data.assign(format_.sizeimage, 0);
  return 0;
}

void FakeV4l2Device::Fill(Buffer& buffer, uint32_t sequence) {
  cv::Mat bgr = frames_ ? frames_(sequence) : cv::Mat();
  const int w = static_cast<int>(format_.width), h = static_cast<int>(format_.height);
  if (bgr.empty()) bgr = cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  if (bgr.cols != w || bgr.rows != h) cv::resize(bgr, bgr, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  uint8_t* out = buffer.data.data();
  const std::size_t bpl = format_.bytesperline;
  switch (format_.pixelformat) {
    case V4L2_PIX_FMT_UYVY: EncodeYuv422(bgr, true, out, bpl); break;
    case V4L2_PIX_FMT_YUYV: EncodeYuv422(bgr, false, out, bpl); break;
    case V4L2_PIX_FMT_BGR24:
    case V4L2_PIX_FMT_RGB24: {
      cv::Mat dst(h, w, CV_8UC3, out, bpl);
      if (format_.pixelformat == V4L2_PIX_FMT_RGB24) {
        cv::cvtColor(bgr, dst, cv::COLOR_BGR2RGB);
      } else {
        bgr.copyTo(dst);
      }
      break;
    }
    case V4L2_PIX_FMT_GREY: {
      cv::Mat dst(h, w, CV_8UC1, out, bpl);
      cv::cvtColor(bgr, dst, cv::COLOR_BGR2GRAY);
      break;
    }
    default: break;  // a format nobody can decode (MJPG in tests): leave the bytes
  }
}

int FakeV4l2Device::Dequeue(v4l2_buffer* b) {
  if (b->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || b->memory != V4L2_MEMORY_MMAP || !streaming_) return Errno(EINVAL);
  if (stalled_ || queue_.empty()) return Errno(EAGAIN);
  const uint32_t index = queue_.front();
  queue_.pop_front();
  Buffer& buffer = buffers_[index];
  buffer.queued = false;
  Fill(buffer, sequence_);
  b->index = index;
  b->bytesused = format_.sizeimage;
  b->sequence = sequence_++;
  b->field = V4L2_FIELD_NONE;
  b->flags = V4L2_BUF_FLAG_DONE;
  if (corrupt_next_) {
    b->flags |= V4L2_BUF_FLAG_ERROR;
    corrupt_next_ = false;
  }
  return 0;
}

void* FakeV4l2Device::Mmap(std::size_t length, int /*prot*/, int flags, int fd, off_t offset) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto index = static_cast<std::size_t>(offset) / kOffsetStep;
  if (!fds_.count(fd) || !(flags & MAP_SHARED) || offset % kOffsetStep != 0 || index >= buffers_.size() ||
      length != buffers_[index].data.size()) {
    errno = EINVAL;
    return MAP_FAILED;
  }
  ++buffers_[index].maps;
  return buffers_[index].data.data();
}

int FakeV4l2Device::Munmap(void* addr, std::size_t length) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Buffer& b : buffers_) {
    if (b.data.data() == addr && b.data.size() == length && b.maps > 0) {
      --b.maps;
      return 0;
    }
  }
  return Errno(EINVAL);
}

int FakeV4l2Device::PollIn(int fd, int timeout_ms) {
  bool stalled;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fds_.count(fd)) return Errno(EBADF);
    stalled = stalled_ || !streaming_ || queue_.empty();
  }
  if (!stalled) return 1;
  std::this_thread::sleep_for(std::chrono::milliseconds(std::max(timeout_ms, 0)));
  return 0;
}

FakeV4l2Device::Snapshot FakeV4l2Device::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  int mappings = 0;
  for (const Buffer& b : buffers_) mappings += b.maps;
  return {calls_, static_cast<int>(fds_.size()), mappings, streaming_, sequence_};
}

}  // namespace swarm::camera
