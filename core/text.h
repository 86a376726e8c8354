#pragma once
// Small text helpers shared by loaders and the command line.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace core {

/// Edit distance (insertions, deletions, substitutions) between two strings.
int EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be a plausible typo.
std::optional<std::string> ClosestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

/// "; did you mean `x`?" or "" when nothing is close.
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

/// Joins items with a separator.
std::string Join(const std::vector<std::string>& items, std::string_view separator);

}  // namespace core
