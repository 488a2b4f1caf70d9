#pragma once
// Atomic file output: the content is written to a temporary file in the destination's directory and
// renamed over the destination only once it is complete, so an existing file is replaced only on success
// and a failed write leaves nothing behind (the temporary file is removed, the exception goes on). Used by
// every writer of user-visible files (exports, rendered PNGs).
#include <functional>
#include <ostream>
#include <string>

namespace ab {

// write(tempPath) must create the complete content at tempPath (for writers that insist on a file name,
// e.g. stb_image_write); tempPath exists (empty) when it is called. Throws InputError naming `path` when
// its directory does not exist or is not writable, when `path` is a directory, or when the rename fails.
void writeFileAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write);

// Throws the InputError writeFileAtomically would throw for a missing or unwritable directory, or for a
// path that is a directory, without writing anything: lets a command fail before doing the work.
void checkOutputLocation(const std::string& path);

// write(out) fills a binary stream; a stream that failed (disk full, ...) counts as a failed write.
void writeStreamAtomically(const std::string& path, const std::function<void(std::ostream& out)>& write);

}  // namespace ab
