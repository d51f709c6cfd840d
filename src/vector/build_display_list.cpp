#include "vector/build_display_list.hpp"

#include "scene/camera_view.hpp"
#include "scene/coincidence.hpp"
#include "vector/plane_geometry.hpp"
#include "vector/shading.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rotviz {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kFar = std::numeric_limits<double>::infinity();
constexpr std::size_t kSpeckleSamples = static_cast<std::size_t>(2.0 / kCurveSamplePixels);
constexpr std::size_t kEnclosureTestsPerSample = 64;
constexpr std::size_t kFarIndex = std::numeric_limits<std::size_t>::max();
// How far along a curve (in radii, and in segments) its own surface is looked for (own_surface).
constexpr double kOwnReach = 16;
// How far (in its radii) a fill's surface may lie behind the depth and still show: depth noise
// and the facets of a surface just in front of it, which lie inside their true surface.
constexpr double kFillBias = 0.02;
constexpr std::size_t kOwnSegments = 64;

// Paint-order keys (larger: painted first) of what lies behind a sphere's front surface at key
// `sphere` (painted before it) and of what lies in front of every sphere of key `front_of` or
// more that it is drawn over (painted after them): `key` itself when it already is so, else
// moved just past that key, within δ = 1e-6 (1 + |key of the sphere|), by an increasing map
// (sphere + δ e^{(key − sphere)/s}, front_of − δ e^{(front_of − key)/s}, s = 1 + |sphere|), so
// that the keys moved keep their order among themselves: an arrow's shaft in front of its head,
// both in a translucent sphere, stays in front of it (equal keys left them in the order made).
double behind(double key, double sphere) {
  if (key > sphere) return key;
  const double scale = 1 + std::abs(sphere);
  return sphere + 1e-6 * scale * std::exp((key - sphere) / scale);
}
double in_front(double key, double front_of) {
  if (key < front_of) return key;
  if (!std::isfinite(front_of)) return key;
  const double scale = 1 + std::abs(front_of);
  return front_of - 1e-6 * scale * std::exp((front_of - key) / scale);
}

// The distance of a depth image's surface at the pixel under `at`; kFar off the page.
double surface_distance(const scene::CameraView& view, const DepthImage& depth,
                        const Eigen::Vector2d& at) {
  const int x = static_cast<int>(std::floor(at.x())), y = static_cast<int>(std::floor(at.y()));
  if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) return kFar;
  return view.depth_distance(depth.at(x, y));
}

struct SphereInfo {
  Eigen::Vector3d center;
  double radius;
  double key;  // distance of the centre
  // Where it can lie on the page: about its projected centre, 1.5 times its pixel radius and 2
  // pixels (perspective moves the silhouette's centre off the projected one, by less than that).
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  double reach = std::numeric_limits<double>::infinity();
  bool near(double x, double y) const {
    return std::abs(x - at.x()) <= reach && std::abs(y - at.y()) <= reach;
  }
};

scene::Color darker(scene::Color c, double alpha_floor) {
  c.r *= 0.55f;
  c.g *= 0.55f;
  c.b *= 0.55f;
  c.a = std::max(c.a, static_cast<float>(alpha_floor));
  return c;
}

enum class Seen { solid, dashed, hidden };

struct Sample {
  Eigen::Vector2d at;
  double dist;        // of the centre point
  double front_dist;  // of the surface point nearest the viewer
  double key;         // the paint order's: front_dist − nearer, pushed back by `bias` when buried
  double nearer;      // the primitive's coincidence bias: painted as if that much nearer
  double bias;        // how far behind the surface the PNG shows it may lie and still show
  double radius_px;   // the curve's radius on screen
  bool buried;        // shown, but behind a surface that the PNG shows in front of it
  int side;           // 0, or ±1: only the side of `across` (or the opposite one) shows
  Eigen::Vector2d across;  // one radius on screen, across the curve
  Seen seen;
  int cover;        // the nearest sphere whose front surface hides this sample, or −1
  double front_of;  // the smallest key of a sphere this sample is drawn over in front of
  bool on_page;     // its centre and front project onto the page (in front of the eye)
  bool enclosed;    // inside a thicker curve (scene::enclosing_curves)
};

class Builder {
 public:
  Builder(const scene::Scene& scene, const DepthImage& opaque, const DepthImage& occluders)
      : scene_(scene), opaque_(opaque), occluders_(occluders), view_(opaque.view) {
    line_ = std::max(0.75, opaque.height / 720.0);
    for (const scene::Primitive& p : scene.primitives) {
      if (const auto* s = std::get_if<scene::Sphere>(&p)) {
        SphereInfo info{s->center, s->radius, view_.distance(s->center)};
        if (view_.project(s->center, info.at)) {
          info.reach = 1.5 * view_.pixel_radius(s->center, s->radius) + 2;
        }
        spheres_.push_back(info);
        if (s->occluder) has_occluder_ = true;
      }
    }
  }

  std::vector<DisplayItem> build() {
    std::vector<bool> beaten;
    const std::vector<double> biases = scene::coincidence_biases(scene_.primitives, &beaten);
    enclosing_ = scene::enclosing_curves(scene_.primitives);
    int spheres = 0;
    for (std::size_t i = 0; i < scene_.primitives.size(); ++i) {
      index_ = static_cast<int>(i);
      sphere_index_ = std::holds_alternative<scene::Sphere>(scene_.primitives[i]) ? spheres++ : -1;
      bias_ = biases[i];
      beaten_ = beaten[i];
      std::visit([this](const auto& x) { add(x); }, scene_.primitives[i]);
    }
    std::stable_sort(keyed_.begin(), keyed_.end(),
                     [](const Keyed& a, const Keyed& b) { return a.key > b.key; });
    merge_pieces();
    std::vector<DisplayItem> items;
    items.reserve(keyed_.size());
    for (Keyed& k : keyed_) items.push_back(std::move(k.item));
    return items;
  }

 private:
  struct Keyed {
    double key;  // distance from the eye: larger is painted first
    DisplayItem item;
    // A piece of a solid run (emit_run): the run (index into runs_) and the samples of its line
    // it spans, [first, stop); or the join disc before the piece starting at `first` (join).
    std::size_t run = kFarIndex, first = 0, stop = 0;
    bool join = false;
  };

  void emit(Shape shape, double key, bool hidden = false) {
    keyed_.push_back({key, {std::move(shape), index_, hidden}});
  }

