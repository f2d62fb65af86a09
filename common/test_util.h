// Test-only helpers shared by every folder's tests: a fresh temporary
// directory, the message of an exception and an assertion on it, the parts a
// text lacks, polling a condition with a deadline.
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <thread>

#include <gtest/gtest.h>

namespace swarm::common::testing {

// <tmp>/<name>_<pid> (ctest runs each gtest case as its own process, in
// parallel), emptied; created unless `create` is false.
inline std::filesystem::path FreshTempDir(const std::string& name, bool create = true) {
  const auto d = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  if (create) std::filesystem::create_directories(d);
  return d;
}

// The what() of the `E` that `f()` throws, "" when it throws nothing.
template <typename E, typename F>
std::string WhatOf(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

// The `parts` that are not in `text`, one a line; "" when it has them all
// (EXPECT_EQ(MissingParts(json, {...}), "") names what is missing).
inline std::string MissingParts(const std::string& text, std::initializer_list<const char*> parts) {
  std::string missing;
  for (const char* p : parts) {
    if (text.find(p) == std::string::npos) missing += std::string(p) + "\n";
  }
  return missing;
}

// Success when `f()` throws an `E` whose what() contains `part`; the failure
// says what it threw instead.
template <typename E, typename F>
::testing::AssertionResult ThrowsWith(F f, std::string_view part) {
  try {
    f();
  } catch (const E& e) {
    if (std::string_view(e.what()).find(part) != std::string_view::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "threw \"" << e.what() << "\", without \"" << part << "\"";
  }
  return ::testing::AssertionFailure() << "threw nothing (expected \"" << part << "\")";
}

// Polls `done()` every 20 ms until it holds (true), or false once `timeout`
// has passed. For conditions nothing signals (DDS matching, files appearing).
template <typename Done>
bool PollUntil(Done done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace swarm::common::testing
