#include "app/viewer/viewer.hpp"

#include "app/viewer/ui_script.hpp"
#include "output/atomic_file.hpp"
#include "output/png.hpp"
#include "scene/color.hpp"
#include "scene/evaluate.hpp"
#include "scene/saved_scene.hpp"
#include "scene/scene_error.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdio>
#include <cstring>

namespace rotviz {
namespace {

constexpr double kDegree = M_PI / 180.0;

ImGuiKey key_of(const std::string& name) {
  static const std::pair<const char*, ImGuiKey> keys[] = {
      {"Space", ImGuiKey_Space},   {"Enter", ImGuiKey_Enter}, {"Escape", ImGuiKey_Escape},
      {"Tab", ImGuiKey_Tab},       {"Backspace", ImGuiKey_Backspace},
      {"Left", ImGuiKey_LeftArrow}, {"Right", ImGuiKey_RightArrow},
      {"Up", ImGuiKey_UpArrow},    {"Down", ImGuiKey_DownArrow}};
  for (const auto& [n, k] : keys) {
    if (name == n) return k;
  }
  return ImGuiKey_COUNT;
}

// The visible part of an ImGui label ("name##id" shows "name").
std::string visible(const std::string& label) { return label.substr(0, label.find("##")); }

// The viewer's own defaults: the readout on.
void viewer_defaults(scene::ParameterSet& params) {
  for (const scene::ParameterSpec& p : params.specs()) {
    if (p.name == "readout") params.set("readout", scene::ParameterValue(true));
  }
}

// The parameters of `next` with the values the user gave in `now` (those that differ from the
// defaults of `before`, the scene they were given in) wherever `next` has the same name and type
// and admits the value; the rest are `next`'s defaults.
scene::ParameterSet carry_over(const scene::ParameterSet& now,
                               const std::vector<scene::ParameterSpec>& before,
                               const std::vector<scene::ParameterSpec>& next) {
  scene::ParameterSet defaults(before);
  viewer_defaults(defaults);
  scene::ParameterSet result(next);
  viewer_defaults(result);
  for (const scene::ParameterSpec& spec : next) {
    const auto old = std::find_if(before.begin(), before.end(), [&](const scene::ParameterSpec& p) {
      return p.name == spec.name && p.type == spec.type;
    });
    if (old == before.end()) continue;
    const scene::ParameterValue& value = now.get(spec.name);
    if (value == defaults.get(spec.name)) continue;
    try {
      scene::check_value(spec, value);
      result.set(spec.name, value);
    } catch (const scene::SceneError&) {  // out of the new range or not a choice any more
    }
  }
  return result;
}

// The figure of `scene` at the viewer's size (`rotviz render --size WxH` of the same values).
Figure viewer_figure(LoadedScene scene, const Size& size) {
  Figure figure(std::move(scene.description), std::move(scene.params));
  figure.size = size;
  return figure;
}

}  // namespace

Viewer::Viewer(LoadedScene scene, ViewerOptions options)
    : figure_(viewer_figure(std::move(scene), options.figure)),
      options_(std::move(options)),
      renderer_(context_),
      canvas_(context_) {
  // --- Defaults of the viewer: the readout on, the still figure's frame ---------------------
  viewer_defaults(figure_.values);
  frame_ = scene::still_frame(figure_.scene, figure_.values);
  const int h = options_.figure.height;
  panel_width_ = std::max(360, static_cast<int>(std::lround(0.5 * h)));
  window_ = Image(options_.figure.width + panel_width_, h);

  // --- The UI context: no ini file, legacy key map (Dear ImGui 1.86) -------------------------
  std::vector<std::string> texts;
  for (const scene::ParameterSpec& p : figure_.scene.parameters) texts.push_back(p.name);
  fonts_.prepare(h, texts);
  ui_ = ImGui::CreateContext(fonts_.atlas());
  ImGui::SetCurrentContext(ui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.FontDefault = fonts_.font(FontRole::ui);
  for (const std::string& k : script_keys()) io.KeyMap[key_of(k)] = key_of(k);
  ImGui::StyleColorsLight();
  ImGui::GetStyle().ScaleAllSizes(static_cast<float>(h) / 720.0f);
}

Viewer::~Viewer() { ImGui::DestroyContext(ui_); }

void Viewer::record(const std::string& label, const Eigen::Vector2d& min,
                    const Eigen::Vector2d& max) {
  widgets_.push_back({visible(label), min, max});
}

// The last item's rectangle; for sliders and drags only their frame (the label beside it does
// not take a click).
void Viewer::record_last_item(const std::string& label, bool frame_only) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const double right = frame_only ? a.x + ImGui::CalcItemWidth() : b.x;
  record(label, {a.x, a.y}, {right, b.y});
}

void Viewer::set(const std::string& name, const scene::ParameterValue& value) {
  try {
    figure_.values.set(name, value);
    status_.clear();
  } catch (const scene::SceneError& e) {
    status_ = e.what();
  }
  dirty_ = true;
}

void Viewer::parameter_control(const scene::ParameterSpec& spec) {
  const std::string& name = spec.name;
  const scene::ParameterValue& value = figure_.values.get(name);
  switch (spec.type) {
    case scene::ParameterType::boolean: {
      bool b = std::get<bool>(value);
      if (ImGui::Checkbox(name.c_str(), &b)) set(name, scene::ParameterValue(b));
      record_last_item(name, false);
      break;
    }
    case scene::ParameterType::choice: {
      const std::string& current = std::get<std::string>(value);
      if (ImGui::BeginCombo(name.c_str(), current.c_str())) {
        record_last_item(name, true);
        for (const std::string& c : spec.choices) {
          if (ImGui::Selectable(c.c_str(), c == current)) set(name, scene::ParameterValue(c));
          record_last_item(c, false);
        }
        ImGui::EndCombo();
      } else {
        record_last_item(name, true);
      }
      break;
    }
    case scene::ParameterType::vec3: {
      const Eigen::Vector3d& v = std::get<Eigen::Vector3d>(value);
      float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      if (ImGui::DragFloat3(name.c_str(), f, 0.01f)) {
        set(name, scene::ParameterValue(Eigen::Vector3d(f[0], f[1], f[2])));
      }
      record_last_item(name, true);
      break;
    }
    case scene::ParameterType::integer: {
      int i = static_cast<int>(std::get<double>(value));
      const bool bounded = spec.min && spec.max && *spec.max - *spec.min <= 1000;
      const bool changed =
          bounded ? ImGui::SliderInt(name.c_str(), &i, static_cast<int>(*spec.min),
                                     static_cast<int>(*spec.max))
                  : ImGui::DragInt(name.c_str(), &i, 1.0f, spec.min ? static_cast<int>(*spec.min) : 0,
                                   spec.max ? static_cast<int>(*spec.max) : 0);
      if (changed) set(name, scene::ParameterValue(static_cast<double>(i)));
      record_last_item(name, true);
      break;
    }
    case scene::ParameterType::number:
    case scene::ParameterType::angle: {
      // Angles are shown and typed in degrees; they are stored in radians.
      const bool angle = spec.type == scene::ParameterType::angle;
      const double unit = angle ? kDegree : 1.0;
      float f = static_cast<float>(std::get<double>(value) / unit);
      const char* format = angle ? "%.1f°" : "%.3f";
      const bool changed =
          spec.min && spec.max
              ? ImGui::SliderFloat(name.c_str(), &f, static_cast<float>(*spec.min / unit),
                                   static_cast<float>(*spec.max / unit), format)
              : ImGui::DragFloat(name.c_str(), &f, 0.01f, 0.0f, 0.0f, format);
      if (changed) set(name, scene::ParameterValue(static_cast<double>(f) * unit));
      record_last_item(name, true);
      break;
    }
  }
}

void Viewer::panel() {
  const float h = static_cast<float>(window_.height);
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(options_.figure.width), 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(panel_width_), h));
  ImGui::Begin(figure_.scene.name.c_str(), nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(0.5f * static_cast<float>(panel_width_));

  // --- Timeline ------------------------------------------------------------------------------
  const int frames = scene::frame_count(figure_.scene, figure_.values);
  const char* play = playing_ ? "Pause" : "Play";
  if (ImGui::Button(play)) playing_ = !playing_;
  record_last_item(play, false);
  int f = frame_;
  if (ImGui::SliderInt("frame", &f, 0, frames - 1)) {
    frame_ = f;
    dirty_ = true;
  }
  record_last_item("frame", true);

  // --- Parameters, named as `rotviz describe` prints them ------------------------------------
  ImGui::Separator();
  for (const scene::ParameterSpec& spec : figure_.scene.parameters) parameter_control(spec);

  // --- Export and save -------------------------------------------------------------------------
  ImGui::Separator();
  if (ImGui::Button("Export PNG")) {
    render_figure();
    save_png(options_.export_path, figure_image_);
    status_ = "exported " + options_.export_path;
  }
  record_last_item("Export PNG", false);
  ImGui::SameLine();
  if (ImGui::Button("Save scene")) {
    const std::string json = scene::with_values(figure_.scene.source, figure_.values);
    write_atomically(options_.save_path,
                     [&](std::FILE* out) { std::fwrite(json.data(), 1, json.size(), out); });
    status_ = "saved " + options_.save_path;
  }
  record_last_item("Save scene", false);
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  if (!reload_error_.empty()) {
    ImGui::Separator();
    const scene::Color c = scene::ink(scene::parse_color("warning"));  // the palette's warning
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(c.r, c.g, c.b, 1.0f));
    ImGui::TextWrapped("Not reloaded: %s", reload_error_.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void Viewer::orbit_camera(const UiInput& input) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool over_figure = input.mouse.x() >= 0 && input.mouse.y() >= 0 &&
                           input.mouse.x() < options_.figure.width &&
                           input.mouse.y() < options_.figure.height;
  if (io.WantCaptureMouse || !over_figure) return;
  // Dragging turns the camera 0.5° a pixel at 720 rows (the same turn per window fraction at
  // any size); the wheel zooms by 10% a step.
  const double per_pixel = 0.5 * kDegree * 720.0 / options_.figure.height;
  if (input.buttons[0] && last_mouse_.x() >= 0) {
    const Eigen::Vector2d d = input.mouse - last_mouse_;
    if (d.squaredNorm() > 0) {
      const double az = figure_.values.number("camera.azimuth") - d.x() * per_pixel;
      const double el = std::clamp(figure_.values.number("camera.elevation") + d.y() * per_pixel,
                                   -1.55, 1.55);
      set("camera.azimuth", scene::ParameterValue(std::remainder(az, 2 * M_PI)));
      set("camera.elevation", scene::ParameterValue(el));
    }
  }
  if (input.wheel != 0) {
    const double d = std::clamp(figure_.values.number("camera.distance") * std::pow(0.9, input.wheel),
                                0.1, 1000.0);
    set("camera.distance", scene::ParameterValue(d));
  }
}

void Viewer::render_figure() {
  if (!dirty_) return;
  const int frames = scene::frame_count(figure_.scene, figure_.values);
  frame_ = std::clamp(frame_, 0, frames - 1);
  figure_.frame = frame_;
  figure_image_ = render_image(renderer_, figure_);
  dirty_ = false;
}

void Viewer::reload(LoadedScene scene) {
  Figure figure = viewer_figure(std::move(scene), options_.figure);
  figure.values = carry_over(figure_.values, figure_.scene.parameters, figure.scene.parameters);
  // The frame, like a parameter: the user's (scrubbed or played to) is kept, within the new
  // timeline; the still figure's follows the file.
  const int frames = scene::frame_count(figure.scene, figure.values);
  const bool moved = frame_ != scene::still_frame(figure_.scene, figure_.values);
  figure.frame = moved ? std::clamp(frame_, 0, frames - 1)
                       : scene::still_frame(figure.scene, figure.values);
  figure_image_ = render_image(renderer_, figure);  // may throw: the last good figure stays
  frame_ = *figure.frame;
  figure_ = std::move(figure);
  dirty_ = false;
  reload_error_.clear();
}

void Viewer::frame(const UiInput& input) {
  // --- Input -----------------------------------------------------------------------------------
  ImGui::SetCurrentContext(ui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(window_.width), static_cast<float>(window_.height));
  io.DeltaTime = 1.0f / 30.0f;
  io.MousePos = input.mouse.x() < 0 ? ImVec2(-FLT_MAX, -FLT_MAX)
                                    : ImVec2(static_cast<float>(input.mouse.x()),
                                             static_cast<float>(input.mouse.y()));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = input.buttons[b];
  io.MouseWheel = static_cast<float>(input.wheel);
  io.KeyCtrl = input.ctrl;
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (const std::string& k : input.keys) io.KeysDown[key_of(k)] = true;
  io.AddInputCharactersUTF8(input.text.c_str());

  // --- Controls ----------------------------------------------------------------------------
  ImGui::NewFrame();
  widgets_.clear();
  record("3D view", {0, 0}, {options_.figure.width, options_.figure.height});
  panel();
  orbit_camera(input);
  if (!io.WantTextInput && ImGui::IsKeyPressed(ImGuiKey_Space, false)) playing_ = !playing_;
  if (playing_) {
    frame_ = (frame_ + 1) % scene::frame_count(figure_.scene, figure_.values);
    dirty_ = true;
  }
  last_mouse_ = input.mouse;
  ImGui::Render();

  // --- Figure, then the panel beside it ------------------------------------------------------
  render_figure();
  ImGui::SetCurrentContext(ui_);
  const int fw = options_.figure.width;
  for (int y = 0; y < window_.height; ++y) {
    std::uint8_t* row = window_.rgba.data() + static_cast<std::size_t>(y) * window_.width * 4;
    std::memcpy(row, figure_image_.rgba.data() + static_cast<std::size_t>(y) * fw * 4,
                static_cast<std::size_t>(fw) * 4);
    for (int x = fw; x < window_.width; ++x) {  // under the panel: its own grey, opaque
      std::uint8_t* p = row + static_cast<std::size_t>(x) * 4;
      p[0] = p[1] = p[2] = 240;
      p[3] = 255;
    }
  }
  canvas_.draw(*ImGui::GetDrawData(), window_);
}

}  // namespace rotviz
