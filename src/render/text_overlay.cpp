#include "render/text_overlay.hpp"

#include <imgui.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace rotviz {
namespace {

// The height (lines) at which the labels' places are chosen, whatever the image's size: the
// default figure's (1280x720).
constexpr double kLayoutHeight = 720.0;

ImU32 rgba(const scene::Color& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha));
}

const scene::Color kInk{0.13f, 0.13f, 0.15f, 1.0f};
const scene::Color kHalo{1.0f, 1.0f, 1.0f, 0.92f};

// A line of label markup in the label fonts: its runs, their offsets and the box they fill.
// Subscripts sit 0.22 em below the baseline, superscripts 0.38 em above it (TeX's values are
// close: sub 0.15–0.25 em, sup 0.36–0.41 em).
struct LabelText {
  struct Piece {
    ImFont* font;
    std::string text;
    Eigen::Vector2d offset;  // of the piece's top-left from the box's top-left
  };
  std::vector<Piece> pieces;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

LabelText lay_out(const std::string& markup, const FontAtlas& fonts) {
  ImFont* big = fonts.font(FontRole::label);
  ImFont* small = fonts.font(FontRole::label_script);
  const double em = big->FontSize;
  const double baseline = big->Ascent;
  const double super_top = baseline - 0.38 * em - small->Ascent;  // may be above 0
  const double top = std::min(0.0, super_top);
  LabelText out;
  double x = 0, bottom = big->FontSize;
  for (const TextRun& run : parse_markup(markup)) {
    const bool script = run.script == Script::sub || run.script == Script::super;
    ImFont* f = script ? small : big;
    const double y = !script                     ? 0.0
                     : run.script == Script::sub ? baseline + 0.22 * em - small->Ascent
                                                 : super_top;
    if (run.script == Script::prime) x += 0.12 * em;  // clear of the italic letter's top right
    const ImVec2 size = f->CalcTextSizeA(f->FontSize, FLT_MAX, 0.0f, run.text.c_str());
    out.pieces.push_back({f, run.text, Eigen::Vector2d(x, y - top)});
    x += size.x;
    bottom = std::max(bottom, y + f->FontSize);
  }
  out.size = Eigen::Vector2d(x, bottom - top);
  return out;
}

// Text with a soft white halo (eight copies around it), so it stays legible over geometry.
void halo_text(ImDrawList* list, ImFont* font, const Eigen::Vector2d& at, const std::string& text,
               ImU32 color, float alpha) {
  const float r = std::max(1.0f, std::round(font->FontSize / 16.0f));
  const ImU32 halo = rgba(kHalo, alpha);
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      if (dx == 0 && dy == 0) continue;
      list->AddText(font, font->FontSize,
                    ImVec2(static_cast<float>(at.x()) + r * static_cast<float>(dx),
                           static_cast<float>(at.y()) + r * static_cast<float>(dy)),
                    halo, text.c_str());
    }
  }
  list->AddText(font, font->FontSize,
                ImVec2(static_cast<float>(at.x()), static_cast<float>(at.y())), color,
                text.c_str());
}

Eigen::Vector2d text_size(ImFont* f, const std::string& text) {
  const ImVec2 s = f->CalcTextSizeA(f->FontSize, FLT_MAX, 0.0f, text.c_str());
  return {s.x, s.y};
}

}  // namespace

TextOverlay::TextOverlay() {
  ImGuiContext* const caller = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext(fonts_.atlas());
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini: nothing is read or written
  io.LogFilename = nullptr;
  // ImguiDraw draws each command from its VtxOffset (glDrawElementsBaseVertex), so one draw
  // list may hold more than the 65536 vertices its 16-bit indices reach: ImGui starts a new
  // command at a new offset before that. A label is 9 copies of its text (the halo), 4 vertices
  // a glyph: 200 labels of ten characters are 72000 vertices, and kMaxLabels labels of
  // kMaxLabelBytes each about 9 million; one AddText stays below 65536 (kMaxLabelBytes · 4).
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  ImGui::SetCurrentContext(caller);  // CreateContext made it current only if none was
}

