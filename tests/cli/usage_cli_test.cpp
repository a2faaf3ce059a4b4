// Usage mistakes as a user makes them: a mistyped command is answered with the
// nearest one, an out-of-range number in plain words, an option that needs
// another is refused; and --help shows the defaults.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

namespace {

using unpile::test::Cli;
using unpile::test::lines;
using unpile::test::quotedStack3;
using unpile::test::Result;

// Exit 2, nothing on stdout, nothing written, exactly `line` on stderr.
void expectUsageLine(const Result& r, const std::string& line) {
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, line + "\n");
}

TEST_F(Cli, MistypedCommandSuggestsTheNearest) {
  struct Typo {
    std::string typed, meant;
  };
  // A substitution, a missing letter, an extra letter, two swapped letters.
  for (const Typo& t : std::vector<Typo>{{"analyse", "analyze"}, {"agre", "agree"}, {"refinee", "refine"},
                                         {"plna", "plan"}, {"oracel", "oracle"}}) {
    SCOPED_TRACE(t.typed);
    expectUsageLine(run(t.typed + " " + quotedStack3() + " --out X.json"),
                    "unpile: unknown command '" + t.typed + "'; did you mean '" + t.meant + "'?");
    EXPECT_TRUE(files().empty());
  }
  // Nothing near: no guess.
  expectUsageLine(run("frobnicate " + quotedStack3()), "unpile: unknown command 'frobnicate' (see unpile --help)");
  expectUsageLine(run("xy"), "unpile: unknown command 'xy' (see unpile --help)");
  // Options before the command do not hide it.
  expectUsageLine(run("--no-such-flag analyse"), "unpile: unknown command 'analyse'; did you mean 'analyze'?");
}

