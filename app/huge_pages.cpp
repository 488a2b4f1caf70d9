#include "app/huge_pages.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#if defined(__GLIBC__)
#include <gnu/libc-version.h>
#endif
#include <unistd.h>

namespace ab {

std::optional<std::string> hugePageTunables(std::string_view thpMode, std::string_view glibcVersion,
                                            const char* tunables) {
  if (thpMode.find("[madvise]") == std::string_view::npos) return std::nullopt;
  int major = 0, minor = 0;
  if (std::sscanf(std::string(glibcVersion).c_str(), "%d.%d", &major, &minor) != 2) return std::nullopt;
  if (major < 2 || (major == 2 && minor < 35)) return std::nullopt;  // glibc.malloc.hugetlb came with 2.35
  const std::string_view current = tunables ? tunables : "";
  if (current.find("glibc.malloc.hugetlb") != std::string_view::npos) return std::nullopt;  // set: the user's choice
  return current.empty() ? std::string("glibc.malloc.hugetlb=1") : std::string(current) + ":glibc.malloc.hugetlb=1";
}

namespace {

std::uintmax_t fileBytes(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return 0;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  return error ? 0 : bytes;
}

// A scene's "surface" file (docs/scene-format.md), relative to the scene's folder; 0 when it has none or the
// scene does not parse (the command itself reports that).
std::uintmax_t sceneSurfaceBytes(const std::filesystem::path& scene) {
  std::ifstream in(scene);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (!j.is_object() || !j.contains("surface") || !j["surface"].is_string()) return 0;
  const std::filesystem::path surface = j["surface"].get<std::string>();
  return fileBytes(surface.is_absolute() ? surface : scene.parent_path() / surface);
}

}  // namespace

std::uintmax_t largestInputBytes(int argc, char** argv) {
  std::uintmax_t largest = 0;
  for (int k = 1; k < argc; ++k) {
    std::string arg = argv[k];
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) arg = arg.substr(arg.find('=') + 1);
    if (arg.empty() || arg[0] == '-') continue;
    const std::uintmax_t bytes = fileBytes(arg);
    if (bytes == 0) continue;
    largest = std::max(largest, bytes);
    if (bytes < (1u << 20) && std::filesystem::path(arg).extension() == ".json")
      largest = std::max(largest, sceneSurfaceBytes(arg));
  }
  return largest;
}

void useHugePages(int argc, char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (std::getenv("AB_NO_HUGEPAGES") || largestInputBytes(argc, argv) < kHugePageInputBytes) return;
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  const std::string mode((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::optional<std::string> tunables = hugePageTunables(mode, gnu_get_libc_version(), before);
  if (!tunables) return;
  const std::string saved = before ? before : "";
  if (::setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // Not re-executed (no /proc, a deleted binary): run as is, with the environment as it was.
  if (before)
    ::setenv("GLIBC_TUNABLES", saved.c_str(), 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
#else
  (void)argc, (void)argv;
#endif
}

}  // namespace ab
