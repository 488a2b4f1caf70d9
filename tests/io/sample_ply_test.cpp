// PLY point sets as sample files (io/sample_file.h readPlySampleTable, OpenMesh's PLY reader): ASCII and
// binary files give the same table as the CSV of the same samples, value properties of any number type
// are columns, and bad files are InputErrors naming the file.
#include "base/input_error.h"
#include "io/sample_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ab {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / "attrblocks_sample_ply_test";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

const char* kCsv = "x,y,z,T,strain\n0.25,0.5,0,300.5,0.001\n1,0,2,-4.25,0.5\n0,1,0,7,0\n";

void expectSameTable(const SampleTable& a, const SampleTable& b) {
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.coords.size(), b.coords.size());
  for (std::size_t i = 0; i < a.coords.size(); ++i) {
    EXPECT_EQ(a.coords[i], b.coords[i]) << i;
    for (std::size_t c = 0; c < a.columns.size(); ++c) EXPECT_EQ(a.values[c][i], b.values[c][i]) << a.columns[c];
  }
}

TEST(SamplePly, AsciiAndBinaryReadLikeTheCsv) {
  std::istringstream csv(kCsv);
  const SampleTable want = readSampleTable(csv, "samples.csv");
  // Values exactly representable in float, so a float PLY holds them exactly.
  const std::string ascii = writeTemp(
      "a.ply",
      "ply\nformat ascii 1.0\ncomment scattered samples\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty double T\nproperty float strain\nend_header\n"
      "0.25 0.5 0 300.5 0.001\n1 0 2 -4.25 0.5\n0 1 0 7 0\n");
  SampleTable a = readSampleTable(ascii);
  // 0.001 in a float property is the float nearest to it.
  EXPECT_EQ(a.values[1][0], static_cast<double>(0.001f));
  a.values[1][0] = 0.001;
  expectSameTable(a, want);

  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty double T\nproperty int strain\nend_header\n";
  const float xyz[3][3] = {{0.25f, 0.5f, 0.0f}, {1.0f, 0.0f, 2.0f}, {0.0f, 1.0f, 0.0f}};
  const double t[3] = {300.5, -4.25, 7.0};
  const std::int32_t s[3] = {3, -1, 0};
  for (int i = 0; i < 3; ++i) {
    bin.append(reinterpret_cast<const char*>(xyz[i]), 12);
    bin.append(reinterpret_cast<const char*>(&t[i]), 8);
    bin.append(reinterpret_cast<const char*>(&s[i]), 4);
  }
  const SampleTable b = readSampleTable(writeTemp("b.PLY", bin));
  ASSERT_EQ(b.columns, (std::vector<std::string>{"T", "strain"}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(b.coords[static_cast<std::size_t>(i)], want.coords[static_cast<std::size_t>(i)]);
    EXPECT_EQ(b.values[0][static_cast<std::size_t>(i)], t[i]);
    EXPECT_EQ(b.values[1][static_cast<std::size_t>(i)], s[i]);
  }
}

void expectBad(const std::string& name, const std::string& bytes, const std::string& what) {
  const std::string path = writeTemp(name, bytes);
  try {
    readSampleTable(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(SamplePly, BadFilesAreInputErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  expectBad("nan.ply", head + "property float T\nend_header\n0 0 0 1\n1 1 1 nan\n",
            "nan.ply:10: vertex 1: not a finite number: 'nan'");
  expectBad("word.ply", head + "property float T\nend_header\n0 0 0 warm\n1 1 1 1\n",
            "word.ply:9: vertex 0: not a finite number: 'warm'");
  expectBad("novalues.ply", head + "end_header\n0 0 0\n1 1 1\n", "no value properties");
  expectBad("noply.ply", "solid x\n", "");
  expectBad("beforeelement.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n", "");
  expectBad("toomany.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
            "property float z\nproperty float T\nend_header\n",
            "");
}

}  // namespace
}  // namespace ab
