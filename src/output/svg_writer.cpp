#include "output/svg_writer.hpp"

#include "output/atomic_file.hpp"
#include "output/font_face.hpp"
#include "output/markup_text.hpp"
#include "output/text_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotviz {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string hex(const scene::Color& c) {
  auto byte = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

void path_data(std::string& d, const Polyline2& p, bool closed) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    d += (i == 0 ? "M" : i == 1 ? "L" : " ") + num(p[i].x()) + " " + num(p[i].y());
  }
  if (closed && !p.empty()) d += "Z";
}

std::string opacity(const char* name, float a) {
  return a >= 1.0f ? std::string() : std::string(" ") + name + "=\"" + num(a) + "\"";
}

std::string source(const DisplayItem& item) {
  return " data-primitive=\"" + std::to_string(item.primitive) + "\"" +
         (item.hidden ? " data-hidden=\"1\"" : "");
}

void stroke(std::string& out, const Stroke& s, const std::string& from) {
  std::string d;
  path_data(d, s.points, false);
  out += "<path" + from + " d=\"" + d + "\" fill=\"none\" stroke=\"" + hex(s.color) + "\"" +
         opacity("stroke-opacity", s.color.a) + " stroke-width=\"" + num(s.width) +
         "\" stroke-linejoin=\"round\"";
  if (s.dash > 0) out += " stroke-dasharray=\"" + num(s.dash) + " " + num(s.gap) + "\"";
  out += "/>\n";
}

// A gradient's definition, placed just before the path that uses it as url(#g<id>).
std::string gradient_paint(std::string& out, const Gradient& g, int id) {
  const std::string name = "g" + std::to_string(id);
  out += "<radialGradient id=\"" + name + "\" gradientUnits=\"userSpaceOnUse\" cx=\"" +
         num(g.center.x()) + "\" cy=\"" + num(g.center.y()) + "\" r=\"" + num(g.radius) +
         "\" fx=\"" + num(g.focus.x()) + "\" fy=\"" + num(g.focus.y()) + "\">";
  for (const auto& [offset, color] : g.stops) {
    out += "<stop offset=\"" + num(offset) + "\" stop-color=\"" + hex(color) + "\"" +
           opacity("stop-opacity", color.a) + "/>";
  }
  out += "</radialGradient>\n";
  return "url(#" + name + ")";
}

void fill_paths(std::string& out, const Fill& f, const std::string& from, int id) {
  std::string d;
  for (const Polyline2& c : f.contours) path_data(d, c, true);
  const std::string paint = f.gradient
                                ? "\"" + gradient_paint(out, *f.gradient, id) + "\""
                                : "\"" + hex(f.color) + "\"" + opacity("fill-opacity", f.color.a);
  out += "<path" + from + " d=\"" + d + "\" fill=" + paint + "/>\n";
  if (f.outline.empty()) return;
  std::string o;
  for (const Polyline2& c : f.outline) path_data(o, c, f.outline_closed);
  out += "<path" + from + " d=\"" + o + "\" fill=\"none\" stroke=\"" + hex(f.outline_color) + "\"" +
         opacity("stroke-opacity", f.outline_color.a) + " stroke-width=\"" + num(f.outline_width) +
         "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void fill(std::string& out, const Fill& f, const std::string& from, int id) {
  // A clipped fill: its paths in a group clipped to the union of the clip's contours.
  if (!f.clip.empty()) {
    std::string c;
    for (const Polyline2& p : f.clip) path_data(c, p, true);
    const std::string name = "c" + std::to_string(id);
    out += "<clipPath id=\"" + name + "\"><path d=\"" + c +
           "\"/></clipPath>\n<g clip-path=\"url(#" + name + ")\">\n";
  }
  fill_paths(out, f, from, id);
  if (!f.clip.empty()) out += "</g>\n";
}

}  // namespace

std::string svg_document(const DisplayList& list, double dpi) {
  FontFaces faces;
  const double to_pt = 72.0 / dpi;
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"" +
      num(list.width * to_pt) + "pt\" height=\"" + num(list.height * to_pt) +
      "pt\" viewBox=\"0 0 " + std::to_string(list.width) + " " + std::to_string(list.height) +
      "\">\n";
  out += "<g id=\"figure\">\n";
  int gradients = 0;
  for (const DisplayItem& item : list.items) {
    if (const auto* s = std::get_if<Stroke>(&item.shape)) {
      stroke(out, *s, source(item));
    } else {
      fill(out, std::get<Fill>(item.shape), source(item), gradients++);
    }
  }
  out += "</g>\n<g id=\"text\">\n";
  for (const TextPanel& p : list.text.panels) {
    out += "<rect x=\"" + num(p.box.min.x()) + "\" y=\"" + num(p.box.min.y()) + "\" width=\"" +
           num(p.box.size.x()) + "\" height=\"" + num(p.box.size.y()) + "\" rx=\"" + num(p.corner) +
           "\" fill=\"" + hex(p.fill) + "\"" + opacity("fill-opacity", p.fill.a) + " stroke=\"" +
           hex(p.edge) + "\" stroke-width=\"" + num(p.line_width) + "\"/>\n";
  }
  for (const TextPiece& t : list.text.pieces) {
    const CssFont font = css_font(t.role);
    const std::vector<std::string> lines = text_lines(t.text);  // one <text> a line
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].empty() && lines.size() > 1)
        continue;  // a lone empty run (a table's blank cell) stays an empty <text>
      out += "<text xml:space=\"preserve\" x=\"" + num(t.top_left.x()) + "\" y=\"" +
             num(t.top_left.y() + t.ascent + static_cast<double>(k) * t.font_pixels) +
             "\" font-family=\"" + font.family + ", " + font.fallbacks + "\"";
      if (std::string(font.style) != "normal")
        out += std::string(" font-style=\"") + font.style + "\"";
      if (std::string(font.weight) != "normal")
        out += std::string(" font-weight=\"") + font.weight + "\"";
      out += " font-size=\"" + num(t.font_pixels * faces.em_per_height(t.role)) + "\" fill=\"" +
             hex(t.color) + "\"" + opacity("fill-opacity", t.color.a);
      if (t.halo) {
        out += " stroke=\"#ffffff\" stroke-opacity=\"" + num(0.92 * t.color.a) +
               "\" stroke-width=\"" + num(2 * t.halo_radius) +
               "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
      }
      out += ">" + markup_escape(lines[k]) + "</text>\n";
    }
  }
  return out + "</g>\n</svg>\n";
}

void write_svg(const std::string& path, const DisplayList& list, double dpi) {
  const std::string svg = svg_document(list, dpi);
  write_atomically(path, [&](std::FILE* f) { std::fwrite(svg.data(), 1, svg.size(), f); });
}

}  // namespace rotviz
