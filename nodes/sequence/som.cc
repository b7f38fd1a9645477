// Self-organising map: Kohonen 1982; schedule and conventions after MiniSom
// (Vettigli, minisom.py @2eb8bd7); use in the thesis: Griffith 2011 §5.2.3 and
// Sinapov et al. 2009. Departures from MiniSom: weights initialised from
// drawn training columns; training on a random sample_fraction of the input
// (the thesis' 5%) for `epochs` reshuffled passes.
#include "nodes/sequence/som.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "nodes/numeric/matrix_checks.h"

namespace grounded::sequence {
namespace {

// Uniform integer in [0, n) by rejection, identical on every standard library.
std::uint64_t bounded(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return r % n;
}

template <typename T>
void shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[bounded(rng, i)]);
}

void check_dim(const SomModel& model, Eigen::Index dim, const char* what) {
  if (dim != model.weights.rows())
    throw std::invalid_argument(std::string(what) + ": input has " + std::to_string(dim) + " rows but the SOM has dim " +
                                std::to_string(model.weights.rows()));
}

double squared_distance(const double* a, const double* b, Eigen::Index dim) {
  double s = 0.0;
  for (Eigen::Index i = 0; i < dim; ++i) {
    const double d = a[i] - b[i];
    s += d * d;
  }
  return s;
}

int bmu(const SomModel& model, const double* x) {
  const Eigen::Index dim = model.weights.rows();
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < model.nodes(); ++k) {
    const double d = squared_distance(model.weights.col(k).data(), x, dim);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

void update(SomModel& m, const double* x, double eta, double sigma, int winner) {
  const auto [wr, wc] = m.coordinates(winner);
  const double denom = 2.0 * sigma * sigma;
  std::vector<double> hr(static_cast<std::size_t>(m.rows)), hc(static_cast<std::size_t>(m.cols));
  for (int r = 0; r < m.rows; ++r) hr[std::size_t(r)] = std::exp(-double((r - wr) * (r - wr)) / denom);
  for (int c = 0; c < m.cols; ++c) hc[std::size_t(c)] = std::exp(-double((c - wc) * (c - wc)) / denom);
  const Eigen::Index dim = m.weights.rows();
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) {
      const double g = eta * (hr[std::size_t(r)] * hc[std::size_t(c)]);
      double* w = m.weights.col(r * m.cols + c).data();
      for (Eigen::Index i = 0; i < dim; ++i) w[i] += g * (x[i] - w[i]);
    }
}

void check_options(const SomOptions& o) {
  if (o.rows < 1 || o.cols < 1 || std::int64_t(o.rows) * o.cols > 65536)
    throw std::invalid_argument("som: rows and cols must be >= 1 with rows*cols <= 65536, got rows " +
                                std::to_string(o.rows) + ", cols " + std::to_string(o.cols));
  if (!(o.sample_fraction > 0 && o.sample_fraction <= 1))
    throw std::invalid_argument("som: sample_fraction must be in (0, 1], got " + std::to_string(o.sample_fraction));
  if (o.epochs < 1) throw std::invalid_argument("som: epochs must be >= 1, got " + std::to_string(o.epochs));
  if (!(o.learning_rate > 0 && o.learning_rate <= 1))
    throw std::invalid_argument("som: learning_rate must be in (0, 1], got " + std::to_string(o.learning_rate));
  if (!(o.sigma >= 0) || !std::isfinite(o.sigma))
    throw std::invalid_argument("som: sigma must be >= 0 (0 = automatic), got " + std::to_string(o.sigma));
}

}  // namespace

double asymptotic_decay(double p0, double t, double T) { return p0 / (1.0 + t / (T / 2.0)); }

SomModel make_som(int rows, int cols, int dim) {
  if (rows < 1 || cols < 1 || dim < 1)
    throw std::invalid_argument("som: rows, cols and dim must be >= 1, got " + std::to_string(rows) + ", " +
                                std::to_string(cols) + ", " + std::to_string(dim));
  SomModel m;
  m.rows = rows;
  m.cols = cols;
  m.weights = Eigen::MatrixXd::Zero(dim, Eigen::Index(rows) * cols);
  return m;
}

