#pragma once
// "did you mean": the nearest of a set of names to a mistyped one, by edit distance. Shared by
// the config reader (unknown keys) and the command line (unknown options and commands).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dronebee::config {

/// Edits (insert, delete, substitute, swap two neighbours) that turn `a` into `b`.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, if it is near enough to be what was meant: one edit away,
/// else one that starts with `word` (3 letters or more), else within a third of the word's
/// length (at least 2 edits). None for a word of one letter. Ties: the first candidate.
std::optional<std::string> nearestName(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace dronebee::config
