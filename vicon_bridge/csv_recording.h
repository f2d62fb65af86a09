// Reader for Vicon Tracker and Nexus CSV trajectory exports (docs/epuck.md).
//
// Tracker:                               Nexus:
//   Objects                                Segments        (or Trajectories)
//   100                  <- frame rate     100
//   ,,Global Angle A,,,Global Position A   ,,A:A,,,,,
//   Frame,Sub Frame,RX,RY,RZ,TX,TY,TZ      Frame,Sub Frame,RX,RY,RZ,TX,TY,TZ
//   ,,rad,rad,rad,mm,mm,mm                 ,,deg,deg,deg,mm,mm,mm
//   1,0,0.1,...                            1,0,...
//
// Columns are found by their labels, never by position: a subject's block
// starts at the column carrying its name (the "Global Angle " / "Global
// Position " prefixes are stripped) and runs to the next name; inside it the
// labels RX RY RZ TX TY TZ (or X Y Z for marker trajectories) pick the
// columns. Units come from the units row (mm, m, rad, deg). An empty cell
// makes that subject occluded in that row. Nexus files with several sections
// (Devices, Model Outputs, ...) are searched for "Objects", then "Segments",
// then "Trajectories". Marker trajectories carry no orientation: their
// subjects get zero rotation (identity quaternion).
//
// Every error throws std::invalid_argument as "FILE:LINE: message".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vicon_bridge/tracker_packet.h"

namespace swarm::vicon {

struct CsvFrame {
  uint64_t frame_number = 0;
  int line = 0;                          // 1-based line in the file
  std::vector<TrackerObject> objects;    // one per subject, in CsvRecording::subjects order (wire units)
  std::vector<bool> occluded;            // same size as objects
};

struct CsvRecording {
  std::string path;
  std::string section;                   // "Objects", "Segments" or "Trajectories"
  double frame_rate_hz = 0.0;
  std::vector<std::string> subjects;
  std::vector<CsvFrame> frames;          // file order
};

CsvRecording ReadViconCsv(const std::string& path);
// Same, from text already in memory; `path` is only used in messages.
CsvRecording ParseViconCsv(const std::string& text, const std::string& path);

}  // namespace swarm::vicon
