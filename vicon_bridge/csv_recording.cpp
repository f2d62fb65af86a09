#include "vicon_bridge/csv_recording.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace swarm::vicon {
namespace {

struct Line {
  int number = 0;
  std::vector<std::string> cells;
};

std::string TrimCell(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\"");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\"");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> SplitCells(std::string_view line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(TrimCell(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool IsBlank(const Line& line) {
  for (const auto& c : line.cells) {
    if (!c.empty()) return false;
  }
  return true;
}

const std::string& Cell(const Line& line, size_t i) {
  static const std::string kEmpty;
  return i < line.cells.size() ? line.cells[i] : kEmpty;
}

[[noreturn]] void Fail(const std::string& path, int line, const std::string& message) {
  throw std::invalid_argument(path + ":" + std::to_string(line) + ": " + message);
}

bool ParseDouble(const std::string& s, double& value) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

std::string StripNamePrefix(const std::string& cell) {
  for (std::string_view prefix : {"Global Angle ", "Global Position ", "Global Rotation ", "Global Translation "}) {
    if (cell.rfind(prefix, 0) == 0) return TrimCell(std::string_view(cell).substr(prefix.size()));
  }
  return cell;
}

// Column indices of one subject's block; -1 = absent.
struct SubjectColumns {
  std::string name;
  int name_column = 0;
  std::array<int, 3> t{-1, -1, -1};
  std::array<int, 3> r{-1, -1, -1};
  std::array<double, 3> t_scale_to_mm{1, 1, 1};
  std::array<double, 3> r_scale_to_rad{1, 1, 1};
};

// The lines of `text` (a UTF-8 BOM dropped), as views into it: split into
// cells only when looked at, so a long recording costs its text plus the
// frames, not a string per cell.
std::vector<std::string_view> SplitLines(const std::string& text) {
  std::vector<std::string_view> raw_lines;
  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // UTF-8 BOM
  while (!rest.empty()) {
    const size_t newline = rest.find('\n');
    raw_lines.push_back(rest.substr(0, newline));
    if (newline == std::string_view::npos) break;
    rest.remove_prefix(newline + 1);
  }
  return raw_lines;
}

Line LineAt(const std::vector<std::string_view>& raw_lines, size_t i) {
  return Line{static_cast<int>(i + 1), SplitCells(raw_lines[i])};
}

// A section header: a word in the first cell, nothing else on the line.
bool IsSectionHeader(const Line& line, std::string_view word) {
  return !line.cells.empty() && line.cells[0] == word &&
         std::all_of(line.cells.begin() + 1, line.cells.end(), [](const std::string& c) { return c.empty(); });
}

// The section read: its header line's index and its name.
struct Section {
  size_t header = 0;
  std::string name;
};

// The section header: "Objects", else "Segments", else "Trajectories", with
// its four rows (rate, names, labels, units) after it.
Section FindSection(const std::vector<std::string_view>& raw_lines, const std::string& path) {
  const size_t n_lines = raw_lines.size();
  for (std::string_view wanted : {"Objects", "Segments", "Trajectories"}) {
    for (size_t i = 0; i < n_lines; ++i) {
      // Cheap pre-check before splitting the line.
      if (raw_lines[i].substr(0, wanted.size()) != wanted) continue;
      if (!IsSectionHeader(LineAt(raw_lines, i), wanted)) continue;
      if (i + 4 >= n_lines) {
        Fail(path, static_cast<int>(n_lines),
             "section '" + std::string(wanted) + "' ends before its rate, names, labels and units rows");
      }
      return Section{i, std::string(wanted)};
    }
  }
  Fail(path, 1, "no 'Objects', 'Segments' or 'Trajectories' section header (is this a Vicon CSV export?)");
}

double ParseFrameRate(const Line& rate_line, const std::string& path) {
  double rate_hz = 0;
  if (!ParseDouble(Cell(rate_line, 0), rate_hz) || !(rate_hz > 0) || !std::isfinite(rate_hz)) {
    Fail(path, rate_line.number, "expected the frame rate in Hz (a positive number), got '" + Cell(rate_line, 0) + "'");
  }
  return rate_hz;
}

// The frame column, by its label.
int FindFrameColumn(const Line& labels_line, const std::string& path) {
  for (size_t i = 0; i < labels_line.cells.size(); ++i) {
    if (labels_line.cells[i] == "Frame") return static_cast<int>(i);
  }
  Fail(path, labels_line.number, "no 'Frame' column label");
}

// Subject blocks: a name cell opens a block that runs to the next different name.
std::vector<SubjectColumns> FindSubjects(const Line& names_line, const std::string& path) {
  std::vector<SubjectColumns> subjects;
  for (size_t i = 0; i < names_line.cells.size(); ++i) {
    if (names_line.cells[i].empty()) continue;
    const std::string name = StripNamePrefix(names_line.cells[i]);
    if (name.empty()) continue;
    if (subjects.empty() || subjects.back().name != name) {
      for (const auto& s : subjects) {
        if (s.name == name) {
          Fail(path, names_line.number, "subject '" + name + "' appears in two separate column blocks");
        }
      }
      subjects.push_back(SubjectColumns{name, static_cast<int>(i)});
    }
  }
  if (subjects.empty()) Fail(path, names_line.number, "no subject names in the names row");
  return subjects;
}

// The factor from column c's unit to mm (a translation) or rad (a rotation);
// no unit is mm or rad.
double UnitScale(const std::string& unit, bool is_rotation, size_t c, const std::string& label,
                 const SubjectColumns& sub, const Line& units_line, const std::string& path) {
  if (is_rotation) {
    if (unit == "rad" || unit.empty()) return 1.0;
    if (unit == "deg") return std::numbers::pi / 180.0;
    Fail(path, units_line.number, "column " + std::to_string(c + 1) + " (" + label + " of '" + sub.name +
                                      "'): unknown rotation unit '" + unit + "' (expected rad or deg)");
  }
  if (unit == "mm" || unit.empty()) return 1.0;
  if (unit == "m") return 1000.0;
  Fail(path, units_line.number, "column " + std::to_string(c + 1) + " (" + label + " of '" + sub.name +
                                    "'): unknown length unit '" + unit + "' (expected mm or m)");
}

// The translation and rotation columns of `sub`'s block [sub.name_column,
// end), and their units; a block needs TX, TY, TZ and all or none of RX, RY,
// RZ (none only in a Trajectories section).
void MapSubjectColumns(SubjectColumns& sub, size_t end, const Line& labels_line, const Line& units_line,
                       const std::string& section, const std::string& path) {
  static const std::array<std::string_view, 3> kT{"TX", "TY", "TZ"}, kXyz{"X", "Y", "Z"}, kR{"RX", "RY", "RZ"};
  for (size_t c = static_cast<size_t>(sub.name_column); c < end; ++c) {
    const std::string& label = Cell(labels_line, c);
    int* slot = nullptr;
    double* scale = nullptr;
    bool is_rotation = false;
    for (int k = 0; k < 3; ++k) {
      if (label == kT[k] || label == kXyz[k]) { slot = &sub.t[k]; scale = &sub.t_scale_to_mm[k]; }
      if (label == kR[k]) { slot = &sub.r[k]; scale = &sub.r_scale_to_rad[k]; is_rotation = true; }
    }
    if (slot == nullptr) continue;  // other columns (quality, helical, ...) are ignored
    if (*slot >= 0) {
      Fail(path, labels_line.number, "subject '" + sub.name + "': label '" + label + "' appears twice");
    }
    *slot = static_cast<int>(c);
    *scale = UnitScale(Cell(units_line, c), is_rotation, c, label, sub, units_line, path);
  }
  const bool has_t = sub.t[0] >= 0 && sub.t[1] >= 0 && sub.t[2] >= 0;
  const int n_r = (sub.r[0] >= 0) + (sub.r[1] >= 0) + (sub.r[2] >= 0);
  if (!has_t) Fail(path, labels_line.number, "subject '" + sub.name + "': missing TX, TY or TZ column");
  if (n_r != 0 && n_r != 3) Fail(path, labels_line.number, "subject '" + sub.name + "': needs all of RX, RY, RZ");
  if (n_r == 0 && section != "Trajectories") {
    Fail(path, labels_line.number, "subject '" + sub.name + "': no RX, RY, RZ columns");
  }
}

// One subject's pose in a data row, mm and rad; an empty cell makes it
// occluded (pose zeroed); a column the block lacks reads 0.
TrackerObject ReadObject(const Line& line, const SubjectColumns& sub, const std::string& path, bool* occluded_out) {
  TrackerObject object{};
  object.name = sub.name;
  bool occluded = false;
  auto read = [&](int column, double scale, double& out, const char* label) {
    if (column < 0) {
      out = 0.0;
      return;
    }
    const std::string& cell = Cell(line, static_cast<size_t>(column));
    if (cell.empty()) {
      occluded = true;
      return;
    }
    double v = 0;
    if (!ParseDouble(cell, v) || !std::isfinite(v)) {
      Fail(path, line.number, "column " + std::to_string(column + 1) + " (" + label + " of '" + sub.name +
                                  "'): not a finite number '" + cell + "'");
    }
    out = v * scale;
  };
  static const char* kTLabels[3] = {"TX", "TY", "TZ"};
  static const char* kRLabels[3] = {"RX", "RY", "RZ"};
  for (int k = 0; k < 3; ++k) {
    read(sub.t[k], sub.t_scale_to_mm[k], object.translation_mm[k], kTLabels[k]);
    read(sub.r[k], sub.r_scale_to_rad[k], object.rotation_rad[k], kRLabels[k]);
  }
  if (occluded) {
    object.translation_mm = {0, 0, 0};
    object.rotation_rad = {0, 0, 0};
  }
  *occluded_out = occluded;
  return object;
}

// A data row's frame number: a non-negative integer after the previous
// frame's (when `rec` has one). nullopt: the row is the next section's header.
std::optional<uint64_t> ParseFrameNumber(const Line& line, int frame_column, const CsvRecording& rec,
                                         uint64_t previous_frame, const std::string& path) {
  const std::string& frame_cell = Cell(line, static_cast<size_t>(frame_column));
  double frame_value = 0;
  if (!ParseDouble(frame_cell, frame_value)) {
    if (!line.cells.empty() && !line.cells[0].empty() && IsSectionHeader(line, line.cells[0])) return std::nullopt;
    Fail(path, line.number, "column " + std::to_string(frame_column + 1) + " (Frame): not a frame number '" +
                                frame_cell + "'");
  }
  if (frame_value < 0 || frame_value != std::floor(frame_value) || frame_value > 1e15) {
    Fail(path, line.number, "Frame: not a non-negative integer '" + frame_cell + "'");
  }
  const uint64_t frame_number = static_cast<uint64_t>(frame_value);
  if (!rec.frames.empty() && frame_number <= previous_frame) {
    Fail(path, line.number, "Frame " + frame_cell + " is not after the previous frame " +
                                std::to_string(previous_frame));
  }
  return frame_number;
}

}  // namespace

CsvRecording ParseViconCsv(const std::string& text, const std::string& path) {
  const std::vector<std::string_view> raw_lines = SplitLines(text);
  if (raw_lines.empty()) Fail(path, 1, "empty file");
  const Section section = FindSection(raw_lines, path);
  const Line rate_line = LineAt(raw_lines, section.header + 1);
  const Line names_line = LineAt(raw_lines, section.header + 2);
  const Line labels_line = LineAt(raw_lines, section.header + 3);
  const Line units_line = LineAt(raw_lines, section.header + 4);

  CsvRecording rec;
  rec.path = path;
  rec.section = section.name;
  rec.frame_rate_hz = ParseFrameRate(rate_line, path);
  const int frame_column = FindFrameColumn(labels_line, path);
  std::vector<SubjectColumns> subjects = FindSubjects(names_line, path);
  const size_t width = std::max(labels_line.cells.size(), names_line.cells.size());
  for (size_t s = 0; s < subjects.size(); ++s) {
    const size_t end = s + 1 < subjects.size() ? static_cast<size_t>(subjects[s + 1].name_column) : width;
    MapSubjectColumns(subjects[s], end, labels_line, units_line, section.name, path);
    rec.subjects.push_back(subjects[s].name);
  }

  // Data rows until a blank line, the next section or the end.
  uint64_t previous_frame = 0;
  for (size_t i = section.header + 5; i < raw_lines.size(); ++i) {
    const Line line = LineAt(raw_lines, i);
    if (IsBlank(line)) break;
    const std::optional<uint64_t> frame_number = ParseFrameNumber(line, frame_column, rec, previous_frame, path);
    if (!frame_number) break;  // next section header
    CsvFrame frame;
    frame.frame_number = *frame_number;
    frame.line = line.number;
    previous_frame = frame.frame_number;
    for (const SubjectColumns& sub : subjects) {
      bool occluded = false;
      frame.objects.push_back(ReadObject(line, sub, path, &occluded));
      frame.occluded.push_back(occluded);
    }
    rec.frames.push_back(std::move(frame));
  }
  if (rec.frames.empty()) Fail(path, units_line.number + 1, "no data rows after the units row");
  return rec;
}

CsvRecording ReadViconCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the CSV file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseViconCsv(text.str(), path);
}

}  // namespace swarm::vicon
