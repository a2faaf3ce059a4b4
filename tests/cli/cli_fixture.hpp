#pragma once
// Runs the unpile binary as a user would, in a fresh temporary folder per test.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace unpile::test {

namespace fs = std::filesystem;

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The bundled examples and test data: paths, and paths quoted for a command line.
inline std::string examplePath(const std::string& name) {
  return std::string(UNPILE_TEST_DATA) + "/../../examples/" + name;
}
inline std::string quotedExample(const std::string& name) { return quote(examplePath(name)); }
inline std::string quotedData(const std::string& name) { return quote(std::string(UNPILE_TEST_DATA) + "/" + name); }
inline std::string quotedStack3() { return quotedData("analysis/stack3.json"); }  // A under B under C on a floor

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The lines of a text, without their line ends.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The cells of a CSV line whose cells hold no commas or quotes.
inline std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

struct Result {
  int status = -1;
  std::string out, err;
  nlohmann::json outJson() const { return nlohmann::json::parse(out); }
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("unpile_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `unpile ARGS` in the temporary directory; `input` (if any) is fed on stdin.
  Result run(const std::string& args, const std::string& input = "") const {
    std::string cmd = "cd " + quote(dir_.string()) + " && " + quote(UNPILE_BINARY) + " " + args + " >" +
                      quote((dir_ / ".stdout").string()) + " 2>" + quote((dir_ / ".stderr").string());
    if (!input.empty()) cmd += " <" + quote(input);
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(dir_ / ".stdout");
    r.err = slurp(dir_ / ".stderr");
    fs::remove(dir_ / ".stdout");
    fs::remove(dir_ / ".stderr");
    return r;
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Writes `text` to a file in the temporary directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name).string();
  }

  // Files in the temporary directory (to see that nothing was written).
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

}  // namespace unpile::test
