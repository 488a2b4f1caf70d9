#include "io/atomic_file.h"

#include "base/file_checks.h"
#include "base/input_error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace ab {
namespace {

namespace fs = std::filesystem;

// Creates an empty file next to `target` with a name no one else uses (O_EXCL), mode 0666 & ~umask like
// any file the user creates, so that the renamed result gets ordinary permissions.
std::string createTempFile(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path temp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter++));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temp.string();
    }
    if (errno != EEXIST)
      throw InputError(target.string(), 0, "cannot write in '" + dir.string() + "': " + std::strerror(errno));
  }
  throw InputError(target.string(), 0, "cannot create a temporary file in '" + dir.string() + "'");
}

}  // namespace

void checkOutputLocation(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (path.empty()) throw InputError(path, 0, "empty output path");
  checkOutputFile(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(path, 0, "directory '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(path, 0, "cannot write in '" + dir.string() + "': " + std::strerror(errno));
}

void writeFileAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write) {
  checkOutputLocation(path);
  const fs::path target(path);
  std::error_code ec;
  const std::string temp = createTempFile(target);
  try {
    write(temp);
    if (::rename(temp.c_str(), path.c_str()) != 0)
      throw InputError(path, 0, std::string("cannot replace the file: ") + std::strerror(errno));
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void writeStreamAtomically(const std::string& path, const std::function<void(std::ostream& out)>& write) {
  writeFileAtomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, "cannot open a temporary file for writing");
    write(out);
    out.close();
    if (!out) throw InputError(path, 0, "write failed (disk full?)");
  });
}

}  // namespace ab
