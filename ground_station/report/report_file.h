// One file of the report being written: opened (truncated) in the report
// directory and listed in ReportFiles in writing order.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "ground_station/report/report.h"

namespace swarm::report {

class ReportFile {
 public:
  // Throws std::runtime_error naming the path when it cannot be opened.
  ReportFile(const std::filesystem::path& dir, const std::string& name, ReportFiles& files);
  std::ofstream& out() { return out_; }
  // Throws std::runtime_error naming the path when a write failed.
  void Close();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace swarm::report
