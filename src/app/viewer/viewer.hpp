#pragma once
// The interactive viewer (`rotviz view`): the figure drawn by the one off-screen renderer, and
// beside it a Dear ImGui panel with a control for every scene parameter, the timeline (play,
// pause, scrub) and the Export PNG / Save scene buttons. The figure occupies the left
// width × height pixels of the window exactly as `rotviz render --size WxH` draws them; the
// panel is to its right. Dragging on the figure orbits the camera, scrolling zooms.
// The same object serves a window (SDL2) and headless scripts: it consumes one UiInput a frame.
#include "app/commands/scene_arguments.hpp"
#include "figure/figure.hpp"
#include "figure/frame_range.hpp"
#include "image/image.hpp"
#include "render/context.hpp"
#include "render/font_atlas.hpp"
#include "render/renderer.hpp"
#include "render/ui_canvas.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

struct ImGuiContext;

namespace rotviz {

/// The input of one frame, as a window or a script gives it.
struct UiInput {
  Eigen::Vector2d mouse{-1.0, -1.0};        // window pixels from the top left; negative: outside
  bool buttons[3] = {false, false, false};  // left, right, middle held
  double wheel = 0.0;                       // scroll this frame, + away from the user
  bool ctrl = false;
  std::vector<std::string> keys;  // held this frame (see script_keys())
  std::string text;               // typed this frame, UTF-8
};

/// A control on screen, by its visible label: where a script's "click" lands.
struct Widget {
  std::string label;
  Eigen::Vector2d min, max;
};

struct ViewerOptions {
  Size figure{1280, 720};
  std::string export_path;  // "Export PNG" writes here
  std::string save_path;    // "Save scene" writes here
};

class Viewer {
 public:
  Viewer(LoadedScene scene, ViewerOptions options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// One frame: applies `input` to the controls and the camera, advances the timeline when
  /// playing, and draws the window into pixels(). Throws for an export or save that fails.
  void frame(const UiInput& input);

  const Image& pixels() const { return window_; }
  int width() const { return window_.width; }
  int height() const { return window_.height; }
  /// The controls drawn in the last frame, plus "3D view" for the figure.
  const std::vector<Widget>& widgets() const { return widgets_; }
  /// Swaps in a new version of the scene file (`rotviz view --watch`). A parameter the user
  /// changed here (by a control, the camera or --set) keeps its value when the new scene has a
  /// parameter of that name and type whose range admits it; every other one takes the new
  /// scene's default, so an edited default shows. So with the frame: one scrubbed or played to is
  /// kept (within the new timeline), the still figure's follows the new scene.
  /// The new figure is drawn before it returns. Throws SceneError (or so3::InputError) when the
  /// new scene cannot be evaluated, keeping the last good scene and figure.
  void reload(LoadedScene scene);
  /// Shows why the scene file was not reloaded (file, line, column, message) in the panel, in
  /// the warning colour, under the last good figure; empty clears it. reload() clears it too.
  void show_reload_error(std::string message) { reload_error_ = std::move(message); }

  /// Whether the timeline plays: every frame() shows the next frame, so a window draws on.
  bool playing() const { return playing_; }

  /// What the last action said ("exported …", an invalid value), for the status line.
  const std::string& status() const { return status_; }

 private:
  void panel();
  void parameter_control(const scene::ParameterSpec& spec);
  void orbit_camera(const UiInput& input);
  void record(const std::string& label, const Eigen::Vector2d& min, const Eigen::Vector2d& max);
  void record_last_item(const std::string& label, bool frame_only);
  void set(const std::string& name, const scene::ParameterValue& value);
  void render_figure();

  Figure figure_;  // the scene, its values and size; its frame is frame_
  ViewerOptions options_;
  Context context_;
  Renderer renderer_;
  UiCanvas canvas_;
  FontAtlas fonts_;
  ImGuiContext* ui_ = nullptr;
  Image figure_image_;
  Image window_;
  int panel_width_ = 0;
  int frame_ = 0;
  bool playing_ = false;
  bool dirty_ = true;
  std::vector<Widget> widgets_;
  std::string status_;
  std::string reload_error_;
  Eigen::Vector2d last_mouse_{-1.0, -1.0};
};

}  // namespace rotviz
