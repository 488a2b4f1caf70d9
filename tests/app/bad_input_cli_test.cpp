// tests/data/bad/: every malformed input (tests/data/bad/make_bad_inputs.py writes most of them; the
// STEP/IGES mutants are fuzzing finds) is refused the same way: exit status 2, exactly one line on stderr
// that starts with the file's path ("FILE: " or "FILE:LINE: ") and holds no control characters, nothing
// on stdout, no output file, and all of it within a time and memory limit.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <sys/stat.h>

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

// Exit status 2, nothing on stdout, exactly one line on stderr without control characters, starting
// with `named`.
void expectOneLineRefusal(const CliResult& r, const std::string& named) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_TRUE(std::none_of(r.err.begin(), r.err.end() - 1, [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
      << r.err;
  EXPECT_EQ(r.err.rfind(named, 0), 0u) << "expected '" << named << "' first in: " << r.err;
  EXPECT_LE(r.err.size(), 1001u) << "quotes of more than 80 characters are shortened";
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
    // The file named first: the input, or the path the arguments give (a missing file); NAME.expect
    // replaces that for refusals of an option value, which name the option, or of a file named later ({FILE}, {OUT}).
    fs::path expectFile = input;
    expectFile.replace_extension(".expect");
    const std::string named =
        fs::exists(expectFile)
            ? replaceAll(replaceAll(lines(expectFile).at(0), "{FILE}", input.string()), "{OUT}", out.string())
            : args[1] + ":";
    expectOneLineRefusal(r, named);
    EXPECT_TRUE(fs::is_empty(out)) << "output written for " << input;
  }
}

// Special files cannot live in git: the test makes them. Each is refused at once (a FIFO would block in
// open(), /dev/urandom never ends, /dev/zero reads gigabytes) with the reason, in the one-line form.
struct SpecialFiles {
  fs::path dir = scratchDir();
  fs::path out = dir / "out";
  std::string fifo(const std::string& name) const {
    const fs::path p = dir / name;
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
    return p.string();
  }
  SpecialFiles() {
    fs::create_directories(out);
    for (const char* f : {"heated_plate.obj", "heated_plate_samples.csv", "heated_plate.scene.json"})
      fs::copy_file(fs::path(AB_SOURCE_DIR) / "examples" / f, dir / f);
  }
  std::string plate() const { return (dir / "heated_plate.obj").string(); }
  std::string scene() const { return (dir / "heated_plate.scene.json").string(); }
};

CliResult runLimited(const std::vector<std::string>& args) { return runCliWith({"timeout", "30"}, args); }

TEST(BadInputCli, SpecialFilesAsInputsAreRefusedWithTheReason) {
  SpecialFiles f;
  const std::string fifoObj = f.fifo("fifo.obj"), fifoCsv = f.fifo("fifo.csv"), fifoJson = f.fifo("fifo.json"),
                    fifoTxt = f.fifo("fifo.txt");
  const std::string loop = (f.dir / "loop.obj").string(), dirCsv = (f.dir / "dir.csv").string();
  fs::create_symlink("loop.obj", loop);
  fs::create_directories(dirCsv);
  const std::string ply = (f.out / "out.ply").string();
  const std::string refScene = writeFile(f.dir, "ref.scene.json",
                                         "{\"surface\": \"heated_plate.obj\", \"attributes\": [{\"name\": \"gap\", "
                                         "\"reference\": \"fifo.obj\"}]}\n");
  const std::string surfScene =
      writeFile(f.dir, "surf.scene.json", "{\"surface\": \"fifo.obj\", \"attributes\": [\"K\"]}\n");
  struct Case {
    std::vector<std::string> args;
    std::string named, reason;
  };
  const std::vector<Case> cases = {
      {{"export", fifoObj, "-o", ply}, fifoObj, "is a FIFO"},
      {{"info", fifoObj}, fifoObj, "is a FIFO"},
      {{"export", "/dev/urandom", "-o", ply}, "/dev/urandom", "is a device"},
      {{"export", loop, "-o", ply}, loop, "symbolic link loop"},
      {{"samples", f.plate(), "--samples", fifoCsv, "-o", ply}, fifoCsv, "is a FIFO"},
      {{"samples", f.plate(), "--samples", "/dev/zero", "-o", ply}, "/dev/zero", "is a device"},
      {{"samples", f.plate(), "--samples", dirCsv, "-o", ply}, dirCsv, "is a directory"},
      {{"probe", f.plate(), "--uv-file", fifoTxt}, fifoTxt, "is a FIFO"},
      {{"render", fifoJson, "-o", (f.out / "x.png").string()}, fifoJson, "is a FIFO"},
      {{"probe", refScene, "--uv", "0.5,0.5"}, fifoObj, "is a FIFO"},
      {{"probe", surfScene, "--uv", "0.5,0.5"}, fifoObj, "is a FIFO"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.named);
    const CliResult r = runLimited(c.args);
    expectOneLineRefusal(r, c.named + ": ");
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(f.out));
  }
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(BadInputCli, AnOutputNeverReplacesAnInputOrASpecialFile) {
  SpecialFiles f;
  const std::string csv = (f.dir / "heated_plate_samples.csv").string();
  const std::string fifo = f.fifo("fifo.ply"), link = (f.dir / "link.ply").string();
  const std::string hard = (f.dir / "hard.obj").string(), linkToInput = (f.dir / "input_link.obj").string();
  fs::create_symlink("elsewhere.ply", link);
  fs::create_hard_link(f.plate(), hard);
  fs::create_symlink("heated_plate.obj", linkToInput);
  const std::string bicubic = (fs::path(AB_SOURCE_DIR) / "examples" / "bicubic.obj").string();
  const std::string editIn = (f.dir / "bicubic.obj").string();
  fs::copy_file(bicubic, editIn);
  const std::vector<std::vector<std::string>> cases = {
      {"samples", f.scene(), "-o", f.scene()},  {"samples", f.scene(), "-o", csv},
      {"export", f.plate(), "-o", hard},        {"export", linkToInput, "-o", f.plate()},
      {"export", f.plate(), "-o", fifo},        {"export", f.plate(), "-o", link},
      {"export", f.plate(), "-o", "/dev/null"}, {"edit", editIn, "--weight", "1,1,2", "-o", editIn},
  };
  const std::string scene = bytesOf(f.scene()), samples = bytesOf(csv), plate = bytesOf(f.plate()),
                    edit = bytesOf(editIn);
  for (const std::vector<std::string>& args : cases) {
    SCOPED_TRACE(args[0] + " -o " + args.back());
    expectOneLineRefusal(runLimited(args), args.back() + ": ");
  }
  EXPECT_EQ(bytesOf(f.scene()), scene);
  EXPECT_EQ(bytesOf(csv), samples);
  EXPECT_EQ(bytesOf(f.plate()), plate);
  EXPECT_EQ(bytesOf(editIn), edit);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_empty(f.out));
  for (const auto& e : fs::directory_iterator(f.dir))  // no temp file left beside them
    EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos) << e.path();
}