  // Consecutive pieces of one run become one stroke where the paint order lets them: when
  // nothing painted between them meets the later piece on the page (its box and theirs, widened
  // by their strokes' half widths and a pixel, are apart; the disc that joins the two is left
  // out), at most kMergeReach items apart. Where two pieces overlap (3 pixels) the antialiased
  // edges of both covered the rim pixels twice, and the joining disc, a polygon inscribed in the
  // width, added its own edge: a notch a little darker than the rest at every joint of a straight
  // shaft at 4x. The stroke's round joins turn the corners the disc was for.
  void merge_pieces() {
    constexpr std::size_t kMergeReach = 64;
    struct Box {
      Eigen::Vector2d min, max;
      bool meets(const Box& o) const {
        return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
      }
    };
    auto box_of = [](const Shape& shape) {
      Box b{Eigen::Vector2d::Constant(kFar), Eigen::Vector2d::Constant(-kFar)};
      auto add = [&](const Polyline2& line) {
        for (const Eigen::Vector2d& p : line) {
          b.min = b.min.cwiseMin(p);
          b.max = b.max.cwiseMax(p);
        }
      };
      double grow = 1;
      if (const auto* st = std::get_if<Stroke>(&shape)) {
        add(st->points);
        grow += 0.5 * st->width;
      } else {
        const Fill& f = std::get<Fill>(shape);
        for (const Polyline2& c : f.contours) add(c);
        grow += f.outline_width;
      }
      b.min.array() -= grow;
      b.max.array() += grow;
      return b;
    };
    std::vector<Box> boxes;
    boxes.reserve(keyed_.size());
    for (const Keyed& k : keyed_) boxes.push_back(box_of(k.item.shape));
    std::vector<bool> gone(keyed_.size(), false);
    std::vector<std::size_t> last(runs_.size(), kFarIndex);  // each run's latest piece
    for (std::size_t i = 0; i < keyed_.size(); ++i) {
      Keyed& k = keyed_[i];
      if (k.run == kFarIndex || k.join) continue;
      const std::size_t at = last[k.run];
      last[k.run] = i;
      if (at == kFarIndex || i - at > kMergeReach) continue;
      Keyed& prev = keyed_[at];
      if (gone[at] || !(prev.stop > k.first && prev.first < k.first)) continue;
      std::size_t disc = kFarIndex;
      bool apart = true;
      for (std::size_t m = at + 1; m < i && apart; ++m) {
        if (gone[m]) continue;
        if (keyed_[m].join && keyed_[m].run == k.run && keyed_[m].first == k.first) {
          disc = m;
        } else {
          apart = !boxes[m].meets(boxes[i]);
        }
      }
      if (!apart) continue;
      const Polyline2& line = runs_[k.run];
      std::get<Stroke>(prev.item.shape).points =
          simplify(Polyline2(line.begin() + static_cast<std::ptrdiff_t>(prev.first),
                             line.begin() + static_cast<std::ptrdiff_t>(k.stop)),
                   0.1);
      prev.stop = k.stop;
      boxes[at] = box_of(prev.item.shape);
      gone[i] = true;
      last[k.run] = at;
      if (disc != kFarIndex) gone[disc] = true;
      // A disc painted before both (its key the farther's) lies under the stroke, one painted
      // just after it over it: left out too, the latter when nothing between them meets it.
      for (std::size_t m = at; m-- > 0 && at - m <= kMergeReach;) {
        if (keyed_[m].join && keyed_[m].run == k.run && keyed_[m].first == k.first) {
          gone[m] = true;
          break;
        }
      }
      for (std::size_t m = i + 1; m < keyed_.size() && m - i <= kMergeReach; ++m) {
        if (keyed_[m].join && keyed_[m].run == k.run && keyed_[m].first == k.first) {
          gone[m] = true;
          break;
        }
        if (!gone[m] && boxes[m].meets(boxes[i])) break;
      }
    }
    std::vector<Keyed> kept;
    kept.reserve(keyed_.size());
    for (std::size_t i = 0; i < keyed_.size(); ++i) {
      if (!gone[i]) kept.push_back(std::move(keyed_[i]));
    }
    keyed_ = std::move(kept);
  }

  // How far `front` lies behind the surface the PNG shows at its pixel (negative: in front of
  // it; kFar: off the page or behind the eye).
  double behind_surface(const Eigen::Vector3d& front) const {
    Eigen::Vector2d at;
    if (!view_.project(front, at)) return kFar;
    return view_.distance(front) - surface_distance(view_, opaque_, at);
  }
  // Whether a point whose nearest surface is `front` (moved towards the viewer by `bias`) shows.
  bool visible(const Eigen::Vector3d& front, double bias) const {
    return behind_surface(front) <= bias;
  }
  // Which sides of a tube of `radius` about `c` show, when its middle does not (a tube beside
  // another from the same point): the surface points 0.7 r to either side of the centre line
  // on screen (along `side`, unit), √(1 − 0.7²) r ≈ 0.71 r towards the viewer (over sin α, as
  // the middle's front), against the depth with the same bias. 0: neither, ±1: the side of
  // ±`side` alone, 2: both.
  int showing_sides(const Eigen::Vector3d& c, const Eigen::Vector3d& side, double sin_alpha,
                    const Eigen::Vector3d& to_viewer, double radius, double bias) const {
    if (sin_alpha < 0.05) return 0;  // end-on: the middle's test stands
    // Capped as the middle's front is (4 r), where a curved tube turns along the view ray.
    const Eigen::Vector3d towards = 0.71 * radius / std::max(sin_alpha, 0.25) * to_viewer;
    const bool plus = visible(c + 0.7 * radius * side + towards, bias);
    const bool minus = visible(c - 0.7 * radius * side + towards, bias);
    return plus && minus ? 2 : plus ? 1 : minus ? -1 : 0;
  }