TextOverlay::~TextOverlay() {
  ImGui::DestroyContext(context_);
}

void TextOverlay::prepare(const scene::Scene& scene, int height) {
  std::vector<std::string> texts{scene.title, scene.caption, scene.readout.warning};
  for (const std::string& h : scene.table.header) texts.push_back(h);
  for (const auto& row : scene.table.rows) texts.insert(texts.end(), row.begin(), row.end());
  for (const scene::Label& l : scene.labels) texts.push_back(l.text);
  for (const std::string& l : scene.readout.lines) texts.push_back(l);
  fonts_.prepare(height, texts);
}

// Monospaced lines at 1.25× the font size, padded by 0.6 of it, the warning in bold.
Eigen::Vector2d TextOverlay::panel_size(const scene::Readout& readout) const {
  ImFont* mono = fonts_.font(FontRole::mono);
  const double line = std::round(mono->FontSize * 1.25);
  const double pad = std::round(0.6 * mono->FontSize);
  double width = 0;
  for (const std::string& l : readout.lines) width = std::max(width, text_size(mono, l).x());
  if (!readout.warning.empty()) {
    width = std::max(width, text_size(fonts_.font(FontRole::mono_bold), readout.warning).x());
  }
  const std::size_t rows = readout.lines.size() + (readout.warning.empty() ? 0 : 1);
  return {width + 2 * pad, line * static_cast<double>(rows) + 2 * pad};
}

// Caption-font cells, 1.5 em apart, rows 1.4 em high, the header in bold.
TextOverlay::TableLayout TextOverlay::table_layout(const scene::Table& table) const {
  ImFont* f = fonts_.font(FontRole::caption);
  ImFont* bold = fonts_.font(FontRole::title);
  TableLayout l;
  l.row = std::round(1.4 * f->FontSize);
  l.pad = std::round(0.6 * f->FontSize);
  const double gap = std::round(1.5 * f->FontSize);
  l.columns.assign(table.header.size(), 0.0);
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    l.columns[c] = text_size(bold, table.header[c]).x() * f->FontSize / bold->FontSize;
    for (const auto& row : table.rows)
      l.columns[c] = std::max(l.columns[c], text_size(f, row[c]).x());
  }
  double width = 0;
  for (double w : l.columns) width += w;
  width += gap * static_cast<double>(l.columns.size() - 1);
  l.size = Eigen::Vector2d(width + 2 * l.pad,
                           l.row * static_cast<double>(table.rows.size() + 1) + 2 * l.pad);
  return l;
}

double TextOverlay::reserved_bottom(const scene::Scene& scene, int height, int type_height) {
  if (scene.table.header.empty()) return 0.0;
  prepare(scene, type_height);
  return table_layout(scene.table).size.y() + 0.03 * height;
}

double TextOverlay::reserved_left(const scene::Scene& scene, int height, int type_height) {
  if (scene.readout.lines.empty()) return 0.0;
  prepare(scene, type_height);
  return panel_size(scene.readout).x() + 0.03 * height;
}

