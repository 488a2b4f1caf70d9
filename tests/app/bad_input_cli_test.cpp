// tests/data/bad/: every malformed input (tests/data/bad/make_bad_inputs.py writes most of them; the
// STEP/IGES mutants are fuzzing finds) is refused the same way: exit status 2, exactly one line on stderr
// that starts with the file's path ("FILE: " or "FILE:LINE: ") and holds no control characters, nothing
// on stdout, no output file, and all of it within a time and memory limit.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

namespace ab::test {
namespace {

namespace fs = std::filesystem;

const fs::path kBad = fs::path(AB_SOURCE_DIR) / "tests" / "data" / "bad";

std::vector<std::string> lines(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The inputs: every entry of tests/data/bad except the side files (.args, .env) and the generator.
std::vector<fs::path> inputs() {
  static const std::set<std::string> side = {".args", ".env", ".expect", ".py"};
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kBad))
    if (!side.count(e.path().extension().string())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BadInputCli, CorpusHasAtLeastFortyInputs) { EXPECT_GE(inputs().size(), 40u); }

TEST(BadInputCli, EveryInputIsRefusedInOneLineWithStatus2) {
  for (const fs::path& input : inputs()) {
    SCOPED_TRACE(input.filename().string());
    const fs::path out = scratchDir() / "out";
    fs::create_directories(out);
    fs::path argsFile = input, envFile = input;
    argsFile.replace_extension(".args");
    envFile.replace_extension(".env");
    std::vector<std::string> args = {"export", "{FILE}", "-o", "{OUT}/out.ply"};
    if (fs::exists(argsFile)) args = lines(argsFile);
    for (std::string& a : args) {
      a = replaceAll(replaceAll(replaceAll(a, "{FILE}", input.string()), "{OUT}", out.string()), "{DIR}",
                     kBad.string());
      a = replaceAll(a, "\\n", "\n");
    }
    // 120 s and 4 GiB of address space at most (not under ASan, which reserves terabytes up front).
    std::vector<std::string> prefix = {"timeout", "120"};
#ifndef AB_SANITIZED
    prefix.insert(prefix.end(), {"prlimit", "--as=4294967296", "--"});
#endif
    if (fs::exists(envFile)) {
      prefix.push_back("env");
      for (const std::string& kv : lines(envFile)) prefix.push_back(kv);
    }
    const CliResult r = runCliWith(prefix, args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_TRUE(std::none_of(r.err.begin(), r.err.end() - 1, [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
        << r.err;
    // The file named first: the input, or the path the arguments give (a missing file); NAME.expect
    // replaces that for refusals of an option value, which name the option.
    fs::path expectFile = input;
    expectFile.replace_extension(".expect");
    const std::string named = fs::exists(expectFile) ? lines(expectFile).at(0) : args[1] + ":";
    EXPECT_EQ(r.err.rfind(named, 0), 0u) << "expected '" << named << "' first in: " << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << "output written for " << input;
  }
}

}  // namespace
}  // namespace ab::test
