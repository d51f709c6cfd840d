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
/// distinct points give those points once each (collinear ones: the two ends).
Polyline2 convex_hull(std::vector<Eigen::Vector2d> points);

/// The convex polygon `p` (either winding) moved inwards by `d`: each edge along its inward
/// normal, a vertex to the meeting point of its two moved edges, p_i + d (n₀ + n₁) / (1 + n₀·n₁)
/// (n₀, n₁ the unit inward normals of the edges before and after it; the vertex moves
/// d / sin(α/2) along the bisector of its interior angle α). `p` itself when it has fewer than 3
/// vertices, when a vertex is too sharp (1 + n₀·n₁ = 1 − cos α < 0.1: α under acos 0.9 ≈ 25.8°,
/// a miter beyond about 4.5 d) or when a coordinate is not finite. Precondition: d is small
/// against the polygon (an inset past its inradius folds it over).
Polyline2 inset_convex(const Polyline2& p, double d);

/// Douglas–Peucker (D. H. Douglas, T. K. Peucker, Cartographica 10, 1973): the points of `p`
/// needed to stay within `tolerance` of it, the first and last always kept. A point is kept
/// when it lies more than `tolerance` from the chord of the span it is in (its distance to the
/// chord's line; to the chord's start when the chord is shorter than 1e-12). Fewer than three
/// points are returned as they are.
Polyline2 simplify(const Polyline2& p, double tolerance);

}  // namespace rotviz