FigureText TextOverlay::layout(const scene::Scene& scene, const scene::CameraView& view,
                               int type_height) {
  const int width = view.width(), height = view.height();
  FigureText out;
  const scene::Readout& readout = scene.readout;
  if (scene.labels.empty() && scene.title.empty() && scene.caption.empty() &&
      readout.lines.empty() && scene.table.header.empty()) {
    return out;
  }
  prepare(scene, type_height);
  auto piece = [&out](TextKind kind, FontRole role, ImFont* f, const Eigen::Vector2d& at,
                      const std::string& text, const scene::Color& color) -> TextPiece& {
    out.pieces.push_back({kind, role, f->FontSize, f->Ascent, at, text, color});
    return out.pieces.back();
  };
  auto faded = [](scene::Color c, float alpha) {
    c.a *= alpha;
    return c;
  };

  const double h = height;
  const double margin = 0.03 * h;
  const Box inner{{margin, margin}, {width - 2 * margin, h - 2 * margin}};
  std::vector<Box> taken;

  // --- Title and caption, centred at the top and bottom ------------------------------------
  if (!scene.title.empty()) {
    ImFont* f = fonts_.font(FontRole::title);
    const Eigen::Vector2d s = text_size(f, scene.title);
    const Eigen::Vector2d at(std::round(0.5 * (width - s.x())), std::round(margin));
    piece(TextKind::title, FontRole::title, f, at, scene.title, kInk);
    taken.push_back({at, s});
  }
  if (!scene.caption.empty()) {
    ImFont* f = fonts_.font(FontRole::caption);
    const Eigen::Vector2d s = text_size(f, scene.caption);
    const Eigen::Vector2d at(std::round(0.5 * (width - s.x())), std::round(h - margin - s.y()));
    piece(TextKind::caption, FontRole::caption, f, at, scene.caption, faded(kInk, 0.85f));
    taken.push_back({at, s});
  }
  const scene::Color panel_fill{0.97f, 0.97f, 0.98f, 0.92f};
  const scene::Color panel_edge{0.75f, 0.76f, 0.8f, 1.0f};
  const double panel_line = std::max(1.0, std::round(h / 720.0));

  // --- Readout panel, top left (below the title when they would meet) ----------------------
  if (!readout.lines.empty()) {
    ImFont* mono = fonts_.font(FontRole::mono);
    ImFont* bold = fonts_.font(FontRole::mono_bold);
    const double line = std::round(mono->FontSize * 1.25);
    const double pad = std::round(0.6 * mono->FontSize);
    Box panel{{std::round(margin), std::round(margin)}, panel_size(readout)};
    for (const Box& t : taken) {
      if (panel.overlaps(t)) panel.min.y() = std::round(t.max().y() + 0.5 * margin);
    }
    out.panels.push_back({panel, 0.5 * pad, panel_line, panel_fill, panel_edge});
    double y = panel.min.y() + pad;
    for (const std::string& l : readout.lines) {
      piece(TextKind::readout, FontRole::mono, mono, {panel.min.x() + pad, y}, l, kInk);
      y += line;
    }
    if (!readout.warning.empty()) {
      piece(TextKind::warning, FontRole::mono_bold, bold, {panel.min.x() + pad, y}, readout.warning,
            {0.78f, 0.24f, 0.0f, 1.0f});
    }
    taken.push_back(panel);
  }

  // --- Table, bottom centre (above the caption) ---------------------------------------------
  if (!scene.table.header.empty()) {
    const TableLayout l = table_layout(scene.table);
    ImFont* f = fonts_.font(FontRole::caption);
    ImFont* bold = fonts_.font(FontRole::title);
    Box box{{std::round(0.5 * (width - l.size.x())), std::round(h - margin - l.size.y())}, l.size};
    for (const Box& t : taken) {
      if (box.overlaps(t)) box.min.y() = std::round(t.min.y() - 0.5 * margin - l.size.y());
    }
    out.panels.push_back({box, 0.5 * l.pad, panel_line, panel_fill, panel_edge});
    const double gap = std::round(1.5 * f->FontSize);
    auto row_of = [&](const std::vector<std::string>& cells, double y, TextKind kind) {
      double x = box.min.x() + l.pad;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        // The header is bold at the caption's size.
        TextPiece& p =
            piece(kind, kind == TextKind::table_header ? FontRole::title : FontRole::caption,
                  kind == TextKind::table_header ? bold : f, {x, y}, cells[c], kInk);
        p.ascent *= f->FontSize / p.font_pixels;
        p.font_pixels = f->FontSize;
        x += l.columns[c] + gap;
      }
    };
    row_of(scene.table.header, box.min.y() + l.pad, TextKind::table_header);
    for (std::size_t r = 0; r < scene.table.rows.size(); ++r) {
      row_of(scene.table.rows[r], box.min.y() + l.pad + l.row * static_cast<double>(r + 1),
             TextKind::table_cell);
    }
    taken.push_back(box);
  }

  // --- Labels at their anchors ---------------------------------------------------------------
  std::vector<LabelText> texts_of;
  std::vector<LabelRequest> requests;
  std::vector<float> alphas;
  std::vector<const scene::Label*> shown;
  for (const scene::Label& l : scene.labels) {
    Eigen::Vector2d a, b;
    if (!view.project(l.anchor, a)) continue;
    Eigen::Vector2d away = Eigen::Vector2d::Zero();
    if (l.away.norm() > 0 && view.project(l.anchor + 0.1 * l.away.normalized(), b)) away = b - a;
    texts_of.push_back(lay_out(l.text, fonts_));
    requests.push_back({a, away, texts_of.back().size});
    alphas.push_back(hidden_from_viewer(l.anchor, scene, view) ? 0.35f : 1.0f);
    shown.push_back(&l);
  }
  ImFont* label_font = fonts_.font(FontRole::label);
  const double label_size = label_font->FontSize;
  // The labels' places are chosen on the image scaled to kLayoutHeight lines, with the text
  // measured in fonts of that size, and scaled back: every size gets the layout of 1280x720
  // (docs/text.md). Measured at the image's own size, the text's hinted widths are not in
  // proportion, and a label near a capsule's edge or another label took another place (axis-angle
  // at 1920x1080: three labels moved up to 242 px at 1280 scale, onto the figure).
  const double k = kLayoutHeight / h;  // from the image to the layout's pixels
  const int layout_width = std::max(1, static_cast<int>(std::lround(width * k)));
  std::vector<Box> boxes;
  if (!requests.empty()) {
    std::vector<std::string> label_texts;
    for (const scene::Label* l : shown) label_texts.push_back(l->text);
    layout_fonts_.prepare(static_cast<int>(kLayoutHeight), label_texts);
    std::vector<LabelRequest> scaled = requests;
    for (std::size_t i = 0; i < scaled.size(); ++i) {
      scaled[i].anchor *= k;
      scaled[i].away *= k;
      scaled[i].size = lay_out(shown[i]->text, layout_fonts_).size;
    }
    std::vector<Box> taken_scaled = taken;
    for (Box& b : taken_scaled) b = {b.min * k, b.size * k};
    const Box inner_scaled{inner.min * k, inner.size * k};
    const double layout_label = layout_fonts_.font(FontRole::label)->FontSize;
    boxes = place_labels(
        scaled, 0.25 * layout_label, inner_scaled, taken_scaled,
        figure_capsules(scene, view.resized(layout_width, static_cast<int>(kLayoutHeight)),
                        0.1 * layout_label, 0.08 * layout_label));
    // Back to the image: the same centre, the text's own size.
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Eigen::Vector2d centre = (boxes[i].min + 0.5 * boxes[i].size) / k;
      boxes[i] = {centre - 0.5 * requests[i].size, requests[i].size};
    }
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector2d origin = boxes[i].min.array().round();
    const scene::Color color = faded(shown[i]->color, alphas[i]);
    double baseline = origin.y() + label_font->Ascent;
    for (const LabelText::Piece& p : texts_of[i].pieces) {
      const FontRole role = p.font == label_font ? FontRole::label : FontRole::label_script;
      const Eigen::Vector2d at = (origin + p.offset).array().round();
      if (role == FontRole::label) baseline = at.y() + label_font->Ascent;
      TextPiece& t = piece(TextKind::label, role, p.font, at, p.text, color);
      t.halo = true;
      t.halo_radius = std::max(1.0f, std::round(p.font->FontSize / 16.0f));
      t.label = static_cast<int>(out.labels.size());
    }
    out.labels.push_back({shown[i]->text, {origin, boxes[i].size}, baseline, label_size, color});
  }
  return out;
}

