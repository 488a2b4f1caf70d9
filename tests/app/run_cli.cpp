#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <sys/wait.h>
#include <unistd.h>
#include <fstream>
#include <memory>
#include <sstream>

namespace ab::test {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "attrblocks_test";
  // The process id keeps concurrent runs of the same test (several checkouts on one machine) apart.
  auto dir = std::filesystem::temp_directory_path() / ("attrblocks_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<nlohmann::json> jsonRecords(const std::string& out) {
  std::vector<nlohmann::json> records;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) records.push_back(nlohmann::json::parse(line));
  return records;
}

std::string writeFile(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  auto p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

CliResult runCli(const std::vector<std::string>& args) { return runCliWith({}, args); }

CliResult runCliWith(const std::vector<std::string>& prefix, const std::vector<std::string>& args) {
  static int counter = 0;
  auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  auto outPath = dir / ("ab_cli_out_" + tag), errPath = dir / ("ab_cli_err_" + tag);
  std::string cmd;
  for (const auto& p : prefix) cmd += quote(p) + " ";
  cmd += quote(AB_EXECUTABLE);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " </dev/null >" + quote(outPath.string()) + " 2>" + quote(errPath.string());
  int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(outPath);
  r.err = slurp(errPath);
  std::filesystem::remove(outPath);
  std::filesystem::remove(errPath);
  return r;
}

Png readPng(const std::string& path) {
  Png png;
  int channels = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data(stbi_load(path.c_str(), &png.width, &png.height, &channels, 3),
                                                       stbi_image_free);
  if (!data) return png;
  for (int i = 0; i < png.width * png.height; ++i) {
    const unsigned char* p = data.get() + 3 * i;
    png.pixels.push_back((p[0] << 16) | (p[1] << 8) | p[2]);
    png.colours.insert(png.pixels.back());
  }
  return png;
}

}  // namespace ab::test
