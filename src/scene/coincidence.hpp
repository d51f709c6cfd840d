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

/// Enclosed curves: a curve of less than 0.8 times another's radius (so not coincident with it)
/// along an opaque curve's centre line lies inside it (the world z axis, 0.013, inside the
/// `rotviz new` starter's z′ shaft, 0.0192). The thicker one covers it wherever it encloses it,
/// whatever their order: the facets of the thicker lie at least R cos(π/6) = 0.866 R from its
/// axis, beyond the thinner's surface, so the PNG's depth test hides the thinner there by
/// geometry, and the vector builder hides it by the same rule (a sample whose tube lies inside
/// the other's: its centre within R − r of the other's centre line). For each primitive, the
/// opaque curves that may enclose it: those of more than 1 / 0.8 its radius on whose centre line
/// one of its vertices or segment midpoints lies (coincidence_biases's test and tolerance),
/// ascending, each with its radius and centre line (an arrow's: its shaft's, and its head, the
/// cone from the shaft's end, of `head_radius` there, to `head_apex`: it encloses the thinner
/// curve likewise, as far as its radius there exceeds the thinner's); found with the same grids
/// and within the same budget (`work`).
struct Enclosure {
  std::size_t curve = 0;  // index into `primitives`
  double radius = 0;
  std::vector<Eigen::Vector3d> line;
  double head_radius = 0;  // 0: no head
  Eigen::Vector3d head_apex = Eigen::Vector3d::Zero();
};
std::vector<std::vector<Enclosure>> enclosing_curves(const std::vector<Primitive>& primitives,
                                                     CoincidenceWork* work = nullptr);

}  // namespace rotviz::scene
