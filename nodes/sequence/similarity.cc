#include "nodes/sequence/similarity.h"

#include <cmath>
#include <stdexcept>

#include "nodes/sequence/needleman_wunsch.h"

namespace grounded::sequence {

namespace {

void check_options(const SimilarityOptions& options) {
  if (options.kind == SimilarityKind::kExponential && !(std::isfinite(options.sigma) && options.sigma > 0.0)) {
    throw std::invalid_argument("sigma: must be finite and > 0, got " + std::to_string(options.sigma));
  }
}

double convert(double cost, std::size_t la, std::size_t lb, double gap, const SimilarityOptions& options) {
  const double worst = gap * static_cast<double>(la + lb);
  const double normalised = worst > 0.0 ? std::min(cost / worst, 1.0) : 0.0;
  return options.kind == SimilarityKind::kLinear ? 1.0 - normalised : std::exp(-normalised / options.sigma);
}

}  // namespace

SimilarityKind parse_similarity_kind(const std::string& name) {
  if (name == "exponential") return SimilarityKind::kExponential;
  if (name == "linear") return SimilarityKind::kLinear;
  throw std::invalid_argument("similarity: expected exponential or linear, got '" + name + "'");
}

double cost_to_similarity(double cost, std::size_t length_a, std::size_t length_b, double gap,
                          const SimilarityOptions& options) {
  check_gap(gap);
  check_options(options);
  if (!std::isfinite(cost) || cost < 0.0) {
    throw std::invalid_argument("cost: must be finite and >= 0, got " + std::to_string(cost));
  }
  return convert(cost, length_a, length_b, gap, options);
}

Eigen::MatrixXd similarity_matrix(const Eigen::MatrixXf& cost, std::span<const std::size_t> lengths, double gap,
                                  const SimilarityOptions& options) {
  check_gap(gap);
  check_options(options);
  if (cost.rows() != cost.cols() || static_cast<std::size_t>(cost.rows()) != lengths.size()) {
    throw std::invalid_argument("cost: expected a " + std::to_string(lengths.size()) + "x" +
                                std::to_string(lengths.size()) + " matrix (one row per length), got " +
                                std::to_string(cost.rows()) + "x" + std::to_string(cost.cols()));
  }
  const Eigen::Index n = cost.rows();
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = cost(i, j);
      if (!std::isfinite(c) || c < 0.0) {
        throw std::invalid_argument("cost: row " + std::to_string(i) + ", column " + std::to_string(j) +
                                    " must be finite and >= 0, got " + std::to_string(c));
      }
      out(i, j) = convert(c, lengths[i], lengths[j], gap, options);
    }
  }
  return out;
}

}  // namespace grounded::sequence
