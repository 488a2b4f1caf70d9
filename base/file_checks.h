#pragma once
// The checks every reader and writer of user files makes, in one place. checkInputFile() refuses at once
// what cannot be read as a file (a FIFO would block open() forever, /dev/urandom never ends, a directory
// reads as empty, a symlink loop throws a filesystem error) and notes the file as one of this process's
// inputs; checkOutputFile() refuses an output that is one of those inputs (after resolving links: the
// temp-file rename would replace it) or that exists and is not a regular file (a device, FIFO or symlink
// would be replaced by a regular file). The record of inputs is per process on purpose: every command
// reads its inputs before it writes, and which files it read is a fact of the process, like its open
// files, not something each caller could be trusted to pass along.
#include "base/input_error.h"

#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include <sys/stat.h>

namespace ab {

namespace file_checks_detail {

// (device, inode) of every file checkInputFile() accepted.
inline std::set<std::pair<dev_t, ino_t>>& inputs(std::unique_lock<std::mutex>& lock) {
  static std::mutex mutex;
  static std::set<std::pair<dev_t, ino_t>> files;
  lock = std::unique_lock<std::mutex>(mutex);
  return files;
}

// Why a file of this mode is not read or replaced; empty for a regular file.
inline std::string notRegularReason(mode_t mode) {
  if (S_ISREG(mode)) return {};
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device";
  if (S_ISSOCK(mode)) return "is a socket";
  if (S_ISLNK(mode)) return "is a symbolic link";
  return "is not a regular file";
}

// The reason stat() failed, for messages.
inline std::string statFailure(int error) {
  if (error == ENOENT) return "no such file";
  if (error == ELOOP) return "is a symbolic link loop";
  return std::string("cannot read (") + std::strerror(error) + ")";
}

}  // namespace file_checks_detail

// Throws InputError(path, 0, reason) unless path names (through links) an existing regular file; `what`
// (e.g. "not a surface file") follows a directory's reason. Records the file as an input.
inline void checkInputFile(const std::string& path, const std::string& what = {}) {
  struct stat st {};
  if (path.empty()) throw InputError(path, 0, "empty file name");
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, file_checks_detail::statFailure(errno));
  const std::string reason = file_checks_detail::notRegularReason(st.st_mode);
  if (!reason.empty())
    throw InputError(path, 0, reason + (S_ISDIR(st.st_mode) && !what.empty() ? ", " + what : std::string()));
  std::unique_lock<std::mutex> lock;
  file_checks_detail::inputs(lock).emplace(st.st_dev, st.st_ino);
}

// Throws InputError naming `path` when it exists and is not a regular file (links are not followed: a
// symlink is refused, not replaced), or when it is a file this process read as an input.
inline void checkOutputFile(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;  // a new file
  if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory; expected an output file name");
  const std::string reason = file_checks_detail::notRegularReason(st.st_mode);
  if (!reason.empty()) throw InputError(path, 0, reason + "; refusing to replace it with the output");
  std::unique_lock<std::mutex> lock;
  if (file_checks_detail::inputs(lock).count({st.st_dev, st.st_ino}))
    throw InputError(path, 0, "is an input of this command; refusing to overwrite it (choose another output name)");
}

}  // namespace ab