// Every output name is checked before the first file is written.
TEST(BadInputCli, AFailingCommandLeavesNoOutputs) {
  SpecialFiles f;
  fs::create_directories(f.out / "frame_0001.png");
  expectOneLineRefusal(runLimited({"render", f.plate(), "--backend", "cpu", "--width", "64", "--height", "64",
                                   "--frames", "2", "-o", (f.out / "frame.png").string()}),
                       (f.out / "frame_0001.png").string() + ": ");
  EXPECT_FALSE(fs::exists(f.out / "frame_0000.png"));
  const std::string shot = (f.out / "shot.png").string();
  expectOneLineRefusal(
      runLimited({"view", f.plate(), "--screenshot", shot, "--pick", "10,10", "--save-picks", f.out.string()}),
      f.out.string() + ": ");
  expectOneLineRefusal(runLimited({"view", f.plate(), "--screenshot", shot, "--save-obj", f.plate()}),
                       f.plate() + ": ");
  expectOneLineRefusal(runLimited({"view", f.plate(), "--screenshot", (f.out / "shot.jpg").string()}),
                       (f.out / "shot.jpg").string() + ": ");
  expectOneLineRefusal(runLimited({"view", f.plate(), "--screenshot", shot, "--save-obj", (f.out / "x.txt").string()}),
                       (f.out / "x.txt").string() + ": ");
  EXPECT_FALSE(fs::exists(shot));
  EXPECT_EQ(std::distance(fs::directory_iterator(f.out), fs::directory_iterator()), 1);  // the frame directory
}

// CLI::Range lets NaN through; every floating-point option refuses nan (and inf) before any work.
TEST(BadInputCli, NumericOptionsRefuseNan) {
  SpecialFiles f;
  const std::string png = (f.out / "x.png").string(), ply = (f.out / "x.ply").string();
  const std::vector<std::vector<std::string>> cases = {
      {"view", f.plate(), "--frames", "1", "--orbit", "nan", "--screenshot", png},
      {"render", f.plate(), "--frames", "2", "--fps", "nan", "-o", png},
      {"export", f.plate(), "--tolerance", "nan", "-o", ply},
      {"export", f.plate(), "--max-edge", "nan", "-o", ply},
      {"export", f.plate(), "--max-edge", "-inf", "-o", ply},
  };
  for (const std::vector<std::string>& args : cases) {
    SCOPED_TRACE(args[0] + " " + args[args.size() - 3]);
    const CliResult r = runLimited(args);
    expectOneLineRefusal(r, "attrblocks: ");
    EXPECT_NE(r.err.find(args[args.size() - 3]), std::string::npos) << r.err;  // names the value
  }
  EXPECT_TRUE(fs::is_empty(f.out));
}

