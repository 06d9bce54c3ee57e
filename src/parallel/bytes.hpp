// SPDX-License-Identifier: MIT
// Byte buffers for the messages whose layout varies per particle (migration, ghost builds):
// values are appended and read back in the same order, by memcpy.
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <vector>

namespace bagnold::parallel {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::byte>& out) : out_(out) {}
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &value, sizeof(T));
  }

 private:
  std::vector<std::byte>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<std::byte>& in) : in_(in) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  bool done() const { return at_ >= in_.size(); }

 private:
  const std::vector<std::byte>& in_;
  std::size_t at_ = 0;
};

}  // namespace bagnold::parallel
