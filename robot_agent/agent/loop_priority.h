// Real-time scheduling for the agent's control loop.
//
// The 10 ms loop runs on the thread that calls AgentLoop::Run(). Under normal
// (SCHED_OTHER) scheduling any busy process on a small board delays its
// wake-ups by milliseconds; SCHED_FIFO at a modest priority keeps the period
// within a fraction of a millisecond (figures in README_hardware.md). Only the
// calling thread changes: DDS and camera threads started earlier keep normal
// scheduling, so they cannot starve the board.
#pragma once

#include <string>

namespace swarm::agent {

// 0: normal scheduling (no change). 1..99: SCHED_FIFO at that priority.
constexpr int kMaxLoopPriority = 99;

// Puts the calling thread under SCHED_FIFO at `priority` (1..99); 0 does
// nothing. Returns "" on success, else why not, e.g. "SCHED_FIFO priority 50:
// Operation not permitted (needs root, CAP_SYS_NICE or LimitRTPRIO)".
// Precondition: 0 <= priority <= kMaxLoopPriority (std::invalid_argument).
std::string SetLoopThreadPriority(int priority);

}  // namespace swarm::agent
