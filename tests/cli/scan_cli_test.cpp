// scan as a user runs it: a sensor that misses the pile is a result (exit 0), with
// a warning on stderr; one that sees it gives none.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace {

using unpile::test::Cli;
using unpile::test::quotedStack3;
using unpile::test::Result;
using nlohmann::json;

TEST_F(Cli, ScanThatSeesNoObjectSaysSoOnStderr) {
  const std::string options = " --sensor ideal --resolution 40 30 --no-visibility";
  // Looking up, away from the stack: nothing is hit.
  Result r = run("scan " + quotedStack3() + options + " --position 0 0 3 --look-at 0 0 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the scan saw no object, only nothing (0 points)"), std::string::npos) << r.err;
  // Looking at the floor beside the stack: only the static floor is hit.
  r = run("scan " + quotedStack3() + options + " --position 1.5 1.5 1 --look-at 1.5 1.5 0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the scan saw no object, only static ones"), std::string::npos) << r.err;
  r = run("scan " + quotedStack3() + options + " --position 2 0 1 --look-at 0 0 0.3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("saw no object"), std::string::npos) << r.err;
}

// The default station sees the pile with every built-in sensor on every built-in
// container, also a pile at the back of an iso20 container beyond the Kinect's
// 3.5 m from the door.
TEST_F(Cli, DefaultStationSeesThePileOnEveryContainer) {
  for (const char* container : {"floor", "pallet", "iso20"}) {
    const std::string pile = std::string("pile_") + container + ".json";
    ASSERT_EQ(run(std::string("generate --container ") + container + " --objects 8 --seed 1 --out " + pile).status, 0);
    for (const char* sensor : {"ideal", "kinect", "sr4000", "fotonic-b70", "lms200-tilt"}) {
      SCOPED_TRACE(std::string(container) + " " + sensor);
      const Result r = run("scan " + pile + " --sensor " + sensor + " --resolution-scale 0.25 --no-visibility");
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.err.find("saw no object"), std::string::npos) << r.err;
      const json report = json::parse(r.out);
      int on_objects = 0;
      for (const json& o : report["objects"])
        if (!o["static"].get<bool>()) on_objects += o["points"].get<int>();
      EXPECT_GT(on_objects, 20);
      EXPECT_GE(report["seen"].size(), 5u);
    }
  }
}

}  // namespace
