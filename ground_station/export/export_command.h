// `swarm-gs export LOG --mcap OUT.mcap [--topics T,...] [--from-s A] [--to-s B]
//                 [--grid-period-s P] [--no-progress]`
//
// Writes a trial log as MCAP for Foxglove, Lichtblick and PlotJuggler: swarm-gs
// copies the log and runs the analysis on it (export_inputs.h), then the Node
// tool tools/mcap_export (the official @mcap/core writer, sql.js for SQLite,
// Foxglove's OMG IDL CDR serializer) writes the file; README.md "Looking at a
// trial elsewhere" lists its channels.
// The tool is found at $SWARM_MCAP_EXPORTER, else in the source tree this
// binary was built from; node is $SWARM_NODE, else `node` on PATH.
// Exit codes: 0 ok, 1 bad log or export failure (message on stderr), 2 usage.
#pragma once

#include <memory>
#include <string>

#include "ground_station/subcommand/subcommand.h"

namespace swarm::exporter {

struct ExportArgs {
  std::string log_path;
  std::string mcap_path;
  std::string topics;  // comma-separated channel topics (a trailing '*' matches a prefix); empty: all
  double from_s = -1.0;  // trial time window, s; < 0: from the start
  double to_s = -1.0;    // < 0: to the end
  double grid_period_s = 1.0;
  bool no_progress = false;
};

// Registers "export" on `app`; its Run() installs the stop signals and runs
// RunExportCommand.
std::unique_ptr<cli::Subcommand> AddExportCommand(CLI::App& app);

int RunExportCommand(const ExportArgs& args);

}  // namespace swarm::exporter
