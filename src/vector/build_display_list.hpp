#pragma once
// From an evaluated scene to its display list: every primitive as 2D strokes and fills whose
// visibility is read from the renderer's own depth buffer, so the vector figure hides what the
// PNG hides.
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "vector/display_list.hpp"

namespace rotviz {

/// Screen-space sampling of curves: at most this many pixels between samples, so a change from
/// visible to hidden is placed within half of it.
inline constexpr double kCurveSamplePixels = 0.5;

/// The display list of `scene` on a page of `opaque`'s size. Curves (tubes, segments, arrow
/// shafts, rings) are sampled every kCurveSamplePixels on screen; each sample's front surface
/// point (the centre moved one radius towards the viewer) is visible where it is no farther
/// than `opaque`'s depth at its pixel plus a bias of half a radius (the tessellated surface
/// lies inside the true one); a sample whose tube lies inside a thicker opaque curve or arrow
/// head along whose centre line it runs is hidden (scene::enclosing_curves: the thicker covers
/// it, as in the PNG). Hidden samples are left out, except that a show_hidden curve
/// behind `occluders`' depth is drawn dashed and faint, as in the PNG. Spheres, arrow heads and
/// patches are filled silhouettes, painted back to front with the curves' pieces (a piece
/// behind a sphere before it, one in front of it after it); each pixel of a fill is tested
/// against `opaque`'s depth likewise (its true surface on the pixel's ray), and a fill partly
/// hidden, or partly behind a translucent sphere, is painted in copies clipped to those pixels
/// (Fill::clip). `text` is laid over the figure.
DisplayList build_display_list(const scene::Scene& scene, const DepthImage& opaque,
                               const DepthImage& occluders, FigureText text);

/// The display list of `scene` at `options`' size, with the depth and the text layout from
/// `renderer` (the PNG's).
DisplayList build_display_list(Renderer& renderer, const scene::Scene& scene,
                               const RenderOptions& options);

}  // namespace rotviz