int som_update(SomModel& model, const Eigen::Ref<const Eigen::VectorXd>& x, double eta, double sigma) {
  check_dim(model, x.size(), "som_update");
  if (!(sigma > 0)) throw std::invalid_argument("som_update: sigma must be > 0, got " + std::to_string(sigma));
  const Eigen::VectorXd copy = x;
  const int winner = bmu(model, copy.data());
  update(model, copy.data(), eta, sigma, winner);
  return winner;
}

SomModel train_som(std::span<const Eigen::MatrixXd> sequences, const SomOptions& options) {
  check_options(options);
  std::vector<const double*> all;  // every input column, in concatenation order
  Eigen::Index dim = -1;
  for (std::size_t s = 0; s < sequences.size(); ++s) {
    const Eigen::MatrixXd& m = sequences[s];
    if (m.cols() == 0) continue;
    if (dim < 0) dim = m.rows();
    if (m.rows() != dim)
      throw std::invalid_argument("som: sequence " + std::to_string(s) + " has " + std::to_string(m.rows()) +
                                  " rows, expected " + std::to_string(dim));
    numeric::require_usable(m, "som: sequence " + std::to_string(s));
    for (Eigen::Index c = 0; c < m.cols(); ++c) all.push_back(m.col(c).data());
  }
  if (all.empty() || dim < 1) throw std::invalid_argument("som: no input columns to train on");
  if (all.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("som: more than 2^32 - 1 input columns");

  std::mt19937_64 rng(options.seed);
  const std::size_t n = all.size();
  const std::size_t k = std::clamp<std::size_t>(std::size_t(std::llround(options.sample_fraction * double(n))), 1, n);
  // Partial Fisher-Yates: the first k entries become a uniform sample without replacement.
  std::vector<std::uint32_t> index(n);
  std::iota(index.begin(), index.end(), 0u);
  for (std::size_t i = 0; i < k; ++i) std::swap(index[i], index[i + bounded(rng, n - i)]);
  std::vector<std::uint32_t> sample(index.begin(), index.begin() + std::ptrdiff_t(k));

  SomModel model = make_som(options.rows, options.cols, int(dim));
  for (int node = 0; node < model.nodes(); ++node)
    model.weights.col(node) = Eigen::Map<const Eigen::VectorXd>(all[sample[bounded(rng, k)]], dim);

  const double sigma0 = options.sigma > 0 ? options.sigma : std::max(options.rows, options.cols) / 2.0;
  const double T = double(options.epochs) * double(k);
  std::uint64_t t = 0;
  for (int e = 0; e < options.epochs; ++e) {
    shuffle(sample, rng);
    for (std::uint32_t i : sample) {
      const double* x = all[i];
      const double eta = asymptotic_decay(options.learning_rate, double(t), T);
      const double sigma = asymptotic_decay(sigma0, double(t), T);
      update(model, x, eta, sigma, bmu(model, x));
      ++t;
    }
  }
  return model;
}

SomModel train_som(const Eigen::MatrixXd& columns, const SomOptions& options) {
  return train_som(std::span<const Eigen::MatrixXd>(&columns, 1), options);
}

int best_matching_node(const SomModel& model, const Eigen::Ref<const Eigen::VectorXd>& x) {
  check_dim(model, x.size(), "best_matching_node");
  const Eigen::VectorXd copy = x;
  return bmu(model, copy.data());
}

std::vector<int> map_columns(const SomModel& model, const Eigen::MatrixXd& columns) {
  check_dim(model, columns.rows(), "map_columns");
  numeric::require_usable(columns, "map_columns");
  std::vector<int> states(static_cast<std::size_t>(columns.cols()));
  for (Eigen::Index c = 0; c < columns.cols(); ++c) states[std::size_t(c)] = bmu(model, columns.col(c).data());
  return states;
}

double quantization_error(const SomModel& model, const Eigen::MatrixXd& columns) {
  check_dim(model, columns.rows(), "quantization_error");
  numeric::require_usable(columns, "quantization_error");
  if (columns.cols() == 0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index c = 0; c < columns.cols(); ++c) {
    const int k = bmu(model, columns.col(c).data());
    sum += std::sqrt(squared_distance(model.weights.col(k).data(), columns.col(c).data(), columns.rows()));
  }
  return sum / double(columns.cols());
}

}  // namespace grounded::sequence
