// The body registry: robot_agent's `--body NAME` picks a factory from here.
//
// To add a body: write its source file with a factory function
//   std::unique_ptr<Body> MakeFooBody(const BodyContext&);
// add the source to robot_agent/CMakeLists.txt (ROBOT_AGENT_BODY_SOURCES or
// your own library linked into robot_agent_bodies), and add one line to
// RegisterBuiltinBodies() in body_registry.cpp. Explicit registration (no
// static initialisers) so a static library's linker cannot drop a body.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "robot_agent/body/body.h"

namespace swarm::dds {
class Participant;
}

namespace swarm::body {

// What a body factory gets from the agent's command line.
struct BodyContext {
  std::string robot_id;              // e.g. "epuck-11"
  std::string config_file;           // --config robot.yaml, may be empty
  std::map<std::string, std::string> options;  // --body-opt key=value (e.g. script=FILE for replay)
  dds::Participant* participant = nullptr;     // the agent's participant (sim body), may be null in tests
};

using BodyFactory = std::function<std::unique_ptr<Body>(const BodyContext&)>;

class BodyRegistry {
 public:
  // Throws std::invalid_argument if the name is already taken.
  void Add(const std::string& name, BodyFactory factory);
  // Throws std::invalid_argument naming the known bodies if `name` is unknown;
  // whatever the factory throws (bad config) passes through.
  std::unique_ptr<Body> Make(const std::string& name, const BodyContext& context) const;
  std::vector<std::string> Names() const;  // sorted

 private:
  std::map<std::string, BodyFactory> factories_;
};

// The registry with every body built into robot_agent.
BodyRegistry& BuiltinBodies();

}  // namespace swarm::body
