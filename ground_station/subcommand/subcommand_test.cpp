// cli::Subcommand: registration in order, the parsed one found and run with
// its parsed options, defaults kept, and a subcommand with its own.
#include "ground_station/subcommand/subcommand.h"

#include <algorithm>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

namespace swarm::cli {
namespace {

struct CountArgs {
  int n = 7;
  std::string name;
};

void AddCountOptions(CLI::App& sub, CountArgs& a) {
  sub.add_option("-n", a.n, "a number")->capture_default_str();
  sub.add_option("NAME", a.name, "a name");
}

// Runs `command_line` on `app` (CLI11 takes the arguments last first).
void Parse(CLI::App& app, std::vector<std::string> command_line) {
  std::reverse(command_line.begin(), command_line.end());
  app.parse(command_line);
}

TEST(Subcommand, TheParsedOneRunsWithItsOptionsAndTheOthersKeepTheirDefaults) {
  CLI::App app;
  CountArgs seen_one, seen_two;
  Subcommands commands;
  commands.push_back(MakeSubcommand<CountArgs>(app, "one", "first", AddCountOptions, [&](const CountArgs& a) {
    seen_one = a;
    return 11;
  }));
  commands.push_back(MakeSubcommand<CountArgs>(app, "two", "second", AddCountOptions, [&](const CountArgs& a) {
    seen_two = a;
    return 22;
  }));
  ASSERT_EQ(FindParsed(commands), nullptr);
  Parse(app, {"two", "-n", "3", "bob"});
  EXPECT_FALSE(commands[0]->parsed());
  ASSERT_EQ(FindParsed(commands), commands[1].get());
  EXPECT_EQ(FindParsed(commands)->Run(), 22);
  EXPECT_EQ(seen_two.n, 3);
  EXPECT_EQ(seen_two.name, "bob");
  EXPECT_EQ(commands[0]->Run(), 11);  // never parsed: the struct's defaults
  EXPECT_EQ(seen_one.n, 7);
}

TEST(Subcommand, HelpListsThemInRegistrationOrderWithTheDefaultsTheStructHolds) {
  CLI::App app;
  Subcommands commands;
  commands.push_back(MakeSubcommand<CountArgs>(app, "zeta", "registered first", AddCountOptions,
                                               [](const CountArgs&) { return 0; }));
  commands.push_back(MakeSubcommand<CountArgs>(app, "alpha", "registered second", AddCountOptions,
                                               [](const CountArgs&) { return 0; }));
  const std::string help = app.help();
  EXPECT_LT(help.find("zeta"), help.find("alpha")) << help;
  EXPECT_NE(app.get_subcommand("zeta")->help().find("=7"), std::string::npos);
}

// A subcommand with its own: they live in its struct, its work runs the parsed one.
void AddChildren(CLI::App& parent, Subcommands& children) {
  children.push_back(MakeSubcommand<CountArgs>(parent, "child", "a child", AddCountOptions,
                                               [](const CountArgs& a) { return a.n; }));
}

int RunChild(const Subcommands& children) {
  Subcommand* child = FindParsed(children);
  return child ? child->Run() : -1;
}

TEST(Subcommand, ANestedSubcommandRunsThroughItsParent) {
  CLI::App app;
  Subcommands commands;
  commands.push_back(MakeSubcommand<Subcommands>(app, "parent", "has a child", AddChildren, RunChild));
  Parse(app, {"parent", "child", "-n", "5"});
  ASSERT_NE(FindParsed(commands), nullptr);
  EXPECT_EQ(FindParsed(commands)->Run(), 5);

  CLI::App alone;
  Subcommands parent_only;
  parent_only.push_back(MakeSubcommand<Subcommands>(alone, "parent", "has a child", AddChildren, RunChild));
  Parse(alone, {"parent"});
  EXPECT_EQ(FindParsed(parent_only)->Run(), -1);
}

}  // namespace
}  // namespace swarm::cli
