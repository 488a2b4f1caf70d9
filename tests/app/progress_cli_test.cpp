// Progress on long work (app/progress_line.h): with stderr on a pseudo-terminal (tests/app/
// stderr_on_terminal.py) and the delay lowered to 0 (AB_PROGRESS_AFTER_MS=0), a render of many frames
// shows its progress line (the phase and a percentage, redrawn with "\r", cleared at the end); with stderr
// on a pipe, and with --quiet on the terminal, nothing of it appears, and every run writes the same bytes
// (stdout, stderr and every frame). Every command takes --quiet.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace ab::test {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";
const std::string kOnTerminal = std::string(AB_SOURCE_DIR) + "/tests/app/stderr_on_terminal.py";
constexpr int kFrames = 40;  // a phase of tens of milliseconds: redrawn every millisecond at delay 0

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> renderFrames(const std::filesystem::path& dir, bool quiet) {
  std::vector<std::string> args = {"render",    kExamples + "torus_2x2.scene.json",
                                   "-o",        (dir / "t.png").string(),
                                   "--frames",  std::to_string(kFrames),
                                   "--width",   "200",
                                   "--height",  "150",
                                   "--backend", "cpu"};
  if (quiet) args.push_back("--quiet");
  return args;
}

std::vector<std::string> framesIn(const std::filesystem::path& dir) {
  std::vector<std::string> frames;
  for (int i = 0; i < kFrames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "t_%04d.png", i);
    frames.push_back(slurp((dir / name).string()));
    EXPECT_FALSE(frames.back().empty()) << name;
  }
  return frames;
}

TEST(ProgressCli, TerminalShowsTheLineWhilePipesAndQuietGetTodaysBytes) {
  const auto dir = scratchDir();
  for (const char* sub : {"tty", "tty_quiet", "pipe", "pipe_quiet"}) std::filesystem::create_directories(dir / sub);
  const std::vector<std::string> env = {"env", "AB_PROGRESS_AFTER_MS=0"};
  auto onTerminal = [&](const std::string& sub, bool quiet) {
    std::vector<std::string> prefix = env;
    prefix.insert(prefix.end(), {"python3", kOnTerminal, (dir / (sub + ".out")).string()});
    return runCliWith(prefix, renderFrames(dir / sub, quiet));
  };
  const CliResult tty = onTerminal("tty", false), ttyQuiet = onTerminal("tty_quiet", true);
  const CliResult pipe = runCliWith(env, renderFrames(dir / "pipe", false));
  const CliResult pipeQuiet = runCliWith(env, renderFrames(dir / "pipe_quiet", true));
  for (const CliResult* r : {&tty, &ttyQuiet, &pipe, &pipeQuiet}) ASSERT_EQ(r->status, 0) << r->err;
  // The terminal saw the line: "\r", a phase with its percentage, and the line cleared last.
  EXPECT_NE(tty.out.find('\r'), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("%"), std::string::npos) << tty.out;
  EXPECT_TRUE(tty.out.find("rendering frames: ") != std::string::npos ||
              tty.out.find("tessellating: ") != std::string::npos || tty.out.find("ranges") != std::string::npos)
      << tty.out;
  ASSERT_GE(tty.out.size(), 4u);
  EXPECT_EQ(tty.out.substr(tty.out.size() - 4), "\r\x1b[K");
  // --quiet on the terminal and a pipe show nothing of it: the same stderr (empty here) as --quiet on a pipe.
  EXPECT_EQ(ttyQuiet.out, "");
  EXPECT_EQ(pipe.err, pipeQuiet.err);
  EXPECT_EQ(pipe.err.find('\r'), std::string::npos);
  EXPECT_EQ(pipe.out, pipeQuiet.out);
  EXPECT_EQ(slurp((dir / "tty.out").string()), pipe.out);
  // The pictures do not depend on who watches.
  const std::vector<std::string> frames = framesIn(dir / "pipe");
  EXPECT_EQ(framesIn(dir / "pipe_quiet"), frames);
  EXPECT_EQ(framesIn(dir / "tty"), frames);
  EXPECT_EQ(framesIn(dir / "tty_quiet"), frames);
}

TEST(ProgressCli, EveryCommandTakesQuiet) {
  for (const char* command : {"probe", "info", "export", "render", "pick", "view", "continuity", "edit", "samples"}) {
    const CliResult r = runCli({command, "--help"});
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("--quiet"), std::string::npos) << command;
  }
  // And a record command's output does not change with it.
  const std::vector<std::string> probe = {"probe", kExamples + "torus.obj", "--uv", "0.3,0.7"};
  std::vector<std::string> quiet = probe;
  quiet.push_back("--quiet");
  const CliResult a = runCli(probe), b = runCli(quiet);
  EXPECT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.err, b.err);
}

}  // namespace
}  // namespace ab::test