  // Whether the tube of `radius` about `c` lies inside one of the current primitive's enclosing
  // curves (scene/coincidence.hpp): its centre within R − r of that curve's centre line, where
  // the PNG's thicker facets (at least 0.866 R from their axis) cover it, or inside an arrow's
  // head: at the fraction u ∈ [0, 1] of the way from its base to its apex, within
  // (1 − u) R_head − r of its axis. `hint` is the (curve, segment) that enclosed the last
  // sample, tried first: along a shared line the next sample lies in the same segment or the
  // next. Bounded by the budget of segment tests (64 per sample plus 2^20 a figure); past it the
  // depth alone decides, as for any curve.
  bool enclosed(const Eigen::Vector3d& c, double radius,
                std::pair<std::size_t, std::size_t>& hint) {
    const std::vector<scene::Enclosure>& around = enclosing_[static_cast<std::size_t>(index_)];
    if (around.empty()) return false;
    enclosure_budget_ += kEnclosureTestsPerSample;
    auto inside = [&](std::size_t e, std::size_t k) {
      const std::vector<Eigen::Vector3d>& line = around[e].line;
      const double room = around[e].radius - radius;
      if (k == 0 || k >= line.size() || room < 0 || enclosure_budget_ == 0) return false;
      --enclosure_budget_;
      const Eigen::Vector3d d = line[k] - line[k - 1];
      const double len2 = d.squaredNorm();
      const double u = len2 > 0 ? std::clamp((c - line[k - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
      return (line[k - 1] + u * d - c).squaredNorm() <= room * room;
    };
    if (hint.first < around.size()) {
      for (const std::size_t k : {hint.second, hint.second + 1, hint.second - 1}) {
        if (inside(hint.first, k)) {
          hint.second = k;
          return true;
        }
      }
    }
    for (std::size_t e = 0; e < around.size(); ++e) {
      const scene::Enclosure& head = around[e];
      if (head.head_radius > 0 && head.line.size() == 2) {
        const Eigen::Vector3d axis = head.head_apex - head.line[1];
        const double len2 = axis.squaredNorm();
        const double u = len2 > 0 ? (c - head.line[1]).dot(axis) / len2 : -1.0;
        const double room = (1 - u) * head.head_radius - radius;
        if (u >= 0 && u <= 1 && room >= 0 &&
            (head.line[1] + u * axis - c).squaredNorm() <= room * room) {
          return true;
        }
      }
      for (std::size_t k = 1; k < around[e].line.size(); ++k) {
        if (inside(e, k)) {
          hint = {e, k};
          return true;
        }
      }
    }
    return false;
  }

  // Whether the surface that the depth shows on the ray from `c` (on the segment ending at
  // points[segment]) towards the viewer, at distance `surface`, is the curve's own: that point
  // lies within 1.05 r (facets lie inside the true surface; 5% and 1e-5 of the distance for
  // depth noise) of the centre line within kOwnReach r of arc length of c, at most kOwnSegments
  // segments either way. Where a curved tube turns along the view ray (a ring seen nearly
  // edge-on, at its U-turn), the ray from its centre leaves the tube only after about
  // √(2 ρ r) (ρ the radius of curvature; 8 r for a ring of 32 r), far beyond the 4 r that
  // `front` is capped at, so the depth there is the tube's own surface in front of `front`, and
  // without this test the turn was hidden in splinters. Another surface within r of the centre
  // line is where it meets this tube, so the test adds only the tube's own pixels.
  bool own_surface(const std::vector<Eigen::Vector3d>& points, std::size_t segment,
                   const Eigen::Vector3d& c, const Eigen::Vector3d& to_viewer, double radius,
                   double surface) const {
    if (!std::isfinite(surface)) return false;
    const double d0 = view_.distance(c);
    const double rate = d0 - view_.distance(c + to_viewer);  // distance lost per unit along it
    if (!(rate > 1e-12)) return false;
    const Eigen::Vector3d end = c + std::max(0.0, (d0 - surface) / rate) * to_viewer;
    // The depth is that of the pixel's centre, up to 0.71 px from c's ray.
    const double reach = 1.05 * radius + 1e-5 * d0 + 0.75 / view_.pixels_per_unit(d0);
    // The ray from c to that point must stay inside the tube all the way (8 steps): the surface
    // is where the ray leaves it, not another one met inside it (a sphere the tube enters).
    for (int step = 1; step <= 8; ++step) {
      if (!near_line(points, segment, c + (end - c) * (step / 8.0), radius, reach)) return false;
    }
    return true;
  }

  // Whether `p` lies within `reach` of the centre line `points` within kOwnReach `radius` of arc
  // length of the segment ending at points[segment] (at most kOwnSegments segments either way; a
  // closed curve's wrap round).
  static bool near_line(const std::vector<Eigen::Vector3d>& points, std::size_t segment,
                        const Eigen::Vector3d& p, double radius, double reach) {
    auto near = [&](std::size_t k) {
      const Eigen::Vector3d a = points[k - 1], d = points[k] - a;
      const double len2 = d.squaredNorm();
      const double u = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      return (a + u * d - p).squaredNorm() <= reach * reach;
    };
    // Segments 1 to n, n = points.size() − 1; a closed curve's (a ring's) wrap round.
    const std::size_t n = points.size() - 1;
    const bool closed = (points.front() - points.back()).norm() <= 1e-9 * (1 + points[0].norm());
    const double arc = kOwnReach * radius;
    double back = 0, ahead = 0;
    for (std::size_t j = 0; j < kOwnSegments && j < n && (back <= arc || ahead <= arc); ++j) {
      const bool in_back = closed || segment > j, in_ahead = closed || segment + j <= n;
      if (back <= arc && in_back) {
        const std::size_t k = (segment + n - 1 - j % n) % n + 1;
        if (near(k)) return true;
        back += (points[k] - points[k - 1]).norm();
      }
      if (ahead <= arc && in_ahead) {
        const std::size_t k = (segment - 1 + j) % n + 1;
        if (j > 0 && near(k)) return true;
        ahead += (points[k] - points[k - 1]).norm();
      }
      if (!in_back && !in_ahead) break;
    }
    return false;
  }

  // --- Curves ---------------------------------------------------------------------------------
  void add_curve(const std::vector<Eigen::Vector3d>& points, double radius,
                 const scene::Color& color, bool show_hidden) {
    const bool dashes = show_hidden && has_occluder_ && color.a >= 1.0f;
    std::vector<Sample> samples;
    std::pair<std::size_t, std::size_t> hint{kFarIndex, 0};
    std::size_t segment = 1;  // the sample lies on the segment ending at points[segment]
    auto sample = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& tangent) {
      Sample s;
      // The tube's surface on the ray from the centre to the viewer: a cylinder whose axis makes
      // the angle α with the ray is met r / sin α before its axis (capped at 4 r, near end-on).
      const Eigen::Vector3d to_viewer = view_.towards_viewer(c);
      const double sin_alpha = tangent.cross(to_viewer).norm();
      const Eigen::Vector3d front = c + radius / std::max(sin_alpha, 0.25) * to_viewer;
      s.dist = view_.distance(c);
      s.radius_px = radius * view_.pixels_per_unit(s.dist);
      s.buried = false;
      s.bias = 0;
      s.side = 0;
      s.across = Eigen::Vector2d::Zero();
      s.front_dist = view_.distance(front);
      s.nearer = bias_;
      s.key = s.front_dist - s.nearer;
      s.cover = -1;
      s.front_of = kFar;
      Eigen::Vector2d front_at;
      s.on_page = view_.project(c, s.at) && view_.project(front, front_at);
      s.enclosed = s.on_page && enclosed(c, radius, hint);
      if (!s.on_page || s.enclosed) {
        s.seen = Seen::hidden;
        samples.push_back(s);
        return;
      }
      const double front_dist = s.front_dist;
      // The bias allows for an opaque tube's own facets, which lie inside its true surface; a
      // translucent one is not in the opaque depth, so only depth noise needs allowing for
      // (the facets of what is in front lie behind its true surface, never before it).
      const double bias = (color.a >= 1.0f ? 0.5 : 0.05) * radius + 1e-5 * front_dist;
      const double surface = surface_distance(view_, opaque_, front_at);
      // Buried: shown within the bias or by a side, but more than a tenth of a radius behind the
      // surface the PNG shows there (a thinner tube inside or beside a thicker one about the
      // same line, say); painted as far back as the bias reaches, in runs of its own, so that
      // the surface in front is painted over it.
      s.buried = front_dist > surface + 0.1 * radius + 1e-5 * front_dist;
      // In front of `front`: a turn of the tube itself, or something else.
      const bool own = s.buried && color.a >= 1.0f &&
                       own_surface(points, segment, c, to_viewer, radius, surface);
      if (own) s.buried = false;
      s.bias = bias;
      s.key = front_dist - s.nearer + (s.buried ? bias : 0);
      const Eigen::Vector3d across = tangent.cross(to_viewer);
      const Eigen::Vector3d side = across.normalized();
      Eigen::Vector2d side_at;
      if (view_.project(c + radius * side, side_at)) s.across = side_at - s.at;
      const int sides = front_dist > surface + bias && !own
                            ? showing_sides(c, side, across.norm(), to_viewer, radius, bias)
                            : 2;
      // One side alone is drawn as that half of the stroke, beside what hides the middle.
      if (sides == 1 || sides == -1) s.side = sides;
      if (sides == 0) {
        s.seen = Seen::hidden;
      } else if (dashes && front_dist > surface_distance(view_, occluders_, front_at) + bias) {
        s.seen = Seen::dashed;
      } else {
        s.seen = Seen::solid;
      }
      double nearest = kFar;
      for (std::size_t k = 0; k < spheres_.size(); ++k) {
        const SphereInfo& sp = spheres_[k];
        if (view_.sphere_hides(sp.center, sp.radius, front)) {
          if (sp.key < nearest) {
            nearest = sp.key;
            s.cover = static_cast<int>(k);
          }
        } else if (front_dist < sp.key) {
          s.front_of = std::min(s.front_of, sp.key);
        }
      }
      samples.push_back(s);
    };
    // Every segment cut so that its screen image has pieces of at most kCurveSamplePixels.
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i == 0) continue;
      const Eigen::Vector3d& a = points[i - 1];
      const Eigen::Vector3d& b = points[i];
      if ((b - a).norm() < 1e-12 * (1 + b.norm())) continue;  // a repeated point
      const Eigen::Vector3d tangent = (b - a).normalized();
      segment = i;
      if (i == 1) sample(a, tangent);
      Eigen::Vector2d pa, pb;
      int n = 1;
      if (view_.project(a, pa) && view_.project(b, pb)) {
        n = static_cast<int>(std::ceil((pb - pa).norm() / kCurveSamplePixels));
        n = std::clamp(n, 1, 1 << 14);
      }
      for (int k = 1; k <= n; ++k) sample(a + (b - a) * (static_cast<double>(k) / n), tangent);
    }
    emit_runs(samples, color);
    // A closed curve (a ring) starts and ends at one point: its two butt ends are joined there.
    if (samples.size() > 1 &&
        (points.front() - points.back()).norm() <= 1e-9 * (1 + points[0].norm()) &&
        whole(samples.front(), color) && whole(samples.back(), color)) {
      join(samples.front().at, samples.front().radius_px,
           std::max(sample_key(samples.front()), sample_key(samples.back())), color);
    }
  }

