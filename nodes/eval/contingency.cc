#include "nodes/eval/contingency.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace grounded::eval {
namespace {

std::vector<int> distinct_sorted(std::span<const int> v, std::span<const int> items) {
  std::vector<int> out;
  out.reserve(items.size());
  for (int i : items) out.push_back(v[i]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

int index_of(const std::vector<int>& sorted, int value) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin());
}

}  // namespace

Contingency contingency(std::span<const int> a, std::span<const int> b, const char* a_name,
                        const char* b_name) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(std::string(a_name) + " has " + std::to_string(a.size()) +
                                " items but " + b_name + " has " + std::to_string(b.size()));
  }
  Contingency c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] >= 0 && b[i] >= 0) c.items.push_back(static_cast<int>(i));
  }
  c.row_labels = distinct_sorted(a, c.items);
  c.col_labels = distinct_sorted(b, c.items);
  c.counts = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(c.row_labels.size()),
                                   static_cast<Eigen::Index>(c.col_labels.size()));
  for (int i : c.items) c.counts(index_of(c.row_labels, a[i]), index_of(c.col_labels, b[i])) += 1.0;
  c.total = static_cast<double>(c.items.size());
  return c;
}

int relabel_by_first_appearance(std::vector<int>& labels) {
  std::unordered_map<int, int> map;
  for (int& l : labels) {
    if (l < 0) {
      l = -1;
      continue;
    }
    auto [it, inserted] = map.try_emplace(l, static_cast<int>(map.size()));
    l = it->second;
  }
  return static_cast<int>(map.size());
}

}  // namespace grounded::eval