// A NUL byte in the offending text is written as \x00 and the rest of the message follows it.
TEST(BadInputCli, NulByteInAMessageIsEscaped) {
  SpecialFiles f;
  const std::string csv = writeFile(f.dir, "nul.csv", std::string("x,y\0z,T\n0,0,0,1\n", 16));
  const CliResult r = runLimited({"samples", f.plate(), "--samples", csv, "-o", (f.out / "x.ply").string()});
  expectOneLineRefusal(r, csv + ":1: ");
  EXPECT_NE(r.err.find("x,y\\x00z,T')"), std::string::npos) << r.err;
}

// Refusals that say what is wrong, not what an unrelated later check happened to see.
TEST(BadInputCli, RefusalsNameTheRealReason) {
  SpecialFiles f;
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  const std::string step = writeFile(f.dir, "part.step", "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\n");
  const std::string strips = writeFile(f.dir, "strips.ply",
                                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string holes = writeFile(f.dir, "holes.obj", quad + "t hole 1/0/0 0\n");
  const std::string crease = writeFile(f.dir, "crease.obj", quad + "t crease 2/1/0 0 1 1e308\n");
  const std::string bicubic = (fs::path(AB_SOURCE_DIR) / "examples" / "bicubic.obj").string();
  const std::string eye =
      writeFile(f.dir, "eye.scene.json",
                "{\"surface\": \"" + bicubic +
                    "\", \"attributes\": [\"K\"], \"camera\": {\"eye\": [1e308, 0, 0], \"target\": [0, 0, 0]}}\n");
  const std::string png = (f.out / "x.png").string(), ply = (f.out / "x.ply").string();
  struct Case {
    std::vector<std::string> args;
    std::string named, reason;
  };
  const std::vector<Case> cases = {
      {{"edit", step, "--weight", "1,1,2", "-o", (f.out / "x.obj").string()}, step, "'edit' takes OBJ"},
      {{"info", strips}, strips, "triangle strips (element tristrips) are not supported"},
      {{"render", holes, "--backend", "cpu", "-o", png}, holes, "nothing to draw"},
      {{"info", crease}, crease, "beyond the float range"},
      {{"render", eye, "--backend", "cpu", "-o", png}, eye, "'eye' is beyond the 1e30"},
      {{"export", bicubic, "--attributes", "K,K", "-o", ply}, "attrblocks: ", "'K' is listed twice"},
      {{"export", bicubic, "--attributes", "", "-o", ply}, "attrblocks: ", "--attributes '': expected"},
      {{"export", bicubic, "--tolerance", "1e-320", "-o", ply}, "attrblocks: ", ">= 1e-300"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.args[1]);
    const CliResult r = runLimited(c.args);
    expectOneLineRefusal(r, c.named == "attrblocks: " ? "" : c.named + ":");
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(f.out));
}

// Out of memory is the one-line refusal with exit 2, not std::bad_alloc with exit 1: under an address-space
// limit 16 MiB above the least that `info` of a one-quad mesh needs, `info` of a 400 x 400 quad mesh runs
// out (it needs about 150 MiB more).
TEST(BadInputCli, OutOfMemoryIsOneLineAndStatus2) {
#ifdef AB_SANITIZED
  GTEST_SKIP() << "ASan reserves terabytes of address space: no address-space limit to run out of";
#else
  SpecialFiles f;
  const std::string small = writeFile(f.dir, "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  std::ostringstream mesh;
  const int n = 400;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) mesh << "v " << i << ' ' << j << ' ' << (i * j) % 7 * 0.1 << '\n';
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      mesh << "f " << j * n + i + 1 << ' ' << j * n + i + 2 << ' ' << (j + 1) * n + i + 2 << ' ' << (j + 1) * n + i + 1
           << '\n';
  const std::string big = writeFile(f.dir, "big.obj", mesh.str());
  auto infoUnder = [](long mib, const std::string& file) {
    return runCliWith({"prlimit", "--as=" + std::to_string(mib << 20), "--"}, {"info", file});
  };
  long lo = 16, hi = 2048;  // infoUnder(hi, small) succeeds, infoUnder(lo, small) does not
  ASSERT_EQ(infoUnder(hi, small).status, 0);
  while (hi - lo > 4) {
    const long mid = (lo + hi) / 2;
    (infoUnder(mid, small).status == 0 ? hi : lo) = mid;
  }
  const CliResult r = infoUnder(hi + 16, big);
  expectOneLineRefusal(r, big + ": out of memory while running 'info'");
#endif
}

}  // namespace
}  // namespace ab::test