std::vector<PixelRect> TextOverlay::draw(const scene::Scene& scene, const scene::CameraView& view,
                                         int type_height) {
  const int width = view.width(), height = view.height();
  const FigureText text = layout(scene, view, type_height);
  if (text.pieces.empty() && text.panels.empty()) return {};

  ImGuiContext* const caller = ImGui::GetCurrentContext();  // the viewer's UI, if any
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ImDrawList* list = ImGui::GetForegroundDrawList();
  std::vector<int> ends;  // where each panel's and each run's vertices end in the list
  for (const TextPanel& p : text.panels) {
    const ImVec2 a(static_cast<float>(p.box.min.x()), static_cast<float>(p.box.min.y()));
    const ImVec2 b(static_cast<float>(p.box.max().x()), static_cast<float>(p.box.max().y()));
    list->AddRectFilled(a, b, rgba(p.fill), static_cast<float>(p.corner));
    list->AddRect(a, b, rgba(p.edge), static_cast<float>(p.corner), 0,
                  static_cast<float>(p.line_width));
    ends.push_back(list->VtxBuffer.Size);
  }
  for (const TextPiece& p : text.pieces) {
    ImFont* f = fonts_.font(p.role);
    if (p.halo) {
      halo_text(list, f, p.top_left, p.text, rgba(p.color), p.color.a);
    } else {
      list->AddText(f, static_cast<float>(p.font_pixels),
                    ImVec2(static_cast<float>(p.top_left.x()), static_cast<float>(p.top_left.y())),
                    rgba(p.color), p.text.c_str());
    }
    ends.push_back(list->VtxBuffer.Size);
  }
  // Every pixel drawn lies in the hull of its triangle's vertices (y down from the top here);
  // one pixel of margin, flipped to GL's rows (0 at the bottom) and clamped to the image.
  std::vector<PixelRect> drawn;
  for (std::size_t k = 0, begin = 0; k < ends.size(); begin = static_cast<std::size_t>(ends[k++])) {
    float x0 = FLT_MAX, y0 = FLT_MAX, x1 = -FLT_MAX, y1 = -FLT_MAX;
    for (std::size_t i = begin; i < static_cast<std::size_t>(ends[k]); ++i) {
      const ImVec2& v = list->VtxBuffer[static_cast<int>(i)].pos;
      x0 = std::min(x0, v.x);
      y0 = std::min(y0, v.y);
      x1 = std::max(x1, v.x);
      y1 = std::max(y1, v.y);
    }
    if (x1 < x0) continue;
    const int left = std::clamp(static_cast<int>(std::floor(x0)) - 1, 0, width);
    const int right = std::clamp(static_cast<int>(std::ceil(x1)) + 1, 0, width);
    const int bottom = std::clamp(height - static_cast<int>(std::ceil(y1)) - 1, 0, height);
    const int top = std::clamp(height - static_cast<int>(std::floor(y0)) + 1, 0, height);
    if (right > left && top > bottom) drawn.push_back({left, bottom, right - left, top - bottom});
  }
  ImGui::Render();
  draw_.render(*ImGui::GetDrawData(), width, height);
  ImGui::SetCurrentContext(caller);
  return drawn;
}

void TextOverlay::draw_band(const std::string& text, int width, int height, int type_height) {
  if (text.empty()) return;
  fonts_.prepare(type_height, {text});
  ImGuiContext* const caller = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ImFont* f = fonts_.font(FontRole::caption);
  const Eigen::Vector2d s = text_size(f, text);
  ImGui::GetForegroundDrawList()->AddText(
      f, f->FontSize,
      ImVec2(std::round(0.5f * (static_cast<float>(width) - static_cast<float>(s.x()))),
             std::round(0.5f * (static_cast<float>(height) - static_cast<float>(s.y())))),
      rgba(kInk, 0.85f), text.c_str());
  ImGui::Render();
  draw_.render(*ImGui::GetDrawData(), width, height);
  ImGui::SetCurrentContext(caller);
}

}  // namespace rotviz
