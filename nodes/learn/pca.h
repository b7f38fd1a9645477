// Principal component analysis (Pearson 1901; used in Griffith 2011 §5.5 on
// 30×30 depth crops: "the first five components ≈ 90% of the variance").
//
// Follows scikit-learn's PCA(svd_solver='full') so that results can be checked
// against it (reference/algorithms.md §9): the data are centred, not scaled;
// the components come from the thin SVD of the centred data; signs are fixed
// like sklearn's svd_flip (u_based_decision): in every left singular vector
// the entry of largest magnitude (first on ties) is positive;
// explained_variance = S² / (n − 1); explained_variance_ratio divides by the
// sum over all min(n, d) components; with a variance fraction f the number
// of components is the smallest k whose cumulative ratio exceeds f
// (sklearn's searchsorted(cumsum, f, side='right') + 1).
//
// Layout: rows are samples, columns are features (one flattened image per row).
// Deterministic (Eigen's BDCSVD, no threads); a PcaModel is plain data.
#pragma once

#include <Eigen/Core>

namespace grounded::learn {

struct PcaOptions {
  int components = 0;             // k > 0: keep k components (at most min(n, d))
  double variance_fraction = 0.0; // used when components == 0: keep enough to explain
                                  // more than this fraction, in (0, 1); both 0: keep all
};

struct PcaModel {
  Eigen::VectorXd mean;                      // d, the training mean
  Eigen::MatrixXd components;                // d × k, unit columns, strongest first
  Eigen::VectorXd singular_values;           // k
  Eigen::VectorXd explained_variance;        // k, variance along each component
  Eigen::VectorXd explained_variance_ratio;  // k, fraction of the total variance
};

// Throws std::invalid_argument for fewer than 2 samples, no features,
// non-finite values or values beyond +-1e150 (naming row and column: numeric/matrix_checks.h),
// or bad options.
PcaModel fit_pca(const Eigen::MatrixXd& samples, const PcaOptions& options = {});

// Coordinates of each sample row in the component basis: (x − mean)·components.
// Throws std::invalid_argument when the feature count differs.
Eigen::MatrixXd pca_transform(const PcaModel& model, const Eigen::MatrixXd& samples);

}  // namespace grounded::learn
