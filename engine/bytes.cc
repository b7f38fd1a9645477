#include "engine/bytes.h"

#include <cassert>
#include <limits>

namespace grounded {

void ByteWriter::write_string(std::string_view s) {
  assert(s.size() <= std::numeric_limits<uint32_t>::max());
  write_u32(static_cast<uint32_t>(s.size()));
  write_raw(s.data(), s.size());
}

void ByteWriter::write_blob(std::string_view bytes) {
  write_u64(bytes.size());
  write_raw(bytes.data(), bytes.size());
}

void ByteWriter::write_strings(const std::vector<std::string>& values) {
  write_u64(values.size());
  for (const auto& s : values) write_string(s);
}

Expected<bool> ByteReader::read_bool() {
  const size_t start = pos_;
  auto byte = read_u8();
  if (!byte) return byte.error();
  if (*byte > 1) {
    pos_ = start;
    return error_here("bool byte is " + std::to_string(*byte) + ", expected 0 or 1");
  }
  return *byte == 1;
}

Expected<std::string_view> ByteReader::read_raw(size_t n, const char* what) {
  if (n > remaining()) return underflow(n, 1, what);
  std::string_view out = data_.substr(pos_, n);
  pos_ += n;
  return out;
}

Expected<std::string_view> ByteReader::read_string_view() {
  const size_t start = pos_;
  auto size = read_u32();
  if (!size) return size.error();
  auto bytes = read_raw(*size, "string bytes");
  if (!bytes) pos_ = start;
  return bytes;
}

Expected<std::string> ByteReader::read_string() {
  auto view = read_string_view();
  if (!view) return view.error();
  return std::string(*view);
}

Expected<std::string_view> ByteReader::read_blob_view() {
  const size_t start = pos_;
  auto size = read_u64();
  if (!size) return size.error();
  if (*size > remaining()) {
    Error e = underflow(*size, 1, "blob bytes");
    pos_ = start;
    return e;
  }
  auto bytes = read_raw(static_cast<size_t>(*size), "blob bytes");
  if (!bytes) pos_ = start;
  return bytes;
}

Expected<std::string> ByteReader::read_blob() {
  auto view = read_blob_view();
  if (!view) return view.error();
  return std::string(*view);
}

Expected<std::vector<std::string>> ByteReader::read_strings() {
  const size_t start = pos_;
  auto count = read_u64();
  if (!count) return count.error();
  // Each string takes at least its 4-byte length, which bounds the count
  // before anything is reserved.
  if (*count > remaining() / sizeof(uint32_t)) {
    Error e = underflow(*count, sizeof(uint32_t), "string lengths");
    pos_ = start;
    return e;
  }
  std::vector<std::string> values;
  values.reserve(static_cast<size_t>(*count));
  for (uint64_t i = 0; i < *count; ++i) {
    auto s = read_string();
    if (!s) {
      pos_ = start;
      return s.error();
    }
    values.push_back(std::move(*s));
  }
  return values;
}

Status ByteReader::expect_end() const {
  if (at_end()) return Status::ok();
  return error_here(std::to_string(remaining()) + " unread bytes at the end");
}

Error ByteReader::error_here(const std::string& message) const {
  std::string text = context_.empty() ? std::string() : context_ + ": ";
  text += message + " (at byte offset " + std::to_string(offset()) + ")";
  return Error(std::move(text));
}

Error ByteReader::underflow(uint64_t count, size_t size, const char* what) const {
  // count * size may not fit in 64 bits when count is garbage; say it in parts.
  std::string need = size == 1 || count == 1
                         ? std::to_string(count * size) + " bytes"
                         : std::to_string(count) + " x " + std::to_string(size) + " bytes";
  return error_here("need " + need + " for " + what + ", only " + std::to_string(remaining()) +
                    " left");
}

}  // namespace grounded
