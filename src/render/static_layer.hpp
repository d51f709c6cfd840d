#pragma once
// The leading opaque primitives that a sequence's frames share (a world frame, an axis, a sphere
// and its grid, fixed rings), drawn once into multisample colour and depth buffers of their own
// and copied into each frame in place of its clear, so that only the moving parts are drawn
// again. The copy is sample for sample, and the moving parts are drawn over the same colour and
// depth as when everything is drawn, so the pixels are the same (tests/render/static_layer_test
// renders every preset's animation both ways).
#include "image/pixel_rect.hpp"
#include "render/multisample_target.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotviz {

/// Everything other than the primitives that their samples depend on.
struct StaticLayerKey {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  int width = 0, height = 0, samples = 0;
  bool transparent = false;
  std::vector<scene::Light> lights;
  double ambient = 0.0;
};

/// Whether two primitives are equal in every field (exactly: they would be drawn alike).
bool same_primitive(const scene::Primitive& a, const scene::Primitive& b);

class StaticLayer {
 public:
  /// For a frame whose opaque primitives, in draw order, are `opaque`, drawn with the depth
  /// biases `biases` (scene/coincidence.hpp; part of what a primitive draws, and it depends on
  /// primitives outside the layer): how many leading ones the
  /// layer holds, ready to copy (0: draw them all). Builds or rebuilds the layer (drawing the
  /// leading primitives that equal the previous frame's through `draw`, into the layer's own
  /// target, cleared to `clear`) when that pays: they were the same last frame. Leaves the
  /// layer's target bound after a build; the caller binds its own again.
  template <class Draw>
  std::size_t prepare(const StaticLayerKey& key, const std::vector<const scene::Primitive*>& opaque,
                      const std::vector<double>& biases, const float clear[4], Draw draw);
  /// Copies the layer's colour and depth samples of `rect` into `target` (same size and sample
  /// count).
  void copy_to(const MultisampleTarget& target, const PixelRect& rect) const {
    layer_.copy_to(target, rect);
  }
  /// Which build of the layer holds its pixels: changes at every (re)build (0: never built). Two
  /// frames for which prepare() returned non-zero with the same generation share every sample of
  /// the layer.
  std::uint64_t generation() const { return generation_; }

 private:
  /// How many leading primitives of `opaque` (with `biases`) equal `held`'s (with
  /// `held_biases`).
  static std::size_t common_prefix(const std::vector<scene::Primitive>& held,
                                   const std::vector<double>& held_biases,
                                   const std::vector<const scene::Primitive*>& opaque,
                                   const std::vector<double>& biases);
  static bool same_key(const StaticLayerKey& a, const StaticLayerKey& b);

  MultisampleTarget layer_;
  StaticLayerKey key_;                      // of the layer's pixels
  std::vector<scene::Primitive> held_;      // the primitives drawn into the layer
  std::vector<double> held_biases_;         // and their depth biases
  StaticLayerKey previous_key_;             // of the previous frame
  std::vector<scene::Primitive> previous_;  // the previous frame's opaque primitives
  std::vector<double> previous_biases_;     // and their depth biases
  bool has_previous_ = false;
  std::uint64_t generation_ = 0;
};

template <class Draw>
std::size_t StaticLayer::prepare(const StaticLayerKey& key,
                                 const std::vector<const scene::Primitive*>& opaque,
                                 const std::vector<double>& biases, const float clear[4],
                                 Draw draw) {
  const std::size_t unchanged = has_previous_ && same_key(key, previous_key_)
                                    ? common_prefix(previous_, previous_biases_, opaque, biases)
                                    : 0;
  previous_key_ = key;
  previous_.clear();
  for (const scene::Primitive* p : opaque) previous_.push_back(*p);
  previous_biases_ = biases;
  has_previous_ = true;
  if (!held_.empty() && same_key(key, key_) &&
      common_prefix(held_, held_biases_, opaque, biases) == held_.size() &&
      held_.size() >= unchanged) {
    return held_.size();
  }
  if (unchanged == 0) {
    held_.clear();
    return 0;
  }
  // (Re)build: the whole image cleared, so that any later frame's content rectangle finds the
  // background there; the primitives lie inside every frame's content rectangle.
  layer_.ensure(key.width, key.height, key.samples);
  layer_.bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  held_.assign(previous_.begin(), previous_.begin() + static_cast<std::ptrdiff_t>(unchanged));
  held_biases_.assign(biases.begin(), biases.begin() + static_cast<std::ptrdiff_t>(unchanged));
  key_ = key;
  ++generation_;
  for (std::size_t i = 0; i < unchanged; ++i) draw(i);
  return unchanged;
}

}  // namespace rotviz
