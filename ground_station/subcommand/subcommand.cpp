#include "ground_station/subcommand/subcommand.h"

#include <CLI/CLI.hpp>

namespace swarm::cli {

Subcommand::Subcommand(CLI::App& app, const std::string& name, const std::string& description)
    : sub_(app.add_subcommand(name, description)) {}

bool Subcommand::parsed() const { return sub_->parsed(); }

Subcommand* FindParsed(const Subcommands& commands) {
  for (const std::unique_ptr<Subcommand>& command : commands) {
    if (command->parsed()) return command.get();
  }
  return nullptr;
}

}  // namespace swarm::cli
