#include "vector/shading.hpp"

#include <algorithm>
#include <cmath>

namespace rotviz {

scene::Color shade(const scene::Color& base, const Eigen::Vector3d& normal,
                   const Eigen::Vector3d& position, const std::vector<scene::Light>& lights,
                   double ambient) {
  const std::size_t count = std::min<std::size_t>(lights.size(), 4);  // mesh.frag's k_max_lights
  double diffuse = ambient * (0.8 + 0.2 * normal.y());
  for (std::size_t i = 0; i < count; ++i) {
    diffuse += lights[i].intensity * std::max(normal.dot(lights[i].direction.normalized()), 0.0);
  }
  double highlight = 0;
  if (count > 0) {
    const Eigen::Vector3d h =
        (lights[0].direction.normalized() + (-position).normalized()).normalized();
    highlight = 0.18 * lights[0].intensity * std::pow(std::max(normal.dot(h), 0.0), 32.0);
  }
  auto channel = [&](float c) {
    return static_cast<float>(std::sqrt(std::clamp(c * c * diffuse + highlight, 0.0, 1.0)));
  };
  return {channel(base.r), channel(base.g), channel(base.b), base.a};
}

}  // namespace rotviz
