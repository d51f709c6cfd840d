#pragma once
// The mesh shader's lighting (shaders/mesh.frag) evaluated on the CPU, so that the vector
// figures' gradients take the colours the PNG gives the same surface.
#include "scene/color.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotviz {

/// The colour of a surface point of base colour `base` (sRGB, straight alpha, kept) with the
/// unit normal `normal` at `position`, both in camera space (the viewer at the origin looking
/// down −z), under `lights` (camera space, towards the light; the first is the key light) and
/// `ambient`. As mesh.frag, in linear RGB with gamma 2 (c_lin = c²):
///   diffuse = ambient (0.8 + 0.2 n_y) + Σ_i I_i max(n·l_i, 0)   (the first four lights)
///   s = max(n·h, 0)^32,  h = normalize(l_0 + normalize(−position))
///   colour = sqrt(clamp(c_lin · diffuse + 0.18 I_0 s, 0, 1)).
scene::Color shade(const scene::Color& base, const Eigen::Vector3d& normal,
                   const Eigen::Vector3d& position, const std::vector<scene::Light>& lights,
                   double ambient);

}  // namespace rotviz
