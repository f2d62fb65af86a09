// Reading a YAML file with errors that name it: "FILE: cannot open ..." when
// it cannot be read, "FILE:LINE: MESSAGE" (1-based line) for bad YAML. For
// the small config files of the agent and the Vicon bridge; the trial spec
// has its own loader (spec/). Header-only: its users link yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

namespace swarm::common {

// The document in `path`; `unreadable` is the message when the file cannot
// be read ("cannot open config file"). Throws std::invalid_argument.
inline YAML::Node LoadYamlFile(const std::string& path, const std::string& unreadable) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": " + unreadable);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace swarm::common