  static bool alike(const Sample& a, const Sample& b) {
    return a.seen == b.seen && a.cover == b.cover && a.buried == b.buried && a.side == b.side;
  }

  // Where a curve lies on a sphere's surface (a grid on its occluder), whether the sphere is in
  // front of it or it is dashed can flip from sample to sample along the limb, and whether it is
  // buried with the depth's noise. A run of shown samples shorter than kSpeckleSamples between
  // two runs alike takes their sphere, dashes and burial (a difference of a tint, or of paint
  // order, over at most two pixels); hidden runs are kept as they are.
  static void despeckle(std::vector<Sample>& s) {
    std::size_t start = 0;
    for (std::size_t i = 1; i <= s.size(); ++i) {
      if (i < s.size() && alike(s[i], s[start])) continue;
      const bool shown = s[start].seen != Seen::hidden;
      if (shown && start > 0 && i < s.size() && i - start < kSpeckleSamples &&
          alike(s[start - 1], s[i]) && s[i].seen != Seen::hidden) {
        for (std::size_t k = start; k < i; ++k) {
          s[k].seen = s[i].seen;
          s[k].cover = s[i].cover;
          s[k].buried = s[i].buried;
          s[k].side = s[i].side;
          s[k].key = s[k].front_dist - s[k].nearer + (s[k].buried ? s[k].bias : 0);
        }
      }
      start = i;
    }
  }

  // Runs of samples seen alike and behind the same sphere; each run ends half-way to the next
  // sample, so that runs meet without a gap. A run of one side's half strokes along the middle
  // of that half.
  void emit_runs(std::vector<Sample>& s, const scene::Color& color) {
    despeckle(s);
    // A coincident curve's runs end also where the spheres it lies in front of change, so that
    // its pieces' keys (emit_run: a winner's nearest, a loser's farthest) are not pulled in front
    // of a sphere over more than the stretch that lies in front of it.
    const bool coincident = bias_ != 0 || beaten_;
    std::size_t start = 0;
    for (std::size_t i = 1; i <= s.size(); ++i) {
      if (i < s.size() && alike(s[i], s[start]) &&
          !(coincident && s[i].front_of != s[start].front_of)) {
        continue;
      }
      if (s[start].seen != Seen::hidden) {
        const double shift = 0.5 * s[start].side;
        auto at = [&](std::size_t k) -> Eigen::Vector2d { return s[k].at + shift * s[k].across; };
        Polyline2 line;
        if (start > 0) line.push_back(0.5 * (at(start - 1) + at(start)));
        for (std::size_t k = start; k < i; ++k) line.push_back(at(k));
        if (i < s.size()) line.push_back(0.5 * (at(i - 1) + at(i)));
        emit_run(s, start, i, line, color);
        if (whole(s[start], color)) {
          if (start > 0 && s[start - 1].seen == Seen::hidden) extend(s, start, -1, color);
          if (i < s.size() && s[i].seen == Seen::hidden) extend(s, i - 1, +1, color);
          // Where two runs of whole strokes meet, their butt ends are joined by a disc.
          if (i < s.size() && whole(s[i], color)) {
            join(0.5 * (s[i - 1].at + s[i].at), 0.5 * (s[i - 1].radius_px + s[i].radius_px),
                 std::max(sample_key(s[i - 1]), sample_key(s[i])), color);
          }
        }
      }
      start = i;
    }
  }

  // Whether a sample is drawn as a whole opaque solid stroke (not dashed, not one side's half).
  static bool whole(const Sample& s, const scene::Color& color) {
    return s.seen == Seen::solid && s.side == 0 && color.a >= 1.0f;
  }

  // One sample's paint-order key with emit_run's clamps: behind the sphere that covers it, in
  // front of those it is drawn over.
  double sample_key(const Sample& s) const {
    if (s.cover >= 0) return behind(s.key, spheres_[s.cover].key);
    return in_front(s.key, s.front_of);
  }

