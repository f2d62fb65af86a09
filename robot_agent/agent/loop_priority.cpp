#include "robot_agent/agent/loop_priority.h"

#include <pthread.h>
#include <sched.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarm::agent {

std::string SetLoopThreadPriority(int priority) {
  if (priority < 0 || priority > kMaxLoopPriority) {
    throw std::invalid_argument("loop priority " + std::to_string(priority) + ": must be 0 (normal) or 1.." +
                                std::to_string(kMaxLoopPriority) + " (SCHED_FIFO)");
  }
  if (priority == 0) return "";
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) return "";
  std::string why = "SCHED_FIFO priority " + std::to_string(priority) + ": " + std::strerror(err);
  if (err == EPERM) why += " (needs root, CAP_SYS_NICE or LimitRTPRIO)";
  return why;
}

}  // namespace swarm::agent
