// readCadFile: the CAD reader of cad_reader.cpp run in a child process (see io/cad_reader.h).
#include "base/input_error.h"
#include "io/cad_model_codec.h"
#include "io/cad_reader.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ab {
namespace {

std::uint64_t envNumber(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  return end && *end == '\0' && v > 0 ? v : fallback;
}

std::string readerName(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".igs" || ext == ".iges" ? "IGES" : "STEP";
}

}  // namespace

IsolationLimits defaultCadReadLimits(std::uint64_t fileBytes) {
  constexpr std::uint64_t kMiB = 1ull << 20;
  IsolationLimits l;
  l.memoryBytes = std::max<std::uint64_t>(2048 * kMiB, 1024 * kMiB + 256 * fileBytes);
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0)
    l.memoryBytes = std::min<std::uint64_t>(l.memoryBytes, static_cast<std::uint64_t>(pages) * pageSize / 4 * 3);
  l.memoryBytes = envNumber("AB_CAD_MEMORY_MB", l.memoryBytes / kMiB) * kMiB;
  l.seconds = static_cast<double>(envNumber("AB_CAD_SECONDS", 120 + 60 * (fileBytes / kMiB)));
  return l;
}

SurfaceModel readCadFile(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return readCadFile(path, defaultCadReadLimits(ec ? 0 : size));
}

SurfaceModel readCadFile(const std::string& path, const IsolationLimits& limits) {
  const IsolatedOutcome run = runIsolated(
      [&] {
        cad::CadTransfer t;
        try {
          t.model = readCadFileInProcess(path);
        } catch (const InputError& e) {
          t.failure = e.message();
        }
        return cad::encodeCadTransfer(t);
      },
      limits);
  const std::string reader = "OpenCASCADE's " + readerName(path) + " reader";
  using S = IsolatedOutcome::Status;
  switch (run.status) {
    case S::Crashed:
      throw InputError(path, 0,
                       reader + " crashed (" + (run.signal ? "signal " + std::to_string(run.signal) : run.bytes) + ")");
    case S::OutOfMemory:
      throw InputError(path, 0,
                       reader + " ran out of memory (limit " + std::to_string(limits.memoryBytes >> 20) +
                           " MiB; AB_CAD_MEMORY_MB sets it)");
    case S::TimedOut:
      throw InputError(path, 0,
                       reader + " took longer than " + std::to_string(static_cast<long>(limits.seconds)) +
                           " s (AB_CAD_SECONDS sets the limit)");
    case S::Failed:
      throw InputError(path, 0, "reader failure: " + run.bytes);
    case S::Done:
      break;
  }
  cad::CadTransfer t;
  try {
    t = cad::decodeCadTransfer(run.bytes);
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("reader failure: ") + e.what());
  }
  if (t.failure) throw InputError(path, 0, *t.failure);
  t.model.source = path;
  return std::move(t.model);
}

}  // namespace ab