  // The round join of two butt ends (pieces or runs of a whole stroke) at `at`: a disc of the
  // stroke's radius, painted as far back as the farther of the two (`key`), so that a turn
  // sharper than the 3-pixel overlap leaves no wedge on its outer side (a ring seen edge-on).
  void join(const Eigen::Vector2d& at, double radius, double key, const scene::Color& color) {
    if (!(radius > 0)) return;
    const int n = std::clamp(static_cast<int>(std::ceil(kTwoPi * radius / 2.0)), 12, 64);
    Fill f;
    f.contours.emplace_back();
    for (int k = 0; k < n; ++k) {
      const double phi = kTwoPi * k / n;
      f.contours.back().push_back(at + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    }
    f.color = color;
    f.outline_width = 0;
    emit(f, key);
  }

  // A whole run that ends where the curve passes behind something other than a sphere or a
  // thicker curve enclosing it (an axle across a ring, say) continues one radius on screen into
  // the hidden stretch from its sample `from`, in direction `step`, as a piece of its own
  // painted at the hidden samples' depth
  // (behind what hides them): its butt end then lies under that surface, and the tube's edges
  // beside it, which the PNG shows, are filled instead of left as white wedges.
  void extend(const std::vector<Sample>& s, std::size_t from, int step, const scene::Color& color) {
    Polyline2 line{s[from].at};
    double key = sample_key(s[from]), length = 0;
    const double reach = s[from].radius_px;
    for (std::size_t k = from + step; k < s.size() && length < reach; k += step) {
      if (s[k].seen != Seen::hidden || s[k].cover >= 0 || !s[k].on_page || s[k].enclosed) break;
      length += (s[k].at - line.back()).norm();
      line.push_back(s[k].at);
      key = std::max(key, s[k].key);
    }
    if (line.size() < 2) return;
    emit(Stroke{simplify(line, 0.1), 2 * s[from].radius_px, color}, key);
  }

  // One run: the dashed line whole; a solid one in pieces of about 40 pixels (overlapping by 3
  // pixels when opaque, so their butt ends leave no seam), each painted at its own depth.
  void emit_run(const std::vector<Sample>& s, std::size_t first, std::size_t end,
                const Polyline2& line, const scene::Color& color) {
    const int cover = s[first].cover;
    // A piece's key: the mean of its samples'; along a coincident stretch the winner's nearest
    // and the loser's farthest, so that the winner's piece is painted after every piece of the
    // loser's it overlaps, wherever each curve was cut (along a steep stretch the mean of ~40 px
    // changes by more than the bias: sphere-atlas's shared meridian). A primitive that both wins
    // and loses (the middle of three) keeps the mean.
    const bool wins = bias_ > 0 && !beaten_, loses = beaten_ && !(bias_ > 0);
    auto key_of = [&](std::size_t a, std::size_t b) {
      double sum = 0, front_of = kFar, nearest = kFar, farthest = -kFar;
      for (std::size_t k = a; k < b; ++k) {
        sum += s[k].key;
        nearest = std::min(nearest, s[k].key);
        farthest = std::max(farthest, s[k].key);
        front_of = std::min(front_of, s[k].front_of);
      }
      double key = wins ? nearest : loses ? farthest : sum / static_cast<double>(b - a);
      if (cover >= 0) return behind(key, spheres_[cover].key);
      return in_front(key, front_of);
    };
    double radius = 0;
    for (std::size_t k = first; k < end; ++k) radius += s[k].radius_px;
    radius /= static_cast<double>(end - first);
    if (s[first].side != 0) radius *= 0.5;  // one side's half
    if (s[first].seen == Seen::dashed) {
      // As the PNG's dashes: 8 radii on, 6 off, 0.8 of the width, alpha 0.45.
      scene::Color faint = color;
      faint.a = 0.45f;
      emit(Stroke{simplify(line, 0.1), 1.6 * radius, faint, 8 * radius, 6 * radius},
           key_of(first, end), true);
      return;
    }
    // line[j] is sample first + j − offset (the leading midpoint, when any, is offset 1).
    const std::size_t offset = first > 0 ? 1 : 0;
    const bool opaque = color.a >= 1.0f;
    // Overlap of 3 pixels: both antialiased butt ends then lie on solid colour (less than a pixel
    // of overlap leaves a faint seam where the two partial coverages meet).
    const std::size_t kOverlap = static_cast<std::size_t>(3.0 / kCurveSamplePixels) + 1;
    const std::size_t piece =
        opaque ? static_cast<std::size_t>(40.0 / kCurveSamplePixels) : line.size();
    double last_key = kFar;
    const std::size_t run = runs_.size();
    runs_.push_back(line);
    for (std::size_t j = 0; j + 1 < line.size(); j += piece) {
      const std::size_t stop = std::min(line.size(), j + piece + (opaque ? kOverlap : 1));
      Polyline2 part(line.begin() + static_cast<std::ptrdiff_t>(j),
                     line.begin() + static_cast<std::ptrdiff_t>(stop));
      const std::size_t a = std::clamp(first + j - offset, first, end - 1);
      const std::size_t b = std::clamp(first + stop - offset, a + 1, end);
      const double key = key_of(a, b);
      emit(Stroke{simplify(part, 0.1), 2 * radius, color}, key);
      keyed_.back().run = run;
      keyed_.back().first = j;
      keyed_.back().stop = stop;
      if (j > 0 && whole(s[first], color)) {
        const std::size_t before = keyed_.size();
        join(line[j], radius, std::max(key, last_key), color);
        if (keyed_.size() > before) {
          keyed_.back().run = run;
          keyed_.back().first = j;
          keyed_.back().join = true;
        }
      }
      last_key = key;
    }
  }

  void add(const scene::Tube& t) { add_curve(t.points, t.radius, t.color, t.show_hidden); }

  void add(const scene::Segment& s) {
    if ((s.b - s.a).norm() < 1e-9) return;
    add_curve({s.a, s.b}, s.radius, s.color, false);
    // A segment is a capped cylinder: an end disc that faces the viewer shows past the stroke's
    // butt end (an ellipse on the page, the whole end of a segment seen end-on: the aircraft's
    // fuselage at gimbal lock). Each is a fill in the segment's colour, tested against the
    // depth, without an outline (it continues the stroke).
    const Eigen::Vector3d axis = (s.b - s.a).normalized();
    add_disc(s.a, -axis, s.radius, s.color);
    add_disc(s.b, axis, s.radius, s.color);
  }

  // The disc of `radius` about `center` facing along `normal` (unit), when it faces the viewer
  // (the mesh's back faces are culled): its outline 48 points of the circle, its surface the
  // ray's point in its plane within `radius` of the centre.
  void add_disc(const Eigen::Vector3d& center, const Eigen::Vector3d& normal, double radius,
                const scene::Color& color) {
    if (normal.dot(view_.towards_viewer(center)) <= 0) return;
    const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
    Fill f;
    f.contours.emplace_back();
    for (int i = 0; i < 48; ++i) {
      const double phi = kTwoPi * i / 48;
      Eigen::Vector2d at;
      if (!view_.project(center + radius * (std::cos(phi) * u + std::sin(phi) * v), at)) return;
      f.contours.back().push_back(at);
    }
    f.color = color;
    f.outline_width = 0;
    emit_fill(std::move(f), view_.distance(center) - bias_, kFillBias * radius, 0, -1,
              [&](const Eigen::Vector3d& near, const Eigen::Vector3d& far) {
                std::optional<Eigen::Vector3d> q;
                const Eigen::Vector3d d = far - near;
                const double rate = d.dot(normal);
                if (std::abs(rate) < 1e-12) return q;
                const double t = (center - near).dot(normal) / rate;
                const Eigen::Vector3d p = near + t * d;
                if (t >= 0 && (p - center).squaredNorm() <= radius * radius) q = p;
                return q;
              });
  }

  void add(const scene::Ring& r) {
    const Eigen::Vector3d n = r.normal.normalized();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<Eigen::Vector3d> circle;
    const int segments = 256;  // further cut on screen by add_curve
    for (int i = 0; i <= segments; ++i) {
      const double phi = kTwoPi * i / segments;
      circle.push_back(r.center + r.radius * (std::cos(phi) * u + std::sin(phi) * v));
    }
    add_curve(circle, r.thickness, r.color, false);
  }

  // --- Filled shapes -----------------------------------------------------------------------------
  void add(const scene::Arrow& a) {
    // The geometry of Renderer::draw(Arrow): the head scaled down for arrows under 1.5 heads.
    const double length = a.vector.norm();
    if (length < 1e-9) return;
    const Eigen::Vector3d dir = a.vector / length;
    const double head = std::min(a.head_length, length / 1.5);
    const double head_radius = a.head_radius * head / a.head_length;
    const Eigen::Vector3d base = a.origin + (length - head) * dir;
    // The shaft one radius into the head: a butt-ended stroke to the base stops at the middle of
    // the shaft's end disc, which reaches up to a radius further on screen; where the shaft is in
    // front of the head (an arrow pointing away), the head's pixels it hides are then its own
    // (the depth hides the rest inside the head).
    add_curve({a.origin, base + std::min(a.radius, head) * dir}, a.radius, a.color, false);
    // The cone's silhouette: the convex hull of its base circle and apex on screen.
    const Eigen::Vector3d apex = a.origin + a.vector;
    const Eigen::Vector3d u = dir.unitOrthogonal(), v = dir.cross(u);
    std::vector<Eigen::Vector2d> pts;
    const double bias = 0.3 * head_radius;
    Eigen::Vector2d at;
    if (!view_.project(apex, at)) return;
    pts.push_back(at);
    // The head shows where a point a little inside its rim (nearer the axis and the viewer)
    // shows within the bias. It is buried where the middle of a generator that faces the viewer
    // (a point of its true surface, which its own facets lie behind) is more than 2% of its
    // radius (depth noise) behind the surface the PNG shows: another surface is in front of it,
    // as a larger head at the same tip is. Mostly buried heads are painted further back.
    int shown = 0, facing = 0, buried = 0;
    if (visible(apex + bias * view_.towards_viewer(apex), bias)) ++shown;
    const int n = 48;
    for (int i = 0; i < n; ++i) {
      const double phi = kTwoPi * i / n;
      const Eigen::Vector3d radial = std::cos(phi) * u + std::sin(phi) * v;
      const Eigen::Vector3d q = base + head_radius * radial;
      if (!view_.project(q, at)) return;
      pts.push_back(at);
      const Eigen::Vector3d inner = 0.8 * q + 0.2 * (0.5 * (base + apex));
      if (visible(inner + bias * view_.towards_viewer(inner), bias)) ++shown;
      const Eigen::Vector3d middle = 0.5 * (q + apex);
      const Eigen::Vector3d normal = head * radial + head_radius * dir;  // of the cone there
      if (normal.dot(view_.towards_viewer(middle)) > 0) {
        ++facing;
        if (behind_surface(middle) > 0.02 * head_radius) ++buried;
      }
    }
    if (shown == 0) return;
    Fill f;
    f.contours.push_back(convex_hull(pts));
    f.color = a.color;
    f.outline.push_back(inset_convex(f.contours.front(), 0.5 * line_));
    f.outline_color = darker(a.color, a.color.a);
    f.outline_width = line_;
    // Mostly buried: painted behind what covers it, as far back as the head reaches.
    const double key =
        view_.distance(0.5 * (base + apex)) - bias_ + (2 * buried > facing ? head : 0);
    emit_fill(std::move(f), key, kFillBias * head_radius, head, -1,
              [&](const Eigen::Vector3d& near, const Eigen::Vector3d& far) {
                return cone_hit(near, far, apex, base, head_radius);
              });
  }

  void add(const scene::Sphere& s) {
    // The silhouette from the eye E at distance d from the centre: the circle of radius
    // r √(1 − r²/d²) about c + (r²/d) n, n towards E, in the plane normal to n (the tangent
    // cone's circle); orthographic: the great circle normal to the view axis.
    Eigen::Vector3d n = view_.towards_viewer(s.center);
    double rho = s.radius;
    Eigen::Vector3d c = s.center;
    if (view_.perspective()) {
      const double d = (view_.eye() - s.center).norm();
      if (d <= s.radius * (1 + 1e-9)) return;  // the eye is inside: the PNG shows nothing either
      rho = s.radius * std::sqrt(1 - s.radius * s.radius / (d * d));
      c = s.center + (s.radius * s.radius / d) * n;
    }
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    Eigen::Vector2d center_at;
    if (!view_.project(c, center_at)) return;
    const double px = rho * view_.pixels_per_unit(view_.distance(c));
    const int count = std::clamp(static_cast<int>(std::ceil(kTwoPi * px / 2.0)), 24, 360);
    Polyline2 ring;
    const double bias = 0.05 * s.radius;
    bool shows = visible(s.center + s.radius * n, bias);
    for (int i = 0; i < count; ++i) {
      const double phi = kTwoPi * i / count;
      const Eigen::Vector3d dir = std::cos(phi) * u + std::sin(phi) * v;
      Eigen::Vector2d at;
      if (!view_.project(c + rho * dir, at)) return;
      ring.push_back(at);
      if (!shows && i % 4 == 0) {
        const Eigen::Vector3d inside = s.center + s.radius * (0.9 * dir + 0.44 * n).normalized();
        shows = visible(inside, bias);
      }
    }
    if (!shows) return;
    Fill f;
    f.contours.push_back(ring);
    f.color = s.color;
    f.gradient = sphere_gradient(s.center, s.radius, s.color);
    // The outline inside the silhouette, so that the ink ends where the PNG's sphere does.
    const double inset = std::min(0.5 * line_, 0.5 * px);
    for (Eigen::Vector2d& q : ring) q = center_at + (q - center_at) * (1 - inset / px);
    f.outline.push_back(ring);
    f.outline_color = darker(s.color, 0.6);
    f.outline_width = line_;
    emit_fill(std::move(f), view_.distance(s.center), kFillBias * s.radius, 0, sphere_index_,
              [&](const Eigen::Vector3d& near, const Eigen::Vector3d& far) {
                return sphere_hit(near, far, s.center, s.radius);
              });
  }

  void add(const scene::Patch& p) {
    // The front-facing part of the band, as the union of its front-facing quads (GL culls the
    // rest), outlined along the edges where front meets back or the band ends.
    const Eigen::Vector3d pole = p.pole.normalized();
    const Eigen::Vector3d u = pole.unitOrthogonal(), v = pole.cross(u);
    const int rings = std::max(2, static_cast<int>(std::ceil((p.theta1 - p.theta0) / (M_PI / 36))));
    const int around = 96;
    auto point = [&](int k, int j) {
      const double theta = p.theta0 + (p.theta1 - p.theta0) * k / rings;
      const double phi = kTwoPi * j / around;
      return Eigen::Vector3d(p.center +
                             p.radius * (std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v) +
                                         std::cos(theta) * pole));
    };
    std::vector<char> front(static_cast<std::size_t>(rings * around), 0);
    auto is_front = [&](int k, int j) {
      if (k < 0 || k >= rings) return false;
      return front[static_cast<std::size_t>(k * around + (j + around) % around)] != 0;
    };
    Fill f;
    for (int k = 0; k < rings; ++k) {
      for (int j = 0; j < around; ++j) {
        const Eigen::Vector3d mid =
            0.25 * (point(k, j) + point(k + 1, j) + point(k, j + 1) + point(k + 1, j + 1));
        const Eigen::Vector3d normal = (mid - p.center).normalized();
        if (normal.dot(view_.towards_viewer(mid)) <= 0) continue;
        Polyline2 quad(4);
        if (!view_.project(point(k, j), quad[0]) || !view_.project(point(k + 1, j), quad[1]) ||
            !view_.project(point(k + 1, j + 1), quad[2]) ||
            !view_.project(point(k, j + 1), quad[3])) {
          continue;
        }
        // One winding for all (the union fills non-zero): make the signed area positive.
        double area = 0;
        for (int e = 0; e < 4; ++e) {
          area += quad[e].x() * quad[(e + 1) % 4].y() - quad[(e + 1) % 4].x() * quad[e].y();
        }
        if (area < 0) std::reverse(quad.begin(), quad.end());
        front[static_cast<std::size_t>(k * around + j)] = 1;
        f.contours.push_back(quad);
      }
    }
    if (f.contours.empty()) return;
    auto edge = [&](int k0, int j0, int k1, int j1) {
      Polyline2 e(2);
      if (view_.project(point(k0, j0), e[0]) && view_.project(point(k1, j1), e[1])) {
        f.outline.push_back(e);
      }
    };
    for (int k = 0; k < rings; ++k) {
      for (int j = 0; j < around; ++j) {
        if (!is_front(k, j)) continue;
        if (!is_front(k - 1, j)) edge(k, j, k, j + 1);
        if (!is_front(k + 1, j)) edge(k + 1, j, k + 1, j + 1);
        if (!is_front(k, j - 1)) edge(k, j, k + 1, j);
        if (!is_front(k, j + 1)) edge(k, j + 1, k + 1, j + 1);
      }
    }
    f.outline_closed = false;
    f.color = p.color;
    f.gradient = sphere_gradient(p.center, p.radius, p.color);
    f.outline_color = darker(p.color, 0.6);
    f.outline_width = line_;
    // The band's front: the sphere's nearer point on the ray, where it lies in [θ₀, θ₁] (its
    // back faces are culled).
    const double cos0 = std::cos(p.theta0), cos1 = std::cos(p.theta1);
    emit_fill(std::move(f), view_.distance(p.center), kFillBias * p.radius, 0, -1,
              [&](const Eigen::Vector3d& near, const Eigen::Vector3d& far) {
                std::optional<Eigen::Vector3d> q = sphere_hit(near, far, p.center, p.radius);
                if (q) {
                  const double c = (*q - p.center).dot(pole) / p.radius;
                  if (c > cos0 || c < cos1) q.reset();
                }
                return q;
              });
  }

