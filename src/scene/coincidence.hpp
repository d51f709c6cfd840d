#pragma once
// Coincident primitives: two primitives that draw the same surface (tubes, segments and arrow
// shafts of about one radius along one axis, rings on one circle). Their meshes differ by
// tessellation only, so a depth test alone decides between them by rounding and facet phase
// (z-fighting: alternating stripes). The one rule: the later primitive in the scene (element
// order, then a composite element's expansion order) wins, in the PNG and in vector output
// alike, by a depth bias towards the viewer larger than the facets' depth error
// (docs/architecture.md, docs/vector.md).
#include "scene/scene.hpp"

#include <cstddef>
#include <vector>

namespace rotviz::scene {

/// How far (world units, along the view ray towards the eye) each primitive of `primitives` is
/// moved in depth: 0 when it coincides with no other primitive as below (drawn exactly as
/// without the rule). An opaque primitive lies in front of each earlier opaque one i it
/// coincides with: the largest, over them, of
///   bias_i + max(r_i − r, 0) + 0.15 max(r_i, r)
/// (r a curve's radius or a ring's thickness), more than the facets' depth error (0.134 r for 6
/// facets, the fewest render/mesh_cache.hpp draws) and than the rim of a slightly thicker
/// earlier one. A translucent primitive (drawn after the opaque ones, without depth writes) lies
/// likewise in front of the earlier translucent ones, but behind every opaque one it coincides
/// with, earlier or later, at most bias_i − max(r − r_i, 0) − 0.15 max(r_i, r): a faint copy
/// never tints the solid it lies in (euler-gimbal-family's copies of the main gimbal's axles).
///
/// Coincide: curves (Tube, Segment, an Arrow's shaft) whose radii agree within a factor 0.8
/// (a tube 0.8 as thick can show through a 6-faceted one's facets) and whose centre lines
/// share a stretch (a vertex or segment midpoint of one within 2% of the radius of the other's
/// polyline, with tangents within 0.02 rad); rings with the same centre, radius and (unsigned)
/// normal (1e-6 relative) and thicknesses within 0.8. Spheres and patches never coincide here:
/// equal spheres have equal meshes, and a patch is lifted off its sphere by the scene
/// (sphere-atlas).
///
/// Work, near-linear in the primitives and their centre-line points: every curve's segments go
/// into a uniform grid (cell the least power of 2 >= 4 max(its mean segment length, 2 x its
/// tolerance); one grid for each such cell side), and each vertex and segment midpoint of a
/// curve is tested only against the segments listed in its own cell of each grid (those it can
/// lie on), each other curve at most until it is found; rings are compared only with those of
/// about their radius (sorted by it). A hostile scene (many segments in one cell, many rings of
/// one radius, curves of many sizes in many grids) is bounded by a budget of tests and cell
/// lookups, 64 per primitive and per centre-line point plus 2^20: past it no further pair is taken
/// as coincident (their primitives may lack a bias: z-fighting, never a hang). `beaten`, when
/// given, receives for each primitive whether one it coincides with wins over it (a later one, or
/// an opaque one over a translucent one); `work`, when given, receives the counts.
struct CoincidenceWork {
  std::size_t ring_tests = 0;           // pairs of rings compared
  std::size_t point_segment_tests = 0;  // a point against a segment (distance, then tangent)
  std::size_t cell_lookups = 0;         // a point looking up its cell in one grid
  bool budget_exhausted = false;
};
std::vector<double> coincidence_biases(const std::vector<Primitive>& primitives,
                                       std::vector<bool>* beaten = nullptr,
                                       CoincidenceWork* work = nullptr);

}  // namespace rotviz::scene
