#pragma once
// returnFreedMemory: hands the heap's free pages back to the system (glibc's malloc_trim). After a phase that
// frees millions of small blocks (a million-face tessellation's per-face arrays), glibc keeps their pages
// resident for later allocations, and the next phase's large arrays (mmap) come beside them, so the peak
// holds both. Each call costs what re-touching the pages later costs (about 0.3 s after a million-face
// tessellation): call it only after such a phase. Elsewhere than glibc, nothing.
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ab {

inline void returnFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace ab
