#pragma once
// Transparent huge pages for the heap. On Linux with THP in "madvise" mode (Debian's default) every first touch
// of a 4 KiB page of a large array is a page fault; a million-face mesh's arrays take millions of them, and on
// virtual machines each one is expensive (half of a 1M-face render was page faults). glibc (2.35 and later)
// backs its heap with 2 MiB pages when the tunable glibc.malloc.hugetlb=1 is set, and tunables are read only
// when a process starts: useHugePages() re-executes the program once with it added to GLIBC_TUNABLES. The
// results are the same bits; the peak memory grows by at most a few MiB. Nothing happens when THP is not in
// madvise mode ("always" needs nothing, "never" cannot help), when the tunable is already set, with an older
// glibc, when AB_NO_HUGEPAGES is set (to anything), or for small inputs (kHugePageInputBytes), where a second
// start (about 50 ms) would cost more than the page faults.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ab {

// The GLIBC_TUNABLES value to re-execute with, or nullopt for "run as is": `thpMode` is the text of
// /sys/kernel/mm/transparent_hugepage/enabled (the selected mode in brackets), `glibcVersion` that of
// gnu_get_libc_version(), `tunables` the current GLIBC_TUNABLES (null: unset).
std::optional<std::string> hugePageTunables(std::string_view thpMode, std::string_view glibcVersion,
                                            const char* tunables);

// The largest input among the arguments: the size of each argument (or of an option's value after '=') that
// names a regular file, and for a scene (.json) that of its "surface" file too. 0 when none.
std::uintmax_t largestInputBytes(int argc, char** argv);
inline constexpr std::uintmax_t kHugePageInputBytes = 64 * 1024;

// Re-executes /proc/self/exe with argv when the largest input has at least kHugePageInputBytes and
// hugePageTunables says so; returns (and the program runs as it is) when not, or when the re-execution fails.
void useHugePages(int argc, char** argv);

}  // namespace ab
