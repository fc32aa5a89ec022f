#include <gtest/gtest.h>

#include "cli/subcommand_hint.hpp"

using gnc::cli::edit_distance;
using gnc::cli::unknown_subcommand;

namespace {

struct Tool {
  CLI::App app{"test tool", "tool"};
  int domain = 0;
  bool json = false;
  Tool() {
    app.add_option("--domain", domain, "domain");
    app.add_flag("--json", json, "json");
    app.add_subcommand("maneuver", "");
    app.add_subcommand("watch", "");
    app.add_subcommand("alarms", "");
  }
};

}  // namespace

TEST(SubcommandHint, EditDistanceCountsTranspositionsAsOne) {
  EXPECT_EQ(edit_distance("maneuver", "maneuver"), 0u);
  EXPECT_EQ(edit_distance("manuever", "maneuver"), 1u);  // "eu" ↔ "ue"
  EXPECT_EQ(edit_distance("wach", "watch"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(SubcommandHint, NamesTheMistypedWordAndTheClosestSubcommand) {
  Tool t;
  const auto e = unknown_subcommand(t.app, {"--domain", "7", "manuever", "--to", "-XVV"});
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("unknown subcommand 'manuever'"), std::string::npos) << *e;
  EXPECT_NE(e->find("did you mean 'maneuver'?"), std::string::npos) << *e;
  EXPECT_NE(e->find("maneuver, watch, alarms"), std::string::npos) << *e;
  // Far from every name: no guess, still the list.
  const auto far = unknown_subcommand(t.app, {"--json", "telemetry"});
  ASSERT_TRUE(far);
  EXPECT_EQ(far->find("did you mean"), std::string::npos) << *far;
  EXPECT_NE(far->find("'telemetry'"), std::string::npos) << *far;
}

TEST(SubcommandHint, OptionValuesAndKnownSubcommandsAreNotMistaken) {
  Tool t;
  EXPECT_FALSE(unknown_subcommand(t.app, {"--domain", "7", "watch"}));  // 7 is --domain's value
  EXPECT_FALSE(unknown_subcommand(t.app, {"--domain=7", "alarms"}));
  EXPECT_FALSE(unknown_subcommand(t.app, {"--json"}));  // no word at all: CLI11's own message stands
  const auto e = unknown_subcommand(t.app, {"--json", "8"});  // a flag takes no value: 8 was meant as a subcommand
  ASSERT_TRUE(e);
  EXPECT_NE(e->find("'8'"), std::string::npos);
}
