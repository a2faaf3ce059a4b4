// export as a user runs it: the three formats, the URDF's mesh files beside it,
// and bad options or destinations that exit 2 and write nothing.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

namespace {

using unpile::test::Cli;
using unpile::test::quote;
using unpile::test::Result;
using unpile::test::slurp;

std::string allShapes() { return quote(std::string(UNPILE_TEST_DATA) + "/io/all_shapes.json"); }

TEST_F(Cli, ExportWritesEachFormat) {
  ASSERT_EQ(run("export " + allShapes() + " --format mjcf --out pile.xml").status, 0);
  const std::string mjcf = slurp(path("pile.xml"));
  EXPECT_NE(mjcf.find("<mujoco model=\"all_shapes\">"), std::string::npos);
  EXPECT_NE(mjcf.find("<body name=\"box\""), std::string::npos);

  ASSERT_EQ(run("export " + allShapes() + " --format obj --out pile.obj").status, 0);
  EXPECT_NE(slurp(path("pile.obj")).find("\no cyl8\n"), std::string::npos);

  const Result r = run("export " + allShapes() + " --format urdf --out pile.urdf");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string urdf = slurp(path("pile.urdf"));
  // Every mesh the URDF names is there, relative to it.
  std::size_t meshes = 0;
  for (std::size_t at = urdf.find("filename=\""); at != std::string::npos; at = urdf.find("filename=\"", at + 1)) {
    const std::size_t from = at + 10;
    const std::string file = urdf.substr(from, urdf.find('"', from) - from);
    EXPECT_EQ(file.rfind("pile_meshes/", 0), 0u) << file;
    EXPECT_TRUE(std::filesystem::is_regular_file(path(file))) << file;
    ++meshes;
  }
  EXPECT_GT(meshes, 0u);
}

TEST_F(Cli, ExportRefusesBadOptionsAndWritesNothing) {
  Result r = run("export " + allShapes() + " --format sdf --out pile.sdf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
  r = run("export " + allShapes() + " --format mjcf --out no/such/folder/pile.xml");
  EXPECT_EQ(r.status, 1);
  r = run("export " + quote(std::string(UNPILE_TEST_DATA) + "/cli/bad_size.json") + " --format obj --out pile.obj");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_TRUE(files().empty());
}

}  // namespace
