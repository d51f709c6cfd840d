#include "render/static_layer.hpp"

#include <type_traits>

namespace rotviz {
namespace {

bool same_color(const scene::Color& a, const scene::Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

struct SameFields {
  bool operator()(const scene::Arrow& a, const scene::Arrow& b) const {
    return a.origin == b.origin && a.vector == b.vector && a.radius == b.radius &&
           a.head_radius == b.head_radius && a.head_length == b.head_length &&
           same_color(a.color, b.color);
  }
  bool operator()(const scene::Segment& a, const scene::Segment& b) const {
    return a.a == b.a && a.b == b.b && a.radius == b.radius && same_color(a.color, b.color);
  }
  bool operator()(const scene::Sphere& a, const scene::Sphere& b) const {
    return a.center == b.center && a.radius == b.radius && a.occluder == b.occluder &&
           same_color(a.color, b.color);
  }
  bool operator()(const scene::Tube& a, const scene::Tube& b) const {
    return a.points == b.points && a.radius == b.radius && a.show_hidden == b.show_hidden &&
           same_color(a.color, b.color);
  }
  bool operator()(const scene::Ring& a, const scene::Ring& b) const {
    return a.center == b.center && a.normal == b.normal && a.radius == b.radius &&
           a.thickness == b.thickness && same_color(a.color, b.color);
  }
  bool operator()(const scene::Patch& a, const scene::Patch& b) const {
    return a.center == b.center && a.pole == b.pole && a.radius == b.radius &&
           a.theta0 == b.theta0 && a.theta1 == b.theta1 && same_color(a.color, b.color);
  }
  template <class A, class B>
  bool operator()(const A&, const B&) const {
    return false;  // different kinds
  }
};

}  // namespace

bool same_primitive(const scene::Primitive& a, const scene::Primitive& b) {
  return std::visit(SameFields{}, a, b);
}

std::size_t StaticLayer::common_prefix(const std::vector<scene::Primitive>& held,
                                       const std::vector<double>& held_biases,
                                       const std::vector<const scene::Primitive*>& opaque,
                                       const std::vector<double>& biases) {
  std::size_t n = 0;
  while (n < held.size() && n < opaque.size() && held_biases[n] == biases[n] &&
         same_primitive(held[n], *opaque[n])) {
    ++n;
  }
  return n;
}

bool StaticLayer::same_key(const StaticLayerKey& a, const StaticLayerKey& b) {
  if (a.view != b.view || a.projection != b.projection || a.width != b.width ||
      a.height != b.height || a.samples != b.samples || a.transparent != b.transparent ||
      a.ambient != b.ambient || a.lights.size() != b.lights.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    if (a.lights[i].direction != b.lights[i].direction ||
        a.lights[i].intensity != b.lights[i].intensity) {
      return false;
    }
  }
  return true;
}

}  // namespace rotviz
