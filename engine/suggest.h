// "Did you mean ...": the nearest valid names to a misspelt one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace grounded {

size_t edit_distance(std::string_view a, std::string_view b);

// Up to `max_results` candidates close to `word` (distance <= max(2, |word|/3),
// or sharing a dotted suffix/prefix), nearest first, ties in candidate order.
std::vector<std::string> nearest_names(std::string_view word, const std::vector<std::string>& candidates,
                                       size_t max_results = 3);

// " (did you mean 'a' or 'b'?)", or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace grounded
