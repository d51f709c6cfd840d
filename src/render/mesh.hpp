#pragma once
// Triangle meshes with per-vertex normals, built on the CPU (no GL). Unit shapes are scaled and
// placed by a model matrix; the tube is built in world space along its polyline.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace rotviz {

struct Vertex {
  float position[3];
  float normal[3];  // unit length, pointing out of the solid
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // counter-clockwise triangles seen from outside
};

/// Cylinder of radius 1 along +z from z = 0 to z = 1, with both end discs.
Mesh make_cylinder(int segments);

/// Cone with a base disc of radius 1 at z = 0 and its apex at (0, 0, 1).
Mesh make_cone(int segments);

/// Unit sphere about the origin; `rings` ≥ 2 latitude bands, `segments` ≥ 3 longitude steps.
Mesh make_sphere(int rings, int segments);

/// The band of the unit sphere between polar angles theta0 < theta1 (from +z), an open surface
/// facing outwards. Precondition: 0 <= theta0 < theta1 <= π.
Mesh make_sphere_band(double theta0, double theta1, int rings, int segments);

/// Torus about the z axis: centre circle of radius 1 in the xy plane, tube radius `minor`.
/// Precondition: 0 < minor < 1.
Mesh make_torus(double minor, int segments, int tube_segments);

/// Tube of radius `radius` along the polyline `points`, with flat end discs. Cross-sections are
/// carried along the curve by parallel transport (rotation-minimising, no twist). Consecutive
/// duplicate points are skipped; fewer than two distinct points give an empty mesh.
Mesh make_tube(const std::vector<Eigen::Vector3d>& points, double radius, int segments);

/// The pieces of the polyline `points` that are drawn in a dashed style: starting with a dash,
/// alternating `dash` and `gap` lengths of arc. Precondition: dash > 0, gap > 0.
std::vector<std::vector<Eigen::Vector3d>> split_dashes(const std::vector<Eigen::Vector3d>& points,
                                                       double dash, double gap);

}  // namespace rotviz
