#include "robot_agent/body/body_registry.h"

#include <stdexcept>

#include "robot_agent/body/board_body_factory.h"
#include "robot_agent/body/replay_body.h"
#include "robot_agent/body/sim_body.h"

namespace swarm::body {

void BodyRegistry::Add(const std::string& name, BodyFactory factory) {
  if (!factories_.emplace(name, std::move(factory)).second) {
    throw std::invalid_argument("body registry: body '" + name + "' registered twice");
  }
}

std::unique_ptr<Body> BodyRegistry::Make(const std::string& name, const BodyContext& context) const {
  const auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const std::string& n : Names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("--body " + name + ": unknown body (known: " + known + ")");
  }
  return it->second(context);
}

std::vector<std::string> BodyRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

namespace {

// One line per body. Other bodies (sim, epuck-spi) add theirs here.
void RegisterBuiltinBodies(BodyRegistry& r) {
  r.Add("replay", MakeReplayBody);
  r.Add("epuck-spi", MakeEpuckSpiBody);
  r.Add("pipuck", MakePipuckBody);
  r.Add("sim", MakeSimBody);
}

}  // namespace

BodyRegistry& BuiltinBodies() {
  static BodyRegistry* registry = [] {
    auto* r = new BodyRegistry;
    RegisterBuiltinBodies(*r);
    return r;
  }();
  return *registry;
}

}  // namespace swarm::body
