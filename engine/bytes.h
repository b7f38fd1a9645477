// Little-endian byte encoding for serialised payloads and log records.
//
// ByteWriter appends values to a growing std::string; ByteReader reads them
// back from a view it does not own. The encoding is the same on every host
// (little-endian, IEEE-754 bit patterns for floats, NaN payloads preserved),
// so bytes written on one machine read back bit-identical on any other.
//
// Encodings (all integers little-endian):
//   u8/u32/u64/i32/i64  the value in 1/4/8/4/8 bytes (two's complement for signed)
//   f32/f64             the IEEE-754 bit pattern as u32/u64
//   bool                one byte, 0 or 1 (any other byte is an error on read)
//   string              u32 byte count, then the bytes (no terminator)
//   vector<T>           u64 element count, then each element as above
//   blob                u64 byte count, then the bytes
//   raw                 the bytes alone; the reader must know the count
//
// A ByteReader never reads past the end of its view and never allocates more
// than the bytes that remain: a count that promises more elements than are
// left is an error before anything is allocated. Errors name the reader's
// context label and the absolute byte offset (base_offset + position), e.g.
// "payload of stream 3: need 8 bytes for f64, only 3 left (at byte offset 120)".
// After an error the reader's position is unchanged.
//
// Neither class is thread-safe; each is meant for one serialiser at a time.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/status.h"

namespace grounded {

namespace bytes_detail {
template <class T>
concept Scalar = std::is_same_v<T, uint8_t> || std::is_same_v<T, int8_t> ||
                 std::is_same_v<T, uint32_t> || std::is_same_v<T, int32_t> ||
                 std::is_same_v<T, uint64_t> || std::is_same_v<T, int64_t> ||
                 std::is_same_v<T, float> || std::is_same_v<T, double>;

template <class T>
using Bits = std::conditional_t<sizeof(T) == 1, uint8_t,
                                std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>;

// Stores v at p, least significant byte first.
template <class U>
inline void store_le(char* p, U v) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &v, sizeof(U));
  } else {
    for (size_t i = 0; i < sizeof(U); ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  }
}
template <class U>
inline U load_le(const char* p) {
  U v;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&v, p, sizeof(U));
  } else {
    v = 0;
    for (size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(static_cast<uint8_t>(p[i])) << (8 * i);
  }
  return v;
}
}  // namespace bytes_detail

class ByteWriter {
 public:
  ByteWriter() = default;
  // Appends to `initial` (e.g. a buffer kept for reuse).
  explicit ByteWriter(std::string initial) : out_(std::move(initial)) {}

  void write_u8(uint8_t v) { put(v); }
  void write_bool(bool v) { put(static_cast<uint8_t>(v ? 1 : 0)); }
  void write_u32(uint32_t v) { put(v); }
  void write_i32(int32_t v) { put(v); }
  void write_u64(uint64_t v) { put(v); }
  void write_i64(int64_t v) { put(v); }
  void write_f32(float v) { put(v); }
  void write_f64(double v) { put(v); }
  // u32 byte count + bytes. A string of 4 GiB or more cannot be encoded; it
  // is the caller's bug, checked by an assert.
  void write_string(std::string_view s);
  // u64 byte count + bytes.
  void write_blob(std::string_view bytes);
  // The bytes alone.
  void write_raw(const void* data, size_t n) {
    if (n > 0) out_.append(static_cast<const char*>(data), n);
  }

  // u64 element count + elements.
  template <bytes_detail::Scalar T>
  void write_vector(std::span<const T> values) {
    write_u64(values.size());
    write_array(values);
  }
  template <bytes_detail::Scalar T>
  void write_vector(const std::vector<T>& values) {
    write_vector(std::span<const T>(values));
  }
  void write_strings(const std::vector<std::string>& values);
  // The elements alone (the reader must know the count, e.g. a matrix shape).
  template <bytes_detail::Scalar T>
  void write_array(std::span<const T> values) {
    if constexpr (std::endian::native == std::endian::little) {
      write_raw(values.data(), values.size_bytes());
    } else {
      for (T v : values) put(v);
    }
  }