  // --- Fills against the depth -------------------------------------------------------------------
  // The classes of a fill's pixels (emit_fill): missed by its surface, hidden by an opaque one in
  // front, or seen (kFree, or the index of the sphere whose front surface lies in front of it).
  static constexpr int kMissed = -3, kHidden = -2, kFree = -1;

  // Emits the fill `f` at paint-order key `key` as the PNG shows it. Each pixel whose centre's
  // ray meets the fill's surface (`hit(near, far)`: its front point on the ray near + t (far −
  // near), or nullopt) is tested against the opaque depth as a curve sample is: hidden where
  // that point lies more than `bias` behind the depth (an opaque surface in front of it: a larger
  // head at the same tip); else it belongs to the nearest sphere but `self` whose front surface
  // hides the point (a translucent sphere it lies in: painted before it), or else to the nearest
  // sphere met by its ray that it lies in front of (painted after it), or to none. The fill is
  // left out when no pixel is seen, emitted whole when all its pixels are seen and of one class,
  // and otherwise once for each class, clipped to the class's pixels and the hidden ones next to
  // them or on its rim (so the edge of the clip lies under what hides the rest; copies of a fill
  // meet edge to edge, never overlapping). A fill more hidden than
  // seen is painted `reach` further back: behind what hides the rest of it, which then covers
  // the pixels it shows within the bias (a smaller head at a larger one's tip). The pixels tested
  // are bounded by a budget (2^26 a figure, each pixel counting once plus once per sphere whose
  // reach on the page meets the fill's box); past it
  // the fill is emitted whole, at `key`, as before the test.
  template <class Hit>
  void emit_fill(Fill f, double key, double bias, double reach, int self, const Hit& hit) {
    double x0 = kFar, y0 = kFar, x1 = -kFar, y1 = -kFar;
    for (const Polyline2& c : f.contours) {
      for (const Eigen::Vector2d& p : c) {
        x0 = std::min(x0, p.x());
        y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x());
        y1 = std::max(y1, p.y());
      }
    }
    const int px0 = std::max(0, static_cast<int>(std::floor(x0)) - 1);
    const int py0 = std::max(0, static_cast<int>(std::floor(y0)) - 1);
    const int px1 = std::min(opaque_.width, static_cast<int>(std::ceil(x1)) + 1);
    const int py1 = std::min(opaque_.height, static_cast<int>(std::ceil(y1)) + 1);
    if (px0 >= px1 || py0 >= py1) return;  // off the page
    const int w = px1 - px0, h = py1 - py0;
    // The spheres that can meet a ray of the box (SphereInfo::near).
    std::vector<std::size_t> nearby;
    for (std::size_t k = 0; k < spheres_.size(); ++k) {
      const SphereInfo& sp = spheres_[k];
      if (static_cast<int>(k) != self && sp.at.x() + sp.reach >= px0 &&
          sp.at.x() - sp.reach <= px1 && sp.at.y() + sp.reach >= py0 &&
          sp.at.y() - sp.reach <= py1) {
        nearby.push_back(k);
      }
    }
    const std::size_t cost = static_cast<std::size_t>(w) * h * (1 + nearby.size());
    if (cost > fill_budget_) {
      emit(std::move(f), key);
      return;
    }
    fill_budget_ -= cost;
    std::vector<int> cls(static_cast<std::size_t>(w) * h, kMissed);
    // kHidden, kFree, behind sphere k (k + 1), in front of sphere k (k + 1 + spheres).
    const int n = static_cast<int>(spheres_.size());
    std::vector<std::size_t> count(2 * spheres_.size() + 2, 0);
    for (int y = py0; y < py1; ++y) {
      for (int x = px0; x < px1; ++x) {
        Eigen::Vector3d near, far;
        view_.ray({x + 0.5, y + 0.5}, near, far);
        const std::optional<Eigen::Vector3d> p = hit(near, far);
        if (!p) continue;
        int c = kFree, ahead = -1;
        const double dist = view_.distance(*p);
        if (dist - bias_ > view_.depth_distance(opaque_.at(x, y)) + bias + 1e-5 * dist) {
          c = kHidden;
        } else {
          double nearest = kFar, ahead_key = kFar;
          for (const std::size_t k : nearby) {
            const SphereInfo& sp = spheres_[k];
            if (!sp.near(x + 0.5, y + 0.5)) continue;
            if (view_.sphere_hides(sp.center, sp.radius, *p)) {
              if (sp.key < nearest) {
                nearest = sp.key;
                c = static_cast<int>(k);
              }
            } else if (sp.key < ahead_key && ray_meets(near, far, sp)) {
              ahead_key = sp.key;
              ahead = static_cast<int>(k);
            }
          }
          if (c == kFree && ahead >= 0) c = n + ahead;
        }
        cls[static_cast<std::size_t>(y - py0) * w + (x - px0)] = c;
        ++count[static_cast<std::size_t>(c - kHidden)];
      }
    }
    std::size_t seen = 0, classes = 0;
    for (std::size_t k = 1; k < count.size(); ++k) {
      seen += count[k];
      if (count[k] > 0) ++classes;
    }
    if (seen == 0) return;
    if (count[0] > seen) key += reach;
    for (std::size_t k = 1; k < count.size(); ++k) {
      if (count[k] == 0) continue;
      const int c = static_cast<int>(k) + kHidden;
      const double at = c < 0   ? key
                        : c < n ? behind(key, spheres_[c].key)
                                : in_front(key, spheres_[c - n].key);
      Fill part = f;
      if (count[0] > 0 || classes > 1) part.clip = clip_of(cls, w, h, px0, py0, c);
      emit(std::move(part), at);
    }
  }

  // Whether the ray near + t (far − near) meets the sphere `s`.
  static bool ray_meets(const Eigen::Vector3d& near, const Eigen::Vector3d& far,
                        const SphereInfo& s) {
    const Eigen::Vector3d d = (far - near).normalized();
    const Eigen::Vector3d m = near - s.center;
    const double b = m.dot(d);
    return b * b - (m.squaredNorm() - s.radius * s.radius) > 0;
  }

  // The pixels of class `c` in `cls` (w × h, its corner at pixel (x0, y0)) and the hidden or
  // missed ones among their 8 neighbours (the fill's own antialiased rim), as contours of one
  // winding: each row's runs, a run repeated in the rows below it
  // merged into one rectangle. When the pixels of the bounding box not in it make fewer runs,
  // the box is given with those runs wound the other way instead (non-zero: they cut holes).
  static std::vector<Polyline2> clip_of(const std::vector<int>& cls, int w, int h, int x0, int y0,
                                        int c) {
    std::vector<char> in(static_cast<std::size_t>(w) * h, 0);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (cls[static_cast<std::size_t>(y) * w + x] != c) continue;
        for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1); ++v) {
          for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1); ++u) {
            const int other = cls[static_cast<std::size_t>(v) * w + u];
            if (other == c || other < kFree) in[static_cast<std::size_t>(v) * w + u] = 1;
          }
        }
      }
    }
    auto runs = [&](char value) {
      struct Run {
        int x0, x1, y0, y1;
      };
      std::vector<Run> done, open;
      for (int y = 0; y <= h; ++y) {
        std::vector<Run> row;
        for (int x = 0; y < h && x < w;) {
          if (in[static_cast<std::size_t>(y) * w + x] != value) {
            ++x;
            continue;
          }
          const int start = x;
          while (x < w && in[static_cast<std::size_t>(y) * w + x] == value) ++x;
          row.push_back({start, x, y, y + 1});
        }
        std::vector<Run> next;
        for (Run& r : row) {
          auto same = std::find_if(open.begin(), open.end(),
                                   [&](const Run& o) { return o.x0 == r.x0 && o.x1 == r.x1; });
          if (same != open.end()) {
            r.y0 = same->y0;
            open.erase(same);
          }
          next.push_back(r);
        }
        done.insert(done.end(), open.begin(), open.end());
        open = std::move(next);
      }
      return done;
    };
    const auto inside = runs(1), outside = runs(0);
    auto rect = [&](int a, int b, int top, int bottom, bool reversed) {
      Polyline2 r{
          {x0 + a, y0 + top}, {x0 + b, y0 + top}, {x0 + b, y0 + bottom}, {x0 + a, y0 + bottom}};
      if (reversed) std::reverse(r.begin(), r.end());
      return r;
    };
    std::vector<Polyline2> clip;
    if (inside.size() <= outside.size() + 1) {
      for (const auto& r : inside) clip.push_back(rect(r.x0, r.x1, r.y0, r.y1, false));
    } else {
      clip.push_back(rect(0, w, 0, h, false));
      for (const auto& r : outside) clip.push_back(rect(r.x0, r.x1, r.y0, r.y1, true));
    }
    return clip;
  }

  // The nearest point where the ray near + t (far − near), t ≥ 0, meets the sphere (`c`, `r`).
  static std::optional<Eigen::Vector3d> sphere_hit(const Eigen::Vector3d& near,
                                                   const Eigen::Vector3d& far,
                                                   const Eigen::Vector3d& c, double r) {
    const Eigen::Vector3d d = (far - near).normalized();
    const Eigen::Vector3d m = near - c;
    const double b = m.dot(d), disc = b * b - (m.squaredNorm() - r * r);
    if (!(disc > 0)) return std::nullopt;
    const double t = -b - std::sqrt(disc);
    if (t < 0) return std::nullopt;
    return Eigen::Vector3d(near + t * d);
  }

  // The nearest point where the ray near + t (far − near), t ≥ 0, meets the solid cone from
  // `apex` to the disc of `radius` about `base`: its side, the points v = P − apex with
  // s = v·w ∈ [0, h] (w the unit axis towards the base, h its length) and |v|² = (1 + k²) s²
  // (k = radius / h), a quadratic a t² + b t + c = 0 in t, or its base disc.
  static std::optional<Eigen::Vector3d> cone_hit(const Eigen::Vector3d& near,
                                                 const Eigen::Vector3d& far,
                                                 const Eigen::Vector3d& apex,
                                                 const Eigen::Vector3d& base, double radius) {
    const Eigen::Vector3d d = (far - near).normalized();
    const double h = (base - apex).norm();
    if (!(h > 0)) return std::nullopt;
    const Eigen::Vector3d w = (base - apex) / h;
    const double k2 = 1 + (radius / h) * (radius / h);
    const Eigen::Vector3d m = near - apex;
    const double dw = d.dot(w), mw = m.dot(w);
    const double a = 1 - k2 * dw * dw, b = 2 * (m.dot(d) - k2 * mw * dw),
                 c = m.squaredNorm() - k2 * mw * mw;
    double best = kFar;
    auto side = [&](double t) {
      const double s = mw + t * dw;
      if (t >= 0 && s >= 0 && s <= h) best = std::min(best, t);
    };
    if (std::abs(a) > 1e-12) {
      const double disc = b * b - 4 * a * c;
      if (disc >= 0) {
        side((-b - std::sqrt(disc)) / (2 * a));
        side((-b + std::sqrt(disc)) / (2 * a));
      }
    } else if (std::abs(b) > 1e-12) {
      side(-c / b);
    }
    if (std::abs(dw) > 1e-12) {
      const double t = (h - mw) / dw;
      if (t >= 0 && (near + t * d - base).squaredNorm() <= radius * radius)
        best = std::min(best, t);
    }
    if (best == kFar) return std::nullopt;
    return Eigen::Vector3d(near + best * d);
  }

  // The shading of the sphere (`center`, `radius`) in colour `color` as a radial gradient over
  // its silhouette, from the screen image of its highlight (the focus: the normal along the key
  // light's half vector h = normalize(l₀ + v), as mesh.frag's Blinn–Phong term) out to the rim.
  // The stop at offset t is mesh.frag's colour (vector/shading.hpp) averaged over the surface
  // points above focus + t (Q − focus) for 16 points Q around the rim: the gradient's own
  // geometry, so that the side towards the light keeps its brightness. Points are lifted from
  // the view plane along the view axis (exact in orthographic views). One radial gradient has
  // one colour all around the rim, so the side away from the light is lighter than the PNG's
  // (sphere_shading_matches_png measures it). No lights: flat colour.
  std::optional<Gradient> sphere_gradient(const Eigen::Vector3d& center, double radius,
                                          const scene::Color& color) const {
    if (scene_.lights.empty()) return std::nullopt;
    const Eigen::Vector3d n = view_.towards_viewer(center);
    const Eigen::Vector3d key =
        (view_.world_direction(scene_.lights.front().direction.normalized()) + n).normalized();
    // The view plane's axes: towards the brightest point, and across; how far out it lies.
    Eigen::Vector3d a = key - key.dot(n) * n;
    const double spread = a.norm() / std::max(key.norm(), 1e-12);
    a = spread > 1e-9 ? Eigen::Vector3d(a.normalized()) : n.unitOrthogonal();
    const Eigen::Vector3d b = n.cross(a);
    const double bright = std::min(key.dot(n) > 0 ? spread : 1.0, 0.95);  // of the radius
    auto normal_over = [&](const Eigen::Vector2d& q) {  // q in radii, in the plane (a, b)
      const double h = std::sqrt(std::max(0.0, 1 - q.squaredNorm()));
      return Eigen::Vector3d(q.x() * a + q.y() * b + h * n);
    };
    Gradient g;
    Eigen::Vector2d side;
    if (!view_.project(center, g.center) ||
        !view_.project(center + radius * normal_over({bright, 0}), g.focus) ||
        !view_.project(center + radius * b, side)) {
      return std::nullopt;
    }
    g.radius = (side - g.center).norm();
    const int kStops = 12, kAround = 16;
    for (int k = 0; k <= kStops; ++k) {
      const double t = static_cast<double>(k) / kStops;
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      for (int j = 0; j < kAround; ++j) {
        const double phi = kTwoPi * j / kAround;
        const Eigen::Vector2d focus(bright, 0), rim(std::cos(phi), std::sin(phi));
        const Eigen::Vector3d normal = normal_over(focus + t * (rim - focus)).normalized();
        const scene::Color c =
            shade(color, view_.camera_direction(normal),
                  view_.camera_point(center + radius * normal), scene_.lights, scene_.ambient);
        sum += Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      sum /= kAround;
      g.stops.push_back({t, scene::Color{static_cast<float>(sum[0]), static_cast<float>(sum[1]),
                                         static_cast<float>(sum[2]), static_cast<float>(sum[3])}});
    }
    return g;
  }

  const scene::Scene& scene_;
  const DepthImage& opaque_;
  const DepthImage& occluders_;
  scene::CameraView view_;
  std::vector<SphereInfo> spheres_;
  bool has_occluder_ = false;
  double line_ = 1;  // outline width in pixels: 1 at 720 lines
  int index_ = -1;
  /// The current primitive's coincidence bias (scene/coincidence.hpp): its paint order's keys
  /// are taken that much nearer, so that where it coincides with an earlier primitive it is
  /// painted after it (visibility is read from the depth without the bias).
  double bias_ = 0.0;
  /// Whether a primitive it coincides with wins over the current one (scene/coincidence.hpp).
  bool beaten_ = false;
  std::vector<Keyed> keyed_;
  /// For each primitive, the opaque curves that may enclose it (scene/coincidence.hpp).
  std::vector<std::vector<scene::Enclosure>> enclosing_;
  /// The lines of the solid runs cut into pieces (emit_run), for merge_pieces.
  std::vector<Polyline2> runs_;
  /// Pixel tests left for `emit_fill` (a pixel and a sphere each count one).
  std::size_t fill_budget_ = std::size_t{1} << 26;
  /// The current primitive's index among the spheres (spheres_), or −1.
  int sphere_index_ = -1;
  /// Segment tests left for `enclosed`.
  std::size_t enclosure_budget_ = std::size_t{1} << 20;
};

}  // namespace

DisplayList build_display_list(const scene::Scene& scene, const DepthImage& opaque,
                               const DepthImage& occluders, FigureText text) {
  DisplayList list;
  list.width = opaque.width;
  list.height = opaque.height;
  list.items = Builder(scene, opaque, occluders).build();
  list.text = std::move(text);
  return list;
}

DisplayList build_display_list(Renderer& renderer, const scene::Scene& scene,
                               const RenderOptions& options) {
  const DepthImage opaque = renderer.render_depth(scene, options, DepthLayer::opaque);
  const DepthImage occluders = renderer.render_depth(scene, options, DepthLayer::occluders);
  return build_display_list(scene, opaque, occluders, renderer.text_layout(scene, options));
}

}  // namespace rotviz
