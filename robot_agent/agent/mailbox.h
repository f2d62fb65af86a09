// A thread-safe FIFO from a DDS callback thread to the control loop. The
// callback only copies the sample in (short, never blocks on the loop).
#pragma once

#include <deque>
#include <mutex>
#include <vector>

namespace swarm::agent {

template <typename T>
class Mailbox {
 public:
  void Post(T value) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(value));
  }
  // Everything posted so far, oldest first.
  std::vector<T> Drain() {
    std::lock_guard lock(mutex_);
    std::vector<T> out(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
    queue_.clear();
    return out;
  }

 private:
  std::mutex mutex_;
  std::deque<T> queue_;
};

}  // namespace swarm::agent
