#pragma once
// QuietOpenMesh: silences OpenMesh while it reads a file (control meshes, PLY sample files), so that a
// refusal is our one line and a success prints nothing of OpenMesh's.
#include <OpenMesh/Core/System/omstream.hh>

#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace ab {

// OpenMesh reports through global streams (and its OBJ reader prints to them); keep them quiet while we
// read, our errors say what went wrong.
// Some of its readers also write to std::cerr directly ("Unsupported entry type"): file descriptor 2 goes
// to a temporary file meanwhile, so a refusal stays our one line.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
    std::cerr.flush();
    std::fflush(stderr);
    sink_ = std::tmpfile();
    saved_ = sink_ ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0) ::dup2(::fileno(sink_), STDERR_FILENO);
  }
  ~QuietOpenMesh() {
    std::cerr.flush();
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
    if (sink_) std::fclose(sink_);
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool err_, log_, out_;
  std::FILE* sink_ = nullptr;
  int saved_ = -1;
};

}  // namespace ab
