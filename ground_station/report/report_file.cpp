#include "ground_station/report/report_file.h"

#include <stdexcept>

namespace swarm::report {

ReportFile::ReportFile(const std::filesystem::path& dir, const std::string& name, ReportFiles& files)
    : path_(dir / name) {
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  files.files.push_back(name);
}

void ReportFile::Close() {
  out_.close();
  if (!out_) throw std::runtime_error("error writing " + path_.string());
}

}  // namespace swarm::report
