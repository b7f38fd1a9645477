// Byte forms of the signal payload types (data/signals.h) and of the SOM
// model, for the record/replay log; same conventions as data/serialize.h.
// Engine-facing: include only from *_node.cc adapters.
#pragma once

#include "nodes/data/serialize.h"
#include "nodes/data/signals.h"
#include "nodes/sequence/som.h"

namespace grounded::data {

inline void encode(ByteWriter& w, const Metadata& m) {
  w.write_string(m.object);
  w.write_i64(m.trial);
  w.write_string(m.behaviour);
  w.write_string(m.block);
  w.write_string(m.modality);
}
inline Status decode(ByteReader& r, Metadata& m) {
  auto read = [&r](std::string& s) -> Status {
    auto v = r.read_string();
    if (!v) return v.error();
    s = std::move(*v);
    return {};
  };
  GROUNDED_RETURN_IF_ERROR(read(m.object));
  auto trial = r.read_i64();
  if (!trial) return trial.error();
  m.trial = *trial;
  GROUNDED_RETURN_IF_ERROR(read(m.behaviour));
  GROUNDED_RETURN_IF_ERROR(read(m.block));
  return read(m.modality);
}

// Declared before encode_list: its lookup sees only earlier overloads.
inline void encode(ByteWriter& w, const std::vector<int>& v) { encode_ints(w, v); }
inline Status decode(ByteReader& r, std::vector<int>& v) { return decode_ints(r, v); }

// u64 count, then each element with its own encode/decode.
template <class T>
void encode_list(ByteWriter& w, const std::vector<T>& v) {
  w.write_u64(v.size());
  for (const T& x : v) encode(w, x);
}
template <class T>
Status decode_list(ByteReader& r, std::vector<T>& v) {
  auto n = r.read_u64();
  if (!n) return n.error();
  // Every element takes at least one byte: a count beyond the bytes left is corrupt.
  if (*n > r.remaining()) return r.error_here("list count larger than the payload");
  v.assign(size_t(*n), T{});
  for (T& x : v) GROUNDED_RETURN_IF_ERROR(decode(r, x));
  return {};
}

inline void encode(ByteWriter& w, const Audio& a) {
  w.write_f64(a.sample_rate);
  w.write_vector(a.samples);
}
inline Status decode(ByteReader& r, Audio& a) {
  auto rate = r.read_f64();
  if (!rate) return rate.error();
  auto samples = r.read_vector<float>();
  if (!samples) return samples.error();
  a.sample_rate = *rate;
  a.samples = std::move(*samples);
  return {};
}

inline void encode(ByteWriter& w, const Spectrogram& s) {
  encode(w, s.values);
  w.write_vector(s.bin_hz);
  w.write_f64(s.hop_s);
}
inline Status decode(ByteReader& r, Spectrogram& s) {
  GROUNDED_RETURN_IF_ERROR(decode(r, s.values));
  auto hz = r.read_vector<double>();
  if (!hz) return hz.error();
  auto hop = r.read_f64();
  if (!hop) return hop.error();
  s.bin_hz = std::move(*hz);
  s.hop_s = *hop;
  return {};
}

inline void encode(ByteWriter& w, const Track& t) {
  w.write_strings(t.names);
  encode_list(w, t.positions);
}
inline Status decode(ByteReader& r, Track& t) {
  auto names = r.read_strings();
  if (!names) return names.error();
  t.names = std::move(*names);
  GROUNDED_RETURN_IF_ERROR(decode_list(r, t.positions));
  if (t.positions.size() != t.names.size()) return r.error_here("track: names and positions differ in count");
  return {};
}

inline void encode(ByteWriter& w, const MovementSequence& m) {
  w.write_strings(m.rows);
  encode(w, m.values);
}
inline Status decode(ByteReader& r, MovementSequence& m) {
  auto rows = r.read_strings();
  if (!rows) return rows.error();
  m.rows = std::move(*rows);
  return decode(r, m.values);
}

inline void encode(ByteWriter& w, const StateSequence& s) { encode_ints(w, s.states); }
inline Status decode(ByteReader& r, StateSequence& s) { return decode_ints(r, s.states); }

inline void encode(ByteWriter& w, const SequenceSet& s) {
  w.write_strings(s.items);
  encode_list(w, s.meta);
  encode_list(w, s.sequences);
}
inline Status decode(ByteReader& r, SequenceSet& s) {
  auto items = r.read_strings();
  if (!items) return items.error();
  s.items = std::move(*items);
  GROUNDED_RETURN_IF_ERROR(decode_list(r, s.meta));
  return decode_list(r, s.sequences);
}

inline void encode(ByteWriter& w, const SimilarityMatrix& s) {
  w.write_strings(s.items);
  encode_list(w, s.meta);
  encode(w, s.values);
  w.write_string(s.kind);
}
inline Status decode(ByteReader& r, SimilarityMatrix& s) {
  auto items = r.read_strings();
  if (!items) return items.error();
  s.items = std::move(*items);
  GROUNDED_RETURN_IF_ERROR(decode_list(r, s.meta));
  GROUNDED_RETURN_IF_ERROR(decode(r, s.values));
  auto kind = r.read_string();
  if (!kind) return kind.error();
  s.kind = std::move(*kind);
  return {};
}

}  // namespace grounded::data

namespace grounded::sequence {

// In this namespace so that add_serializer<SomModel> finds them by ADL.
inline void encode(ByteWriter& w, const SomModel& m) {
  w.write_i32(m.rows);
  w.write_i32(m.cols);
  data::encode(w, m.weights);
}
inline Status decode(ByteReader& r, SomModel& m) {
  auto rows = r.read_i32();
  if (!rows) return rows.error();
  auto cols = r.read_i32();
  if (!cols) return cols.error();
  GROUNDED_RETURN_IF_ERROR(data::decode(r, m.weights));
  if (*rows < 1 || *cols < 1 || m.weights.cols() != Eigen::Index(*rows) * *cols)
    return r.error_here("SOM model: grid shape does not match the weights");
  m.rows = *rows;
  m.cols = *cols;
  return {};
}

}  // namespace grounded::sequence
