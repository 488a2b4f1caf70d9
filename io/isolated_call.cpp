#include "io/isolated_call.h"

#include "base/sanitizer.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef AB_ADDRESS_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ab {
namespace {

// First byte of the child's message: how the work ended; the rest is its bytes.
constexpr char kDone = 'D', kFailed = 'F', kNoMemory = 'M';

void writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void runChild(const std::function<std::string()>& work, const IsolationLimits& limits, int out) {
  // The kernel's default action, so that the parent sees the signal (a sanitizer's handler would turn a
  // segfault into exit status 1).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
#ifdef AB_ADDRESS_SANITIZER
  // ASan may keep its own SEGV handler all the same; its report here must not run the death callback that the
  // parent registered: under libFuzzer that callback saves the input as a crash finding, though the parent
  // contains the child's failure as it should (fuzz_cad_reader's smoke saved OpenCASCADE's IGES crashes).
  __sanitizer_set_death_callback(nullptr);
#endif
  const int devNull = ::open("/dev/null", O_WRONLY);
  if (devNull >= 0) {
    ::dup2(devNull, STDOUT_FILENO);
    ::dup2(devNull, STDERR_FILENO);
  }
#ifndef AB_ADDRESS_SANITIZER  // ASan reserves terabytes of address space; the parent's RSS watch remains
  if (limits.memoryBytes > 0) {
    const rlimit as{limits.memoryBytes, limits.memoryBytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
#endif
  if (limits.seconds > 0) {
    const auto cpu = static_cast<rlim_t>(limits.seconds) + 1;
    const rlimit r{cpu, cpu + 1};  // SIGXCPU at the soft limit, SIGKILL one second later
    ::setrlimit(RLIMIT_CPU, &r);
  }
  std::string message;
  try {
    message = kDone + work();
  } catch (const std::bad_alloc&) {
    message = std::string(1, kNoMemory);
  } catch (const std::exception& e) {
    message = kFailed + std::string(e.what());
  } catch (...) {
    message = kFailed + std::string("unknown exception");
  }
  writeAll(out, message.data(), message.size());
  ::close(out);
  ::_exit(0);
}

// Resident set size of `pid` in bytes, 0 when unknown.
std::uint64_t residentBytes(pid_t pid) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid));
  FILE* f = std::fopen(path, "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

}  // namespace

IsolatedOutcome runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  std::fflush(nullptr);  // nothing buffered in the parent is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(errno, std::generic_category(), "fork");
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(work, limits, fds[1]);
  }
  ::close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(limits.seconds > 0 ? limits.seconds : 1e9);
  std::string message;
  bool timedOut = false, tooBig = false;
  char buffer[1 << 16];
  for (;;) {
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, 50);
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // end of file: the child exited or closed its end
      message.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (limits.memoryBytes > 0 && residentBytes(pid) > limits.memoryBytes) {
      tooBig = true;
      break;
    }
    if (Clock::now() > deadline) {
      timedOut = true;
      break;
    }
  }
  ::close(fds[0]);
  if (timedOut || tooBig) ::kill(pid, SIGKILL);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  const double cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);

  IsolatedOutcome out;
  using S = IsolatedOutcome::Status;
  if (tooBig) {
    out.status = S::OutOfMemory;
  } else if (timedOut) {
    out.status = S::TimedOut;
  } else if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const bool cpuLimit = sig == SIGXCPU || (sig == SIGKILL && limits.seconds > 0 && cpuSeconds >= limits.seconds);
    // A SIGKILL we did not send and that is not the CPU limit's: the kernel's out-of-memory killer.
    out.status = cpuLimit ? S::TimedOut : sig == SIGKILL ? S::OutOfMemory : S::Crashed;
    out.signal = sig;
  } else if (message.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    out.status = S::Crashed;  // exited without a word (a library called exit()); signal stays 0
    out.bytes = "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  } else {
    out.status = message[0] == kDone ? S::Done : message[0] == kNoMemory ? S::OutOfMemory : S::Failed;
    out.bytes = message.substr(1);
  }
  return out;
}

}  // namespace ab
