#pragma once
// runCli: runs the real attrblocks executable with arguments and captures stdout, stderr and the exit
// status, so CLI tests check exactly what a user sees. Also a scratch directory helper for test files.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace ab::test {

struct CliResult {
  int status = -1;
  std::string out, err;
};

// Arguments are single-quoted for the shell; the executable is AB_EXECUTABLE.
CliResult runCli(const std::vector<std::string>& args);
// The same with a command in front of the executable, e.g. {"xvfb-run", "-a"}.
CliResult runCliWith(const std::vector<std::string>& prefix, const std::vector<std::string>& args);

// A fresh empty directory under the system temp dir, unique per test (named after the current test).
std::filesystem::path scratchDir();

// Writes text to dir/name and returns the path.
std::string writeFile(const std::filesystem::path& dir, const std::string& name, const std::string& text);

// The JSON records of a command that prints one per line (probe, pick, samples).
std::vector<nlohmann::json> jsonRecords(const std::string& out);

// A PNG read back with stb_image (RGB); width 0 when it cannot be read.
struct Png {
  int width = 0, height = 0;
  std::vector<unsigned> pixels;  // 0xrrggbb, top row first
  std::set<unsigned> colours;
};
Png readPng(const std::string& path);

}  // namespace ab::test
