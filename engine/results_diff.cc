#include "engine/results_diff.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "engine/graph_runner.h"

namespace grounded {

using nlohmann::json;

namespace {

constexpr std::size_t kShownChars = 72;  // a value's text beyond this is cut, so a line stays a line

std::string shown(const json& v) {
  std::string text = v.dump();
  if (text.size() > kShownChars) text = text.substr(0, kShownChars - 3) + "...";
  return text;
}

bool is_identifier(const std::string& key) {
  if (key.empty() || !(std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_')) return false;
  return std::all_of(key.begin(), key.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

bool whole_number(const json& v) { return v.is_number_integer(); }  // signed or unsigned

class Differ {
 public:
  Differ(const DiffTolerance& tolerance, std::size_t limit) : tolerance_(tolerance), limit_(limit) {}

  // False once the limit is reached (the caller stops walking).
  bool walk(const std::string& path, const json& a, const json& b) {
    if (a.is_object() && b.is_object()) return walk_objects(path, a, b);
    if (a.is_array() && b.is_array()) return walk_arrays(path, a, b);
    if (a.is_number() && b.is_number()) {
      if (whole_number(a) && whole_number(b)) return a == b || add(path, a, b, "value");
      const double x = a.get<double>(), y = b.get<double>();
      const double allowed = tolerance_.absolute + tolerance_.relative * std::max(std::fabs(x), std::fabs(y));
      return std::fabs(x - y) <= allowed || add(path, a, b, allowed > 0 ? "tolerance" : "value");
    }
    if (a.type() != b.type()) return add(path, a, b, "type");
    return a == b || add(path, a, b, "value");
  }

  // A key, or a part asked for by diff_results' `only`, that one of the two documents lacks.
  bool add_absent(const std::string& path, const json* a, const json* b) {
    return record({path, a ? shown(*a) : "(absent)", b ? shown(*b) : "(absent)", "absent"});
  }

  std::vector<ResultDifference> found;
  bool more = false;

 private:
  bool walk_objects(const std::string& path, const json& a, const json& b) {
    for (const auto& [key, value] : a.items()) {
      const std::string at = path_with_key(path, key);
      const auto other = b.find(key);
      if (other == b.end() ? !add_absent(at, &value, nullptr) : !walk(at, value, *other)) return false;
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key) && !add_absent(path_with_key(path, key), nullptr, &value)) return false;
    return true;
  }

  bool walk_arrays(const std::string& path, const json& a, const json& b) {
    if (a.size() != b.size() && !record({path.empty() ? "(top)" : path, std::to_string(a.size()) + " elements",
                                         std::to_string(b.size()) + " elements", "length"}))
      return false;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      if (!walk(path_with_index(path, i), a[i], b[i])) return false;
    return true;
  }

  bool add(const std::string& path, const json& a, const json& b, const char* why) {
    return record({path.empty() ? "(top)" : path, shown(a), shown(b), why});
  }

  // A difference past the limit is not kept: it only tells that there are more.
  bool record(ResultDifference d) {
    if (limit_ != 0 && found.size() == limit_) {
      more = true;
      return false;
    }
    found.push_back(std::move(d));
    return true;
  }

  DiffTolerance tolerance_;
  std::size_t limit_;
};

}  // namespace

std::string path_with_key(const std::string& path, const std::string& key) {
  if (is_identifier(key)) return path.empty() ? key : path + "." + key;
  return path + "[" + json(key).dump() + "]";
}

std::string path_with_index(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::vector<ResultDifference> diff_json(const json& first, const json& second, const DiffTolerance& tolerance,
                                        std::size_t limit, bool* more) {
  Differ d(tolerance, limit);
  d.walk("", first, second);
  if (more) *more = d.more;
  return std::move(d.found);
}

std::vector<ResultDifference> diff_results(const json& first, const json& second, const DiffTolerance& tolerance,
                                           std::size_t limit, bool* more, const std::vector<std::string>& only) {
  auto deterministic = [](const json& r) { return r.is_object() ? strip_provenance(r) : r; };
  const json a = deterministic(first), b = deterministic(second);
  if (only.empty()) return diff_json(a, b, tolerance, limit, more);
  Differ d(tolerance, limit);
  for (const auto& path : only) {
    const auto pointer = parse_result_path(path);
    if (!pointer) throw std::invalid_argument("'" + path + "' is not a path such as summary.unified or x[\"a/b\"][0]");
    const json* part_a = a.contains(*pointer) ? &a.at(*pointer) : nullptr;
    const json* part_b = b.contains(*pointer) ? &b.at(*pointer) : nullptr;
    // A part in neither is a path mistyped, which must not pass for "the same".
    if (!part_a && !part_b) throw std::invalid_argument("'" + path + "': neither run has it");
    const bool going_on = part_a && part_b ? d.walk(path, *part_a, *part_b) : d.add_absent(path, part_a, part_b);
    if (!going_on) break;
  }
  if (more) *more = d.more;
  return std::move(d.found);
}

std::optional<json::json_pointer> parse_result_path(const std::string& path) {
  std::string pointer;
  auto add = [&](const std::string& step) {
    pointer += '/';
    for (char c : step) pointer += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  };
  std::size_t i = 0;
  auto identifier = [&]() -> bool {
    const std::size_t start = i;
    while (i < path.size() && (std::isalnum(static_cast<unsigned char>(path[i])) || path[i] == '_')) ++i;
    if (i == start || std::isdigit(static_cast<unsigned char>(path[start]))) return false;
    add(path.substr(start, i - start));
    return true;
  };
  if (path.empty() || (path[0] != '[' && !identifier())) return std::nullopt;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      if (!identifier()) return std::nullopt;
    } else if (path[i] == '[' && i + 1 < path.size() && path[i + 1] == '"') {
      std::size_t end = i + 2;  // the closing quote: past every backslash-escaped character
      while (end < path.size() && path[end] != '"') end += path[end] == '\\' ? 2 : 1;
      if (end + 1 >= path.size() || path[end + 1] != ']') return std::nullopt;
      try {
        add(json::parse(path.substr(i + 1, end - i)).get<std::string>());
      } catch (const json::exception&) {
        return std::nullopt;
      }
      i = end + 2;
    } else if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string digits = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
      add(digits);
      i = close + 1;
    } else {
      return std::nullopt;
    }
  }
  return json::json_pointer(pointer);
}

}  // namespace grounded
