#pragma once
// Shared by the render test suites: one GL context and one renderer for a whole suite
// (design.md: tests share one GL context per suite).
#include "render/context.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace rotviz {

/// A gtest fixture (`Base` is ::testing::Test or a TestWithParam) whose suite shares one
/// Context and Renderer, made before its first test and destroyed after its last.
template <class Base>
class GlSuite : public Base {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<Context>();
    renderer_ = std::make_unique<Renderer>(*context_);
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    context_.reset();
  }
  static Context& context() { return *context_; }
  static Renderer& renderer() { return *renderer_; }

 private:
  static inline std::unique_ptr<Context> context_;
  static inline std::unique_ptr<Renderer> renderer_;
};

}  // namespace rotviz
