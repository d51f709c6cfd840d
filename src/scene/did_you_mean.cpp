#include "scene/did_you_mean.hpp"

#include <algorithm>
#include <utility>

namespace rotviz::scene {

// The classic two-row dynamic programme: row[j] is the distance between a[0, i) and b[0, j).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> suggestions(const std::string& name,
                                     const std::vector<std::string>& candidates) {
  constexpr std::size_t kMaxDistance = 3, kMaxSuggestions = 3;
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    const bool prefix = c.rfind(name, 0) == 0 && !name.empty();
    if (d <= kMaxDistance || prefix) scored.emplace_back(prefix ? 0 : d, c);
  }
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < kMaxSuggestions; ++i) {
    out.push_back(scored[i].second);
  }
  return out;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string list;
  for (const std::string& s : suggestions(name, candidates)) list += (list.empty() ? "" : ", ") + s;
  return list.empty() ? "" : " (did you mean " + list + "?)";
}

}  // namespace rotviz::scene
