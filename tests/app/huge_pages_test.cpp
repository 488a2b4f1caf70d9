// hugePageTunables (app/huge_pages.h): when attrblocks re-executes itself with glibc's huge-page tunable, and
// with which GLIBC_TUNABLES value (the user's tunables kept, the user's own hugetlb choice respected).
#include "app/huge_pages.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ab {
namespace {

constexpr const char* kMadvise = "always [madvise] never\n";

TEST(HugePageTunables, AddsTheTunableInMadviseModeWithARecentGlibc) {
  EXPECT_EQ(hugePageTunables(kMadvise, "2.36", nullptr), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(hugePageTunables(kMadvise, "2.35", ""), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(hugePageTunables(kMadvise, "3.0", nullptr), "glibc.malloc.hugetlb=1");
}

TEST(HugePageTunables, KeepsTheUsersOtherTunables) {
  EXPECT_EQ(hugePageTunables(kMadvise, "2.36", "glibc.malloc.arena_max=2"),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
}

TEST(HugePageTunables, RunsAsIsOtherwise) {
  EXPECT_EQ(hugePageTunables("[always] madvise never\n", "2.36", nullptr), std::nullopt);  // THP everywhere already
  EXPECT_EQ(hugePageTunables("always madvise [never]\n", "2.36", nullptr), std::nullopt);
  EXPECT_EQ(hugePageTunables("", "2.36", nullptr), std::nullopt);        // no THP in the kernel
  EXPECT_EQ(hugePageTunables(kMadvise, "2.34", nullptr), std::nullopt);  // no such tunable
  EXPECT_EQ(hugePageTunables(kMadvise, "1.99", nullptr), std::nullopt);
  EXPECT_EQ(hugePageTunables(kMadvise, "unknown", nullptr), std::nullopt);
  // The user's own choice, either way, and the re-executed process itself (no loop).
  EXPECT_EQ(hugePageTunables(kMadvise, "2.36", "glibc.malloc.hugetlb=0"), std::nullopt);
  EXPECT_EQ(hugePageTunables(kMadvise, "2.36", "glibc.malloc.hugetlb=1"), std::nullopt);
  EXPECT_EQ(hugePageTunables(kMadvise, "2.36", "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"), std::nullopt);
}

// The inputs' sizes: files named by arguments or by --option=value, and a scene's surface file.
TEST(HugePageInputs, LargestFileAmongTheArgumentsAndTheScenesSurface) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ab_huge_pages_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string big = write("big.obj", std::string(100000, 'v'));
  const std::string small = write("small.obj", std::string(100, 'v'));
  const std::string scene = write("s.scene.json", "// a comment\n{\"surface\": \"big.obj\", \"rows\": 2}\n");
  const std::string broken = write("b.scene.json", "{\"surface\": ");
  auto largest = [](std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return largestInputBytes(static_cast<int>(argv.size()), argv.data());
  };
  EXPECT_EQ(largest({"attrblocks", "probe", small, "--uv", "0,0"}), 100u);
  EXPECT_EQ(largest({"attrblocks", "render", small, "-o", "x.png", "--reference=" + big}), 100000u);
  EXPECT_EQ(largest({"attrblocks", "render", scene, "-o", "x.png"}), 100000u);
  EXPECT_GT(largest({"attrblocks", "render", broken}), 0u);  // the scene itself; its error is the command's
  EXPECT_EQ(largest({"attrblocks", "info", (dir / "missing.obj").string()}), 0u);
  EXPECT_EQ(largest({"attrblocks", "info", dir.string()}), 0u);  // a folder is no input
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ab
