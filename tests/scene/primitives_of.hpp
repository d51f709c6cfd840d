#pragma once
// Shared by the scene tests: the primitives of one kind among an element's expansion.
#include "scene/scene.hpp"

#include <vector>

namespace rotviz::scene {

template <class T>
std::vector<T> all_of(const std::vector<Primitive>& ps) {
  std::vector<T> out;
  for (const Primitive& p : ps) {
    if (const auto* x = std::get_if<T>(&p)) out.push_back(*x);
  }
  return out;
}

}  // namespace rotviz::scene