  size_t size() const { return out_.size(); }
  const std::string& data() const { return out_; }
  std::string take() { return std::move(out_); }
  void clear() { out_.clear(); }

  // Writes v at byte position pos (< size() - sizeof(T) + 1), for fields
  // such as a length that is known only after what follows was written.
  template <bytes_detail::Scalar T>
  void patch(size_t pos, T v) {
    bytes_detail::store_le(out_.data() + pos, std::bit_cast<bytes_detail::Bits<T>>(v));
  }

 private:
  template <bytes_detail::Scalar T>
  void put(T v) {
    const size_t at = out_.size();
    out_.resize(at + sizeof(T));
    bytes_detail::store_le(out_.data() + at, std::bit_cast<bytes_detail::Bits<T>>(v));
  }

  std::string out_;
};

class ByteReader {
 public:
  // Reads `data`, which must outlive the reader. base_offset is added to the
  // position in error messages (the view's offset in a file); context names
  // what is being read.
  explicit ByteReader(std::string_view data, uint64_t base_offset = 0, std::string context = {})
      : data_(data), base_offset_(base_offset), context_(std::move(context)) {}

  Expected<uint8_t> read_u8() { return get<uint8_t>("u8"); }
  Expected<bool> read_bool();
  Expected<uint32_t> read_u32() { return get<uint32_t>("u32"); }
  Expected<int32_t> read_i32() { return get<int32_t>("i32"); }
  Expected<uint64_t> read_u64() { return get<uint64_t>("u64"); }
  Expected<int64_t> read_i64() { return get<int64_t>("i64"); }
  Expected<float> read_f32() { return get<float>("f32"); }
  Expected<double> read_f64() { return get<double>("f64"); }

  Expected<std::string> read_string();
  // The same, as a view into the reader's data (no copy).
  Expected<std::string_view> read_string_view();
  Expected<std::string> read_blob();
  Expected<std::string_view> read_blob_view();
  // Exactly n bytes, as a view.
  Expected<std::string_view> read_raw(size_t n, const char* what = "raw bytes");

  template <bytes_detail::Scalar T>
  Expected<std::vector<T>> read_vector() {
    const size_t start = pos_;
    auto count = read_u64();
    if (!count) return count.error();
    auto values = read_array<T>(*count);
    if (!values) pos_ = start;
    return values;
  }
  Expected<std::vector<std::string>> read_strings();
  // Exactly `count` elements without a count prefix.
  template <bytes_detail::Scalar T>
  Expected<std::vector<T>> read_array(uint64_t count) {
    if (count > remaining() / sizeof(T)) return underflow(count, sizeof(T), "array elements");
    std::vector<T> values(static_cast<size_t>(count));
    const char* p = data_.data() + pos_;
    if constexpr (std::endian::native == std::endian::little) {
      if (!values.empty()) std::memcpy(values.data(), p, values.size() * sizeof(T));
    } else {
      for (size_t i = 0; i < values.size(); ++i)
        values[i] = std::bit_cast<T>(bytes_detail::load_le<bytes_detail::Bits<T>>(p + i * sizeof(T)));
    }
    pos_ += values.size() * sizeof(T);
    return values;
  }

  size_t position() const { return pos_; }
  size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ == data_.size(); }
  // An error if any bytes are left: a payload must be consumed whole.
  Status expect_end() const;
  // Absolute offset of the next byte (base_offset + position()).
  uint64_t offset() const { return base_offset_ + pos_; }

  // An error that names the current offset and the context.
  Error error_here(const std::string& message) const;

 private:
  template <bytes_detail::Scalar T>
  Expected<T> get(const char* what) {
    if (remaining() < sizeof(T)) return underflow(1, sizeof(T), what);
    const auto bits = bytes_detail::load_le<bytes_detail::Bits<T>>(data_.data() + pos_);
    pos_ += sizeof(T);
    return std::bit_cast<T>(bits);
  }
  Error underflow(uint64_t count, size_t size, const char* what) const;

  std::string_view data_;
  size_t pos_ = 0;
  uint64_t base_offset_ = 0;
  std::string context_;
};

}  // namespace grounded
