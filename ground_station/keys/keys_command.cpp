#include "ground_station/keys/keys_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "ground_station/keys/keys.h"

namespace swarm::keys {
namespace {

// The options of one action (init, add, list, revoke): each registers and
// reads the fields it takes.
struct ActionArgs {
  std::string dir;
  std::string name;
  std::string role;
  int days = 0;  // 0: the default of init (CA) or add (identity)
  std::string streams = "authenticated";
};

void AddInitOptions(CLI::App& init, ActionArgs& a) {
  init.add_option("KEYS_DIR", a.dir, "folder to create (must not exist or be empty)")->required();
  init.add_option("--streams", a.streams,
                  "telemetry, events, mocap and sim topics: authenticated (access control only), signed or "
                  "encrypted; swarm/trial and swarm/status are always signed")
      ->check(CLI::IsMember({"authenticated", "signed", "encrypted"}))
      ->capture_default_str();
  init.add_option("--days", a.days, "CA validity in days (default 3650)")->check(CLI::Range(1, 36500));
}

int Init(const ActionArgs& a) {
  LabOptions options;
  options.streams = ParseStreamProtection(a.streams);
  if (a.days > 0) options.ca_valid_days = a.days;
  InitLab(a.dir, options);
  std::printf("lab keys in %s (trial and status signed, streams %s); next: swarm-gs keys add %s NAME --role ROLE\n",
              a.dir.c_str(), a.streams.c_str(), a.dir.c_str());
  return 0;
}

void AddAddOptions(CLI::App& add, ActionArgs& a) {
  add.add_option("KEYS_DIR", a.dir, "the lab's keys (swarm-gs keys init)")->required()->check(CLI::ExistingDirectory);
  add.add_option("NAME", a.name, "participant name; a robot's is its robot id")->required();
  add.add_option("--role", a.role, "what it may write")
      ->required()
      ->check(CLI::IsMember({"robot", "ground-station", "mocap", "sim", "observer"}));
  add.add_option("--days", a.days, "certificate validity in days (default 365)")->check(CLI::Range(1, 36500));
}

int Add(const ActionArgs& a) {
  IdentityOptions options;
  options.role = ParseRole(a.role);
  if (a.days > 0) options.valid_days = a.days;
  const std::string folder = AddIdentity(a.dir, a.name, options);
  std::printf("%s: %s, writes in partition %s; run with --security %s\n", a.name.c_str(), a.role.c_str(),
              PartitionFor(options.role, a.name).c_str(), folder.c_str());
  return 0;
}

void AddListOptions(CLI::App& list, ActionArgs& a) {
  list.add_option("KEYS_DIR", a.dir, "the lab's keys")->required()->check(CLI::ExistingDirectory);
}

int List(const ActionArgs& a) {
  std::printf("%-20s %-15s %-17s %s\n", "NAME", "ROLE", "EXPIRES (UTC)", "STATE");
  for (const IdentityInfo& i : ListIdentities(a.dir)) {
    std::printf("%-20s %-15s %-17s %s\n", i.name.c_str(), i.role.c_str(), FormatUtc(i.not_after_unix_s, "%Y-%m-%d %H:%M").c_str(),
                i.revoked ? "revoked" : i.expired ? "expired" : "valid");
  }
  return 0;
}

void AddRevokeOptions(CLI::App& revoke, ActionArgs& a) {
  revoke.add_option("KEYS_DIR", a.dir, "the lab's keys")->required()->check(CLI::ExistingDirectory);
  revoke.add_option("NAME", a.name, "identity to revoke")->required();
}

int Revoke(const ActionArgs& a) {
  RevokeIdentity(a.dir, a.name);
  std::printf("%s revoked (its private key is deleted; peers that hold its certificate accept it until it "
              "expires: rotate the lab's keys to cut it off now)\n",
              a.name.c_str());
  return 0;
}

void AddActions(CLI::App& keys, cli::Subcommands& actions) {
  keys.require_subcommand(1);
  actions.push_back(cli::MakeSubcommand<ActionArgs>(
      keys, "init", "Create KEYS_DIR: the trial CA and the signed governance", AddInitOptions, Init));
  actions.push_back(cli::MakeSubcommand<ActionArgs>(
      keys, "add", "Issue NAME's certificate and permissions into KEYS_DIR/NAME", AddAddOptions, Add));
  actions.push_back(cli::MakeSubcommand<ActionArgs>(
      keys, "list", "List KEYS_DIR's identities: role, expiry, revoked", AddListOptions, List));
  actions.push_back(cli::MakeSubcommand<ActionArgs>(
      keys, "revoke", "Revoke NAME (its private key is deleted; see swarm_dds/README.md)", AddRevokeOptions, Revoke));
}

// The chosen action; what it throws is exit 1 with the message.
int RunAction(const cli::Subcommands& actions) {
  try {
    if (cli::Subcommand* action = cli::FindParsed(actions)) return action->Run();
  } catch (const std::exception& e) {
    std::cerr << "swarm-gs keys: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace

std::unique_ptr<cli::Subcommand> AddKeysCommand(CLI::App& app) {
  return cli::MakeSubcommand<cli::Subcommands>(
      app, "keys", "DDS Security keys of a lab: CA, governance, one identity per participant", AddActions, RunAction);
}

}  // namespace swarm::keys
