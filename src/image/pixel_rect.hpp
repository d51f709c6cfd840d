#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace rotviz {

/// A rectangle of pixels in GL's convention (origin at the bottom left).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

/// The pixels of `a` outside `b`, as at most four disjoint rectangles (the bands below and above
/// `b`, then the parts left and right of it).
inline std::vector<PixelRect> subtract(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return {};
  const int ax1 = a.x + a.width, ay1 = a.y + a.height;
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(ax1, b.x + b.width), y1 = std::min(ay1, b.y + b.height);
  if (b.empty() || x1 <= x0 || y1 <= y0) return {a};  // no overlap
  std::vector<PixelRect> out;
  auto add = [&out](int l, int bottom, int r, int top) {
    if (r > l && top > bottom) out.push_back({l, bottom, r - l, top - bottom});
  };
  add(a.x, a.y, ax1, y0);  // below
  add(a.x, y1, ax1, ay1);  // above
  add(a.x, y0, x0, y1);    // left, beside the overlap
  add(x1, y0, ax1, y1);    // right
  return out;
}

/// The union of `rects` as disjoint rectangles: each pixel of the union in exactly one.
inline std::vector<PixelRect> disjoint_union(const std::vector<PixelRect>& rects) {
  std::vector<PixelRect> out;
  for (const PixelRect& r : rects) {
    std::vector<PixelRect> pieces = {r};
    for (const PixelRect& taken : out) {
      std::vector<PixelRect> rest;
      for (const PixelRect& p : pieces) {
        for (const PixelRect& q : subtract(p, taken)) rest.push_back(q);
      }
      pieces = std::move(rest);
    }
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

}  // namespace rotviz
