// vicon_bridge: Vicon Tracker UDP object stream (or a recorded CSV export)
// onto the DDS topic mocap/pose (MocapPose, best-effort, keyed by subject).
//
//   vicon_bridge --source udp [--port 51001] [--bind ADDR] [--rate-hz 100]
//   vicon_bridge --source csv FILE [--speed X|max]
//   common: [--map VICON=NAME ... | --map FILE.yaml] [--pass-unmapped]
//           [--dds fastdds|cyclonedds] [--domain N] [--dds-config FILE]
//           [--log-level info] [--stats-period-s 5]
// See vicon_bridge/README.md.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/angles.h"
#include "common/logging.h"
#include "common/signals.h"
#include "swarm_dds/dds_cli.h"
#include "swarm_dds/participant.h"
#include "vicon_bridge/bridge.h"
#include "vicon_bridge/csv_recording.h"
#include "vicon_bridge/rotation.h"

namespace {

using namespace swarm;

struct Args {
  std::string source;
  std::vector<std::string> csv_file;  // positional after --source csv
  int port = 51001;
  std::string bind_address = "0.0.0.0";
  double rate_hz = 100.0;
  std::string speed = "1";
  std::vector<std::string> maps;
  bool pass_unmapped = false;
  common::DdsCliOptions dds_cli;
  double stats_period_s = 5.0;
  bool keep_absent = false;
  double wait_for_reader_s = -1;  // default: 0 for udp, 3 for csv
};

void AddOptions(CLI::App& app, Args& a) {
  app.add_option("--source", a.source, "udp (live Tracker stream) or csv (recorded export)")
      ->required()
      ->check(CLI::IsMember({"udp", "csv"}));
  app.add_option("file", a.csv_file, "CSV file (with --source csv)");
  app.add_option("--port", a.port, "UDP port Tracker sends to (udp)")->check(CLI::Range(0, 65535));
  app.add_option("--bind", a.bind_address, "local IPv4 address to bind, or a multicast group (udp)");
  app.add_option("--rate-hz", a.rate_hz, "Tracker frame rate in Hz, for t_ns = frame / rate (udp)");
  app.add_option("--speed", a.speed, "replay speed factor, or 'max' (csv)");
  app.add_option("--map", a.maps, "VICON=PUBLISHED subject mapping, or a YAML map file (repeatable)")
      ->allow_extra_args(false);  // one value per --map, so a following FILE stays positional
  app.add_flag("--pass-unmapped", a.pass_unmapped, "with --map, also publish unmapped subjects under their own name");
  app.add_flag("--no-absent-occluded", a.keep_absent, "do not publish subjects missing from a frame as occluded (udp)");
  common::AddDdsCliOptions(app, a.dds_cli);  // --dds, --domain, --dds-config, --log-level
  app.add_option("--stats-period-s", a.stats_period_s, "seconds between stream stats lines");
  app.add_option("--wait-for-reader-s", a.wait_for_reader_s,
                 "before publishing, wait up to this long for a matched mocap/pose reader (default: udp 0, csv 3)");
}

// The --map entries: VICON=PUBLISHED pairs and YAML map files.
vicon::SubjectMap LoadSubjects(const Args& a) {
  vicon::SubjectMap subjects;
  for (const std::string& m : a.maps) {
    if (m.find('=') == std::string::npos && (m.ends_with(".yaml") || m.ends_with(".yml"))) {
      subjects.LoadYamlFile(m);
    } else {
      subjects.AddEntry(m);
    }
  }
  if (a.pass_unmapped) subjects.set_pass_unmapped(true);
  return subjects;
}

// Best-effort samples written before discovery matches a reader are lost:
// waits up to wait_s for one (or a stop request).
void WaitForReader(dds::Writer<wire::MocapPose>& writer, double wait_s) {
  for (double waited_s = 0; waited_s < wait_s && writer.MatchedReaders() == 0 && !common::StopRequested();
       waited_s += 0.01) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The writer matching a reader does not mean the reader has matched the
  // writer yet (discovery is per side); until it has, it drops our samples.
  if (wait_s > 0 && writer.MatchedReaders() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(500));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vicon_bridge: Vicon Tracker UDP object stream / CSV export -> DDS mocap/pose"};
  Args args;
  AddOptions(app, args);
  CLI11_PARSE(app, argc, argv);

  try {
    common::SetupLogging("vicon_bridge", args.dds_cli.log_level);
    common::InstallStopSignals();
    vicon::SubjectMap subjects = LoadSubjects(args);

    // Validate the source options before joining DDS.
    vicon::UdpBridgeOptions udp_options;
    vicon::ReplayOptions replay_options;
    std::unique_ptr<vicon::CsvRecording> recording;
    if (args.source == "udp") {
      if (!args.csv_file.empty()) throw std::invalid_argument("a file argument only goes with --source csv");
      udp_options.udp.port = args.port;
      udp_options.udp.bind_address = args.bind_address;
      udp_options.poses.frame_rate_hz = args.rate_hz;
      udp_options.poses.report_absent_as_occluded = !args.keep_absent;
      udp_options.stats_period_s = args.stats_period_s;
      udp_options.Validate();
    } else {
      if (args.csv_file.size() != 1) throw std::invalid_argument("--source csv needs exactly one FILE");
      replay_options = vicon::ParseReplaySpeed(args.speed);
      recording = std::make_unique<vicon::CsvRecording>(vicon::ReadViconCsv(args.csv_file[0]));
      spdlog::info("csv {}: section {}, {} subjects, {} frames at {} Hz", args.csv_file[0], recording->section,
                   recording->subjects.size(), recording->frames.size(), recording->frame_rate_hz);
    }

    auto participant = dds::Participant::Create(common::MakeParticipantOptions(args.dds_cli, "vicon_bridge"));
    dds::Writer<wire::MocapPose> writer(*participant);
    // A replay waits (briefly) so a recorder gets the first frames.
    WaitForReader(writer, args.wait_for_reader_s >= 0 ? args.wait_for_reader_s : args.source == "csv" ? 3.0 : 0.0);
    uint64_t write_failures = 0;
    const bool log_samples = spdlog::should_log(spdlog::level::debug);
    auto sink = [&](const wire::MocapPose& pose) {
      if (!writer.Write(pose)) ++write_failures;
      if (log_samples) {
        const double yaw_deg = RadToDeg(vicon::YawFromQuaternion({pose.qx, pose.qy, pose.qz, pose.qw}));
        spdlog::debug("pose subject={} frame={} t_ns={} x_m={:.4f} y_m={:.4f} z_m={:.4f} yaw_deg={:.2f} occluded={}",
                      pose.subject, pose.frame, pose.t_ns, pose.x_m, pose.y_m, pose.z_m, yaw_deg, pose.occluded);
      }
    };

    if (args.source == "udp") {
      vicon::UdpBridge bridge(udp_options, std::move(subjects), sink,
                              [](const std::string& line) { spdlog::info("stats {}", line); });
      spdlog::info("listening on {}:{} (Tracker rate {} Hz), publishing mocap/pose via {} domain {}",
                   args.bind_address, bridge.port(), args.rate_hz, args.dds_cli.dds, args.dds_cli.domain);
      bridge.Run(common::StopRequested);
    } else {
      const vicon::CsvBridgeResult result = vicon::ReplayCsvToSink(
          *recording, replay_options, vicon::SteadyReplayClock(), std::move(subjects), sink, common::StopRequested);
      spdlog::info("stats {}", result.SummaryLine());
    }
    if (write_failures > 0) spdlog::warn("DDS write failures: {}", write_failures);
    common::SetShutdownStage("leaving the DDS domain (deleting the mocap writer and the participant)");
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
