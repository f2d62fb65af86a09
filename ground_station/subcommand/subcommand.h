// One subcommand of a command line (`swarm-gs sweep`, `swarm-gs keys`, ...).
//
// Constructing one registers it and its options on a CLI11 App; after
// parsing, the one the command line chose runs. swarm-gs's main
// (ground_station/cli) keeps a list of them and runs the parsed one
// (FindParsed); the stand-alone swarm-sweep runs its one. A folder's command
// header exposes `std::unique_ptr<cli::Subcommand> AddFooCommand(CLI::App& app)`.
//
// Most commands are an ArgsSubcommand (MakeSubcommand): options that fill one
// struct, and work that is a function of it. One with subcommands of its own
// (`keys init`, `sweep merge`) keeps them in its struct (a Subcommands list
// its options function fills) and its work runs FindParsed's.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace swarm::cli {

class Subcommand {
 public:
  virtual ~Subcommand() = default;
  Subcommand(const Subcommand&) = delete;
  Subcommand& operator=(const Subcommand&) = delete;

  // True when the command line chose this subcommand.
  bool parsed() const;
  // Runs it; returns the process's exit code.
  virtual int Run() = 0;

 protected:
  // Adds the subcommand `name` to `app`; the derived constructor adds its
  // options to sub().
  Subcommand(CLI::App& app, const std::string& name, const std::string& description);
  CLI::App& sub() const { return *sub_; }

 private:
  CLI::App* sub_;  // owned by the App it was added to
};

// A subcommand whose options fill an `Args` (`add_options(sub, args)` at
// registration) and whose work is `work(args)`.
template <typename Args>
class ArgsSubcommand final : public Subcommand {
 public:
  using AddOptions = void (*)(CLI::App& sub, Args& args);
  using Work = std::function<int(const Args& args)>;

  ArgsSubcommand(CLI::App& app, const std::string& name, const std::string& description, AddOptions add_options,
                 Work work)
      : Subcommand(app, name, description), work_(std::move(work)) {
    add_options(sub(), args_);  // after args_ exists: options read their defaults from it
  }
  int Run() override { return work_(args_); }

 private:
  Args args_;
  Work work_;
};

using Subcommands = std::vector<std::unique_ptr<Subcommand>>;

// The one of `commands` the command line chose, nullptr if none.
Subcommand* FindParsed(const Subcommands& commands);

template <typename Args>
std::unique_ptr<Subcommand> MakeSubcommand(CLI::App& app, const std::string& name, const std::string& description,
                                           typename ArgsSubcommand<Args>::AddOptions add_options,
                                           typename ArgsSubcommand<Args>::Work work) {
  return std::make_unique<ArgsSubcommand<Args>>(app, name, description, add_options, std::move(work));
}

}  // namespace swarm::cli
