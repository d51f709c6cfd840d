#pragma once
// Suggestions for a mistyped name: a key of a scene or a manifest, a parameter, a definition, a
// function, an element type, a preset.
//
// The bound: a candidate is suggested when its Levenshtein distance (insertions, deletions and
// substitutions, each 1; a swap of two letters is 2) to the name is at most 3, or when the name
// is a prefix of it; the closest come first (a prefix counts as 0; ties in alphabetical order),
// at most 3 of them.
#include <cstddef>
#include <string>
#include <vector>

namespace rotviz::scene {

/// The Levenshtein distance between `a` and `b` (bytes).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The names in `candidates` within the bound above, best first, at most 3.
std::vector<std::string> suggestions(const std::string& name,
                                     const std::vector<std::string>& candidates);

/// " (did you mean a, b?)" for the suggestions, or "" when there are none.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace rotviz::scene
