// Plugins (src/io/backend_plugin.hpp): the in-tree build's load, and one that
// is not there is an error naming it and the folders searched.
#include "io/backend_plugin.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace unpile {
namespace {

TEST(BackendPlugin, LoadsTheBuiltPluginOnceAndGivesItsEntry) {
  void* first = backendEntry("assimp", "unpileReadMeshFile");
  EXPECT_NE(first, nullptr);
  EXPECT_EQ(backendEntry("assimp", "unpileReadMeshFile"), first);
}

TEST(BackendPlugin, AMissingPluginOrEntryIsAnErrorSayingWhich) {
  try {
    backendEntry("nosuch", "entry");
    FAIL() << "no error";
  } catch (const MissingBackend& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unpile_nosuch-"), std::string::npos) << what;  // the version is in the name
    EXPECT_NE(what.find(".so: not found in "), std::string::npos) << what;
    EXPECT_NE(what.find(UNPILE_TEST_PLUGIN_DIR), std::string::npos) << what;
  }
  try {
    backendEntry("assimp", "noSuchEntry");
    FAIL() << "no error";
  } catch (const MissingBackend& e) {
    EXPECT_NE(std::string(e.what()).find("noSuchEntry"), std::string::npos) << e.what();
  }
}

TEST(BackendPlugin, TheFolderInTheEnvironmentIsSearchedFirst) {
  setenv("UNPILE_PLUGIN_DIR", "/nonexistent/plugins", 1);
  std::string what;
  try {
    backendEntry("nosuch", "entry");
  } catch (const MissingBackend& e) {
    what = e.what();
  }
  unsetenv("UNPILE_PLUGIN_DIR");
  EXPECT_NE(what.find(".so: not found in /nonexistent/plugins "), std::string::npos) << what;
  EXPECT_NE(what.find(UNPILE_TEST_PLUGIN_DIR), std::string::npos) << what;  // the others still follow
}

}  // namespace
}  // namespace unpile
