#pragma once
// Shared by the scene tests: the message of the SceneError a call throws.
#include "scene/scene_error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz::scene {

/// The message of the SceneError thrown by `f`, or "" (and a test failure) if none is thrown.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError thrown";
  return "";
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace rotviz::scene
