// Issue 30's unbounded work on subdivision meshes: a face of 2000 corners or a vertex shared by 4000 faces
// (OBJs generated here) made `info` run past 60 s at 2.5-3.5 GB or end in std::bad_alloc; OpenSubdiv's
// end caps cost the square of a vertex's valence, so they are refused at once: one line naming the face
// or vertex and the limit, exit 2, nothing on stdout.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace ab::test {
namespace {

// One n-gon (fan = false) or n quads around vertex 1 (fan = true).
std::string bigValenceObj(int n, bool fan) {
  std::ostringstream obj;
  const int ring = fan ? 2 * n : n;
  if (fan) obj << "v 0 0 0\n";
  for (int k = 0; k < ring; ++k) {
    const double a = 2 * M_PI * k / ring, r = fan && k % 2 ? 1.5 : 1.0;
    obj << "v " << r * std::cos(a) << ' ' << r * std::sin(a) << ' ' << 0.1 * (k % 3) << '\n';
  }
  if (fan) {
    for (int k = 0; k < n; ++k) obj << "f 1 " << 2 + 2 * k << ' ' << 3 + 2 * k << ' ' << 2 + (2 * k + 2) % ring << '\n';
  } else {
    obj << 'f';
    for (int k = 1; k <= n; ++k) obj << ' ' << k;
    obj << '\n';
  }
  return obj.str();
}

TEST(SubdivLimitsCli, HugeFacesAndValencesAreRefusedAtOnce) {
  const auto dir = scratchDir();
  for (bool fan : {false, true}) {
    const std::string file = writeFile(dir, fan ? "fan.obj" : "ngon.obj", bigValenceObj(fan ? 4000 : 2000, fan));
    const CliResult r = runCli({"info", file});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const std::string want =
        fan ? "vertex 0 is shared by 4000 faces: at most 1000" : "face 0 has 2000 corners: at most 1000";
    EXPECT_NE(r.err.find(want), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind(file, 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace ab::test
