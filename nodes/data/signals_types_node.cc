// Registers the perception payload types (data/signals.h, sequence/som.h)
// with the engine: stable names, JSON views and byte forms.
#include <algorithm>
#include <cmath>

#include "engine/payload_type.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_serialize.h"

namespace grounded::data {
namespace {

nlohmann::json matrix_rows(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json meta_json(const Metadata& m) {
  nlohmann::json j = nlohmann::json::object();
  if (!m.object.empty()) j["object"] = m.object;
  if (m.trial >= 0) j["trial"] = m.trial;
  if (!m.behaviour.empty()) j["behaviour"] = m.behaviour;
  if (!m.block.empty()) j["block"] = m.block;
  if (!m.modality.empty()) j["modality"] = m.modality;
  return j;
}

nlohmann::json audio_json(const void* p) {
  const auto& a = *static_cast<const Audio*>(p);
  // A summary: the samples themselves are too many for a JSON view.
  double peak = 0.0;
  for (float s : a.samples) peak = std::max(peak, double(std::abs(s)));
  return {{"sample_rate", a.sample_rate}, {"samples", a.samples.size()}, {"peak", peak}};
}

nlohmann::json spectrogram_json(const void* p) {
  const auto& s = *static_cast<const Spectrogram*>(p);
  return {{"bins", s.values.rows()}, {"frames", s.values.cols()}, {"hop_s", s.hop_s}, {"bin_hz", s.bin_hz},
          {"values", matrix_rows(s.values)}};
}

nlohmann::json track_json(const void* p) {
  const auto& t = *static_cast<const Track*>(p);
  nlohmann::json out = nlohmann::json::object();
  for (size_t f = 0; f < t.names.size(); ++f) out[t.names[f]] = matrix_rows(t.positions[f]);
  return out;
}

nlohmann::json movement_json(const void* p) {
  const auto& m = *static_cast<const MovementSequence*>(p);
  return {{"rows", m.rows}, {"values", matrix_rows(m.values)}};
}

nlohmann::json state_json(const void* p) { return static_cast<const StateSequence*>(p)->states; }

nlohmann::json sequence_set_json(const void* p) {
  const auto& s = *static_cast<const SequenceSet*>(p);
  nlohmann::json meta = nlohmann::json::array();
  for (const auto& m : s.meta) meta.push_back(meta_json(m));
  return {{"items", s.items}, {"sequences", s.sequences}, {"meta", meta}};
}

nlohmann::json similarity_json(const void* p) {
  const auto& s = *static_cast<const SimilarityMatrix*>(p);
  return {{"items", s.items}, {"kind", s.kind}, {"values", matrix_rows(s.values)}};
}

nlohmann::json som_json(const void* p) {
  const auto& m = *static_cast<const sequence::SomModel*>(p);
  // Node k's weight vector is row k here (columns of m.weights).
  return {{"rows", m.rows}, {"cols", m.cols}, {"dim", m.dim()},
          {"weights", matrix_rows(m.weights.transpose())}};
}

}  // namespace
}  // namespace grounded::data

#define GROUNDED_SIGNAL_TYPE(CppType, name, text, json_fn)  \
  GROUNDED_REGISTER_TYPE(CppType, name, [](grounded::PayloadType& t) { \
    t.doc = text;                                          \
    t.to_json = json_fn;                                   \
    grounded::data::add_serializer<CppType>(t);            \
  })

GROUNDED_SIGNAL_TYPE(grounded::data::Audio, "Audio", "mono audio samples in [-1, 1) with their sample rate",
                     grounded::data::audio_json);
GROUNDED_SIGNAL_TYPE(grounded::data::Spectrogram, "Spectrogram", "log-power spectrogram, bins x frames",
                     grounded::data::spectrogram_json);
GROUNDED_SIGNAL_TYPE(grounded::data::Track, "Track", "per tracked feature, frames x [x,y(,z)] positions",
                     grounded::data::track_json);
GROUNDED_SIGNAL_TYPE(grounded::data::MovementSequence, "MovementSequence",
                     "0/1 movement, rows are features (block, object), columns frames",
                     grounded::data::movement_json);
GROUNDED_SIGNAL_TYPE(grounded::data::StateSequence, "StateSequence", "one state per frame (SOM node or code)",
                     grounded::data::state_json);
GROUNDED_SIGNAL_TYPE(grounded::data::SequenceSet, "SequenceSet", "one state sequence per named item",
                     grounded::data::sequence_set_json);
GROUNDED_SIGNAL_TYPE(grounded::data::SimilarityMatrix, "SimilarityMatrix",
                     "n x n similarities (or costs) between named items", grounded::data::similarity_json);
GROUNDED_SIGNAL_TYPE(grounded::sequence::SomModel, "SomModel", "trained self-organising map (grid + weights)",
                     grounded::data::som_json);
