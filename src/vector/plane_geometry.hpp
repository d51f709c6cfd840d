#pragma once
// Polygons and polylines on the page (pixels, x right, y down): the convex hull of an arrow
// head's silhouette, its outline moved inside it, and a curve's polyline with the points it
// does not need left out. Plain geometry on Polyline2: no scene, no depth.
#include "vector/display_list.hpp"

#include <vector>

namespace rotviz {

/// The convex hull of `points` (Andrew's monotone chain, A. M. Andrew, Inf. Process. Lett. 9,
/// 1979): its vertices counter-clockwise in a y-up frame (clockwise on the page), starting at
/// the lowest x (then lowest y); collinear points and repeats left out. Fewer than three
/// distinct points give those points.
Polyline2 convex_hull(std::vector<Eigen::Vector2d> points);

/// The convex polygon `p` (either winding) moved inwards by `d`: each edge along its inward
/// normal, a vertex to the meeting point of its two moved edges, p_i + d (n₀ + n₁) / (1 + n₀·n₁)
/// (the miter d / cos(θ/2) along the bisector). `p` itself when it has fewer than 3 vertices or
/// a vertex is too sharp for that (1 + n₀·n₁ = 2 cos²(θ/2) < 0.1: an interior angle under about
/// 26°, whose miter would reach beyond 4.5 d) or degenerate (a repeated vertex: no normal).
/// Precondition: d is small against the polygon (an inset past its inradius folds it over).
Polyline2 inset_convex(const Polyline2& p, double d);

/// Douglas–Peucker (D. H. Douglas, T. K. Peucker, Cartographica 10, 1973): the points of `p`
/// needed to stay within `tolerance` of it, the first and last always kept. A point is kept
/// when it lies more than `tolerance` from the chord of the span it is in (its distance to the
/// chord's line; to the chord's start when the chord is shorter than 1e-12). Fewer than three
/// points are returned as they are.
Polyline2 simplify(const Polyline2& p, double tolerance);

}  // namespace rotviz
