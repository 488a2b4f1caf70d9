#pragma once
// BinaryWriter: little-endian binary output through a large buffer, for the PLY and VTU writers. Only
// little-endian hosts are supported (checked at compile time), so values are copied as they are.
#include <bit>
#include <cstring>
#include <ostream>
#include <string>
#include <type_traits>

namespace ab {

class BinaryWriter {
 public:
  static_assert(std::endian::native == std::endian::little, "the binary writers assume a little-endian host");

  explicit BinaryWriter(std::ostream& out) : out_(out) { buffer_.reserve(kFlushSize + 64); }
  ~BinaryWriter() { flush(); }
  BinaryWriter(const BinaryWriter&) = delete;
  BinaryWriter& operator=(const BinaryWriter&) = delete;

  template <class T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    buffer_.append(bytes, sizeof(T));
    if (buffer_.size() >= kFlushSize) flush();
  }

  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kFlushSize = 1 << 20;
  std::ostream& out_;
  std::string buffer_;
};

}  // namespace ab
