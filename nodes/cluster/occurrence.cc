#include "nodes/cluster/occurrence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nodes/numeric/matrix_checks.h"

namespace grounded::cluster {

Eigen::MatrixXd occurrence(std::span<const int> object_of, std::span<const int> outcome_of,
                           int n_objects, int n_classes, OccurrenceNorm norm) {
  if (object_of.size() != outcome_of.size()) {
    throw std::invalid_argument("occurrence: " + std::to_string(object_of.size()) + " object ids but " +
                                std::to_string(outcome_of.size()) + " outcomes");
  }
  int max_object = -1, max_class = -1;
  for (std::size_t i = 0; i < object_of.size(); ++i) {
    if (object_of[i] < 0) {
      throw std::invalid_argument("occurrence: negative object id " + std::to_string(object_of[i]) +
                                  " at interaction " + std::to_string(i));
    }
    max_object = std::max(max_object, object_of[i]);
    max_class = std::max(max_class, outcome_of[i]);
  }
  if (n_objects < 0) n_objects = max_object + 1;
  if (n_classes < 0) n_classes = max_class + 1;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n_objects, n_classes);
  for (std::size_t i = 0; i < object_of.size(); ++i) {
    if (outcome_of[i] < 0) continue;
    if (object_of[i] >= n_objects || outcome_of[i] >= n_classes) {
      throw std::invalid_argument("occurrence: interaction " + std::to_string(i) + " has object " +
                                  std::to_string(object_of[i]) + " and class " + std::to_string(outcome_of[i]) +
                                  ", outside " + std::to_string(n_objects) + " objects x " +
                                  std::to_string(n_classes) + " classes");
    }
    h(object_of[i], outcome_of[i]) += 1.0;
  }
  if (norm == OccurrenceNorm::probability) {
    for (Eigen::Index r = 0; r < h.rows(); ++r) {
      const double total = h.row(r).sum();
      if (total > 0.0) h.row(r) /= total;
    }
  }
  return h;
}

Eigen::MatrixXd zscore_columns(const Eigen::MatrixXd& m, int ddof) {
  numeric::require_usable(m, "matrix");  // a value past the bound would make the sd inf, the column all zeros
  if (ddof != 0 && ddof != 1) throw std::invalid_argument("ddof: must be 0 or 1, got " + std::to_string(ddof));
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(m.rows(), m.cols());
  const double denom = static_cast<double>(m.rows() - ddof);
  if (denom <= 0.0) return z;
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    const double mean = m.col(c).mean();
    const double sd = std::sqrt((m.col(c).array() - mean).square().sum() / denom);
    if (sd > 0.0) z.col(c) = (m.col(c).array() - mean) / sd;
  }
  return z;
}

}  // namespace grounded::cluster