TEST_F(Cli, OutOfRangeNumbersAreSaidInPlainWords) {
  struct Case {
    std::string args, message;
  };
  const std::string s = quotedStack3();
  const std::vector<Case> cases = {
      {"analyze " + s + " --threads -1", "--threads: -1 must be >= 0"},
      {"plan " + s + " --contact-tolerance 0", "--contact-tolerance: 0 must be > 0"},
      {"analyze " + s + " --contact-band -0.01", "--contact-band: -0.01 must be >= 0"},
      {"analyze " + s + " --friction-edges 2", "--friction-edges: 2 must be from 3 to 64"},
      {"analyze " + s + " --verify -3", "--verify: -3 must be from 0 to 10000"},
      {"oracle " + s + " --threads -2", "--threads: -2 must be >= 0"},
      {"oracle " + s + " --duration -0.5", "--duration: -0.5 must be > 0"},
      {"agree " + s + " --max-listed -1", "--max-listed: -1 must be >= 0"},
      {"generate --threads -1", "--threads: -1 must be >= 0"},
      {"generate --count 0", "--count: 0 must be from 1 to 1e+06"},
      {"generate --count 1000000000000", "--count: 1000000000000 must be from 1 to 1e+06"},  // was: GBs, then bad_alloc
      {"generate --seed -1", "--seed: '-1' must be an integer from 0 to 18446744073709551615"},  // was: 2^64 - 1
      {"perturb " + s + " --seed 18446744073709551616",
       "--seed: '18446744073709551616' must be an integer from 0 to 18446744073709551615"},
      {"scan " + s + " --position nan 0 0", "--position: nan must be from -1e+06 to 1e+06"},  // was: Embree abort
      {"scan " + s + " --look-at 1e40 0 0", "--look-at: 1e40 must be from -1e+06 to 1e+06"},
      {"refine " + s + " --max-nodes 0", "--max-nodes: 0 must be > 0"},
      {"perturb " + s + " --sigma-t -1", "--sigma-t: -1 must be >= 0"},
      {"scan " + s + " --threads -1", "--threads: -1 must be >= 0"},
      {"analyze " + s + " --threads many", "--threads: 'many' is not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    expectUsageLine(run(c.args + " --out X.json"), "unpile: " + c.message + " (see unpile --help)");
    EXPECT_TRUE(files().empty());
  }
}

// Options whose bad values could only be seen together, or late: exit 2, nothing written.
TEST_F(Cli, DatasetBoundsAreBadInputNotFailures) {
  expectUsageLine(run("generate --objects 10001 --out X.json"), "unpile: --objects: at most 10000 per pile, got '10001'");
  expectUsageLine(run("generate --count 3 --seed 18446744073709551615 --out-dir set"),
                  "unpile: field '--seed': with --count 3 the last seed would pass 2^64 - 1");
  expectUsageLine(run("generate --seed-range -1:5 --out-dir set"),
                  "unpile: field '--seed-range': expected A:B with A < B, got '-1:5'");
  expectUsageLine(run("generate --seed-range 0:2000000 --out-dir set"),
                  "unpile: field '--seed-range': at most 1000000 seeds, got '0:2000000'");
  EXPECT_TRUE(files().empty());
}

TEST_F(Cli, OracleFormatWithoutAgreeIsAnError) {
  const Result r = run("oracle " + quotedStack3() + " --format table --out X.json");
  expectUsageLine(r, "unpile: --format requires --agree (see unpile --help)");
  EXPECT_TRUE(files().empty());
  // With --agree it is what it says.
  const Result agreed = run("oracle " + quotedStack3() + " --agree --format table");
  ASSERT_EQ(agreed.status, 0) << agreed.err;
  EXPECT_NE(agreed.out.find("analyze vs oracle: 1 piles"), std::string::npos) << agreed.out;
}

// One entry per option of `--help`: its first line and the description lines
// that CLI11 wraps under it.
std::vector<std::string> optionEntries(const std::string& help) {
  std::vector<std::string> entries;
  bool in_options = false;
  for (const std::string& line : lines(help)) {
    if (line == "Options:") in_options = true;
    else if (!in_options) continue;
    else if (line.rfind("  -", 0) == 0) entries.push_back(line);
    else if (!entries.empty() && line.rfind("   ", 0) == 0) entries.back() += " " + line;
    else if (line.empty()) in_options = false;
  }
  return entries;
}

std::string entryOf(const std::vector<std::string>& entries, const std::string& option) {
  for (const std::string& e : entries)
    if (e.rfind("  " + option + " ", 0) == 0) return e;
  return "";
}

TEST_F(Cli, HelpShowsTheDefaults) {
  struct Default {
    std::string command, option, shown;
  };
  const std::vector<Default> known = {
      {"analyze", "--contact-tolerance", "=0.005"}, {"analyze", "--friction-edges", "=8"},
      {"analyze", "--analysis", "=cascade"},        {"analyze", "--failure-scope", "=nearest"},
      {"analyze", "--format", "=json"},             {"analyze", "--vertical-tolerance-deg", "=1"},
      {"analyze", "--contact-band", "=0.01"},
      {"generate", "--objects", "=20"},             {"generate", "--seed", "=1"},
      {"generate", "--kind", "=box"},               {"generate", "--segments", "=36"},
      {"generate", "--settle-time", "=30"},         {"generate", "--box-side", "(default 0.2:0.55)"},
      {"oracle", "--duration", "=2"},               {"oracle", "--translation-threshold", "=0.02"},
  };
  for (const std::string command : {"analyze", "generate", "oracle"}) {
    const Result help = run(command + " --help");
    ASSERT_EQ(help.status, 0) << help.err;
    const std::vector<std::string> entries = optionEntries(help.out);
    ASSERT_GT(entries.size(), 5u) << help.out;
    for (const Default& d : known) {
      if (d.command != command) continue;
      SCOPED_TRACE(command + " " + d.option);
      const std::string entry = entryOf(entries, d.option);
      ASSERT_FALSE(entry.empty()) << help.out;
      EXPECT_NE(entry.find(d.shown), std::string::npos) << entry;
    }
    // Every option that takes a value shows its default, except those that have none.
    const std::vector<std::string> without = {"--out", "--seed-range", "--out-dir", "--count"};
    for (const std::string& entry : entries) {
      const std::string option = entry.substr(2, entry.find(' ', 2) - 2);
      const bool flag = entry.find(" TEXT") == std::string::npos && entry.find(" INT") == std::string::npos &&
                        entry.find(" FLOAT") == std::string::npos && entry.find(" UINT") == std::string::npos;
      if (flag || std::find(without.begin(), without.end(), option) != without.end()) continue;
      // CLI11 writes the default after the type: "INT:NONNEGATIVE=0", "TEXT:{json,table}=json".
      const bool shown = std::regex_search(entry, std::regex(R"([A-Z\]\}]=\S)"));
      EXPECT_TRUE(shown || entry.find("(default") != std::string::npos) << command << ": " << entry;
    }
  }
}

}  // namespace
