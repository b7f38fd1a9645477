// Byte forms of the data types, for the record/replay log. Engine-facing:
// include only from *_node.cc adapters.
//
// A type T is serialisable when `encode(ByteWriter&, const T&)` and
// `Status decode(ByteReader&, T&)` overloads exist; add_serializer<T> then
// fills a PayloadType's serialize/deserialize from them.
#pragma once

#include <memory>

#include "engine/bytes.h"
#include "engine/payload_type.h"
#include "nodes/data/table.h"

namespace grounded::data {

inline void encode(ByteWriter& w, const Eigen::MatrixXd& m) {
  w.write_u64(uint64_t(m.rows()));
  w.write_u64(uint64_t(m.cols()));
  w.write_array(std::span<const double>(m.data(), size_t(m.size())));  // column-major
}
inline Status decode(ByteReader& r, Eigen::MatrixXd& m) {
  auto rows = r.read_u64();
  if (!rows) return rows.error();
  auto cols = r.read_u64();
  if (!cols) return cols.error();
  if (*cols != 0 && *rows > r.remaining() / 8 / *cols) return r.error_here("matrix shape larger than the payload");
  auto values = r.read_array<double>(*rows * *cols);
  if (!values) return values.error();
  m.resize(Eigen::Index(*rows), Eigen::Index(*cols));
  std::copy(values->begin(), values->end(), m.data());
  return {};
}

inline void encode(ByteWriter& w, const Table& t) {
  encode(w, t.values);
  w.write_strings(t.columns);
  w.write_strings(t.rows);
}
inline Status decode(ByteReader& r, Table& t) {
  GROUNDED_RETURN_IF_ERROR(decode(r, t.values));
  auto columns = r.read_strings();
  if (!columns) return columns.error();
  auto rows = r.read_strings();
  if (!rows) return rows.error();
  t.columns = std::move(*columns);
  t.rows = std::move(*rows);
  return {};
}

inline void encode_ints(ByteWriter& w, const std::vector<int>& v) {
  std::vector<int32_t> tmp(v.begin(), v.end());
  w.write_vector(tmp);
}
inline Status decode_ints(ByteReader& r, std::vector<int>& v) {
  auto tmp = r.read_vector<int32_t>();
  if (!tmp) return tmp.error();
  v.assign(tmp->begin(), tmp->end());
  return {};
}

inline void encode(ByteWriter& w, const Labels& l) {
  w.write_strings(l.items);
  encode_ints(w, l.labels);
}
inline Status decode(ByteReader& r, Labels& l) {
  auto items = r.read_strings();
  if (!items) return items.error();
  l.items = std::move(*items);
  return decode_ints(r, l.labels);
}

inline void encode(ByteWriter& w, const LabelSet& l) {
  w.write_strings(l.items);
  w.write_strings(l.names);
  for (const auto& labeling : l.labelings) encode_ints(w, labeling);
}
inline Status decode(ByteReader& r, LabelSet& l) {
  auto items = r.read_strings();
  if (!items) return items.error();
  auto names = r.read_strings();
  if (!names) return names.error();
  l.items = std::move(*items);
  l.names = std::move(*names);
  l.labelings.assign(l.names.size(), {});
  for (auto& labeling : l.labelings) GROUNDED_RETURN_IF_ERROR(decode_ints(r, labeling));
  return {};
}

inline void encode(ByteWriter& w, const TruthLabels& t) {
  w.write_strings(t.items);
  w.write_strings(t.classes);
}
inline Status decode(ByteReader& r, TruthLabels& t) {
  auto items = r.read_strings();
  if (!items) return items.error();
  auto classes = r.read_strings();
  if (!classes) return classes.error();
  t.items = std::move(*items);
  t.classes = std::move(*classes);
  return {};
}

inline void encode(ByteWriter& w, const Text& t) { w.write_string(t.text); }
inline Status decode(ByteReader& r, Text& t) {
  auto text = r.read_string();
  if (!text) return text.error();
  t.text = std::move(*text);
  return {};
}

template <class T>
void add_serializer(PayloadType& type) {
  type.serialize = [](const void* p) {
    ByteWriter w;
    encode(w, *static_cast<const T*>(p));
    return w.take();
  };
  type.deserialize = [name = type.name](std::string_view bytes) -> Expected<std::shared_ptr<const void>> {
    ByteReader r(bytes, 0, "payload " + name);
    auto value = std::make_shared<T>();
    GROUNDED_RETURN_IF_ERROR(decode(r, *value));
    GROUNDED_RETURN_IF_ERROR(r.expect_end());
    return std::shared_ptr<const void>(std::move(value));
  };
}

}  // namespace grounded::data
