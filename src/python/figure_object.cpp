#include "python/figure_object.hpp"

#include "figure/figure.hpp"
#include "figure/output_format.hpp"
#include "figure/scene_files.hpp"
#include "python/parameter_table.hpp"
#include "python/scene_error_place.hpp"
#include "python/track_object.hpp"
#include "render/render_error.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <csignal>
#include <fstream>
#include <sstream>

#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace py = pybind11;

namespace rotviz::python {
namespace {

// The process's one GL context and renderer, made on first use and reused by every figure;
// figures from several Python threads take turns (`lock`), each making it current in its thread. A
// child forked from a process that had one cannot render (see renderer()); its copy is never
// destroyed (that would wait for the parent's llvmpipe threads, which do not exist in the child).
class Renderers {
 public:
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
  // Precondition: lock() held. After a job that made a context of its own current.
  void forget_current() { current_ = std::thread::id(); }
  // Precondition: lock() held. The image save() draws into and keeps for the next save: a new
  // 1280x720 image each time was 3.6 MB of pages faulted in and zeroed (docs/benchmarks.md).
  Image take_scratch() { return std::exchange(scratch_, Image{}); }
  void keep_scratch(Image image) { scratch_ = std::move(image); }
  // Precondition: lock() held.
  Renderer& renderer() {
    if (context_ && owner_ != getpid()) {
      // Measured with Mesa 22.3: a context made in a child forked after its parent rendered
      // hangs (llvmpipe's state does not survive fork, even with the parent's context destroyed
      // first), so the child is told instead. A child forked before the first render renders.
      throw RenderError(
          "this process was forked after rotviz rendered in its parent, and llvmpipe does not "
          "survive fork: start workers with multiprocessing.get_context(\"spawn\") or "
          "\"forkserver\", or fork before the first figure");
    }
    if (!context_) {
      context_ = std::make_unique<FigureContext>();
      owner_ = getpid();
    }
    // Current in this thread: another thread may have drawn last, or a sequence with a context
    // of its own (write_sequence) left none current. Only then: each make_current binds a 1×1
    // framebuffer, and Mesa 22.3's OSMesa keeps an image-sized allocation each time the next
    // render binds its own size again (3.7 MB a 1280×720 render, measured: RSS grew without
    // bound while a figure was rendered again and again).
    if (current_ != std::this_thread::get_id()) {
      context_->context.make_current();
      current_ = std::this_thread::get_id();
    }
    return context_->renderer;
  }
  // Precondition: lock() held. GL_RENDERER and GL_VERSION of the context (made if needed).
  std::pair<std::string, std::string> identity() {
    renderer();
    return {context_->context.renderer(), context_->context.version()};
  }
  // Before the interpreter ends (atexit): GL objects go while libOSMesa is still loaded.
  void close() {
    std::lock_guard<std::mutex> held(mutex_);
    if (context_ && owner_ != getpid()) (void)context_.release();
    context_.reset();
  }

 private:
  std::mutex mutex_;
  std::unique_ptr<FigureContext> context_;
  pid_t owner_ = 0;
  std::thread::id current_;  // the thread the context was last made current in; none: no thread
  Image scratch_;
};

Renderers& renderers() {
  static Renderers* one = new Renderers;  // closed at exit by close(), never destroyed
  return *one;
}

// A stop request from Python (Ctrl-C): asked between frames and inside long evaluations, with
// the GIL taken for the moment of the check.
int python_stop() {
  py::gil_scoped_acquire held;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Clear();
    return SIGINT;
  }
  return 0;
}

// A Python value as the parameter `spec` takes it, checked as `--set` checks it. A string is
// read as `--set` reads its text ("90*deg", "1,0,0").
scene::ParameterValue parameter_value(const scene::ParameterSpec& spec, const py::handle& v) {
  if (py::isinstance<py::str>(v)) return scene::parse_value(spec, v.cast<std::string>(), false);
  const std::string where = "parameter '" + spec.name + "' (" + scene::to_string(spec.type) + ")";
  switch (spec.type) {
    case scene::ParameterType::boolean:
      if (!py::isinstance<py::bool_>(v)) throw scene::SceneError(where + ": give True or False");
      return v.cast<bool>();
    case scene::ParameterType::vec3: {
      const auto x = py::cast<std::vector<double>>(v);
      if (x.size() != 3) throw scene::SceneError(where + ": give three numbers");
      return Eigen::Vector3d(x[0], x[1], x[2]);
    }
    case scene::ParameterType::choice:
      throw scene::SceneError(where + ": give one of its choices as a string");
    default:
      if (py::isinstance<py::bool_>(v) || !PyNumber_Check(v.ptr()))
        throw scene::SceneError(where + ": give a number" +
                                (spec.type == scene::ParameterType::angle ? " (radians)" : ""));
      return v.cast<double>();
  }
}

// A value as `--set` reads it back exactly (the figure's record replays its assignments):
// numbers in their shortest round-trip form, radians for angles.
std::string set_text(const scene::ParameterValue& v) {
  auto number = [](double x) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
  };
  if (const double* d = std::get_if<double>(&v)) return number(*d);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* x = std::get_if<Eigen::Vector3d>(&v))
    return number((*x)[0]) + "," + number((*x)[1]) + "," + number((*x)[2]);
  return std::get<std::string>(v);
}

// Sets the keyword arguments `parameters` on `figure`, each checked as `--set` checks it, and
// records each as the --set that replays it (replacing an earlier one of the same name).
void set_parameters(Figure& figure, const py::dict& parameters) {
  for (const auto& [key, value] : parameters) {
    const std::string name = py::str(key);
    const scene::ParameterSpec* spec = nullptr;
    std::vector<std::string> names;
    for (const scene::ParameterSpec& p : figure.scene.parameters) {
      names.push_back(p.name);
      if (p.name == name) spec = &p;
    }
    if (!spec) {
      std::string message = "unknown parameter '" + name + "' of " + figure.scene.name +
                            scene::did_you_mean(name, names) + "; its parameters:";
      for (const std::string& n : names) message += " " + n;
      throw py::type_error(message);
    }
    figure.values.set(name, parameter_value(*spec, value));
    std::vector<std::string>& assignments = figure.source.assignments;
    const std::string prefix = name + "=";
    assignments.erase(std::remove_if(assignments.begin(), assignments.end(),
                                     [&](const std::string& a) { return a.rfind(prefix, 0) == 0; }),
                      assignments.end());
    assignments.push_back(prefix + set_text(figure.values.get(name)));
  }
}

bool is_scene_file(const std::string& name) {
  std::error_code ec;
  return std::filesystem::is_regular_file(name, ec);
}

// A scene file's JSON read again for an error's place (only then); empty when it is no file or
// beyond the scene size limit (then the error was about that).
std::string scene_file_text(const std::string& name) {
  std::error_code ec;
  if (!is_scene_file(name) || std::filesystem::file_size(name, ec) > scene::kMaxSceneFileBytes ||
      ec)
    return "";
  std::ifstream in(name, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A scene error found while a figure is drawn (an expression evaluated at a frame), placed in
// its scene's text; other errors pass unchanged.
template <class Work>
auto placed_in_scene(const Figure& figure, Work&& work) {
  try {
    return work();
  } catch (const PlacedSceneError&) {
    throw;
  } catch (const scene::SceneError& e) {
    throw placed(e, figure.scene.origin, figure.scene.source, is_scene_file(figure.scene.origin));
  }
}

// The data files a figure's scene reads: a scene file's own (confined to its folder), the arrays
// of tracks= by name, and data= (a Track, or a log file's path, as --data) replacing every data
// track's log.
scene::DataFiles data_files(const py::object& scene_arg, const py::object& data,
                            const py::dict& tracks) {
  scene::DataFiles files;
  if (!py::isinstance<py::dict>(scene_arg)) {
    const std::string name = py::str(py::module_::import("os").attr("fspath")(scene_arg));
    if (is_scene_file(name)) files = confined_data_files(name);
  } else {
    files.refusal =
        "a scene given as a dict has no folder to read a data file from: give the "
        "rotations as an array (tracks=) or the scene as a file";
  }
  for (const auto& [key, value] : tracks) {
    if (!py::isinstance<Track>(value))
      throw py::type_error("tracks['" + py::str(key).cast<std::string>() +
                           "']: give a rotviz.Track (rotviz.track(times, rotations))");
    files.arrays[py::str(key)] = value.cast<const Track&>().log;
  }
  if (py::isinstance<Track>(data)) {
    files.given_log = data.cast<const Track&>().log;
  } else if (!data.is_none()) {
    files.given = py::str(py::module_::import("os").attr("fspath")(data));
  }
  return files;
}

Figure make_figure(const py::object& scene_arg, std::optional<int> frame,
                   std::optional<double> time, std::optional<double> t, std::pair<int, int> size,
                   bool transparent, int supersample, const std::string& latex_width,
                   const py::object& data, const py::dict& tracks, const py::dict& parameters) {
  if ((frame.has_value() + time.has_value() + t.has_value()) > 1)
    throw UsageError("Figure: give one of frame=, time= (seconds) and t= (0..1), not several");
  const scene::DataFiles files = data_files(scene_arg, data, tracks);
  scene::SceneDescription description;
  FigureSource source;
  if (py::isinstance<py::dict>(scene_arg)) {
    const std::string text =
        py::module_::import("json").attr("dumps")(scene_arg).cast<std::string>();
    try {
      description = scene::parse_scene(text, "<dict>", files);
    } catch (const scene::SceneError& e) {
      throw placed(e, "<dict>", text, false);
    }
    source.origin = description.name;
  } else {
    const std::string name = py::str(py::module_::import("os").attr("fspath")(scene_arg));
    try {
      description = scene::load_scene(name, files);
    } catch (const scene::SceneError& e) {
      throw placed(e, name, scene_file_text(name), is_scene_file(name));
    }
    source.origin = name;
  }
  const auto& rotation_tracks = description.timeline.rotation_tracks;
  if (!data.is_none() && std::none_of(rotation_tracks.begin(), rotation_tracks.end(),
                                      [](const scene::RotationTrack& r) { return r.data; }))
    throw UsageError("Figure: data= replaces the logs of the scene's data tracks, and " +
                     description.name +
                     " has none (the trajectory preset has one; docs/recorded-orientations.md)");
  for (const scene::RotationTrack& track : rotation_tracks) {
    if (!track.data) continue;
    for (const std::string& w : track.data->warnings) {
      if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
    }
  }
  Figure figure(std::move(description));
  figure.source = std::move(source);
  set_parameters(figure, parameters);
  try {  // a time outside the timeline is a request the figure cannot satisfy, as a frame is
    if (time) frame = scene::frame_at_time(figure.scene, figure.values, *time);
    if (t) frame = scene::frame_at_t(figure.scene, figure.values, *t);
  } catch (const scene::SceneError& e) {
    throw UsageError(std::string("Figure: ") + e.what());
  }
  figure.frame = frame;
  figure.size = {size.first, size.second};
  figure.latex_width = latex_width;
  figure.transparent = transparent;
  figure.supersample = supersample;
  figure_frame(figure, "frame");  // a frame out of range or a size beyond the limits: now
  return figure;
}

// An Image handed to NumPy without a copy: the array owns it.
py::array to_array(Image image) {
  auto* owned = new Image(std::move(image));
  py::capsule free_it(owned, [](void* p) { delete static_cast<Image*>(p); });
  return py::array_t<std::uint8_t>({owned->height, owned->width, 4}, owned->rgba.data(), free_it);
}

py::array render(const Figure& figure) {
  Image image;
  {
    py::gil_scoped_release unlocked;
    auto held = renderers().lock();
    image = placed_in_scene(
        figure, [&] { return render_image(renderers().renderer(), figure, python_stop); });
  }
  return to_array(std::move(image));
}

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

void save(const Figure& figure, const std::filesystem::path& path, bool latex) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".svg" && ext != ".pdf")
    throw py::value_error("save: '" + path.string() +
                          "' is no .png, .svg or .pdf (animate() writes videos and sequences)");
  if (latex && ext != ".pdf") throw py::value_error("save: latex=True writes a .pdf");
  py::gil_scoped_release unlocked;
  auto held = renderers().lock();
  Renderer& renderer = renderers().renderer();
  if (ext == ".png") {
    Image image = render_image(renderer, figure, python_stop, renderers().take_scratch());
    write_figure_png(path, image, figure, figure_frame(figure, "frame"));
    renderers().keep_scratch(std::move(image));
  } else {
    write_vector(renderer, figure, path,
                 ext == ".svg" ? VectorFormat::svg
                 : latex       ? VectorFormat::pdf_latex
                               : VectorFormat::pdf,
                 python_stop);
  }
}

// A copy of `figure` with some parameters set anew and, unless `keep_frame`, another frame
// (nullopt: the still).
Figure changed(const Figure& figure, std::optional<int> frame, bool keep_frame,
               const py::dict& parameters) {
  Figure copy = figure;
  set_parameters(copy, parameters);
  if (!keep_frame) copy.frame = frame;
  figure_frame(copy, "frame");
  return copy;
}

int frames_of(const Figure& figure) {
  return scene::frame_count(figure.scene, figure.values);
}

// A sequence of frames (all by default): a video for .mp4, .gif, .webm, else a folder of PNGs.
int animate(const Figure& figure, const std::filesystem::path& path,
            std::optional<std::pair<int, int>> frames, std::optional<double> fps,
            const py::object& progress) {
  Sequence sequence;
  const int total = frames_of(figure);
  sequence.range = frames ? FrameRange{frames->first, frames->second} : FrameRange{0, total};
  if (sequence.range.begin < 0 || sequence.range.end > total ||
      sequence.range.begin >= sequence.range.end)
    throw py::value_error("animate: frames=(" + std::to_string(sequence.range.begin) + ", " +
                          std::to_string(sequence.range.end) + ") is not a range within (0, " +
                          std::to_string(total) + ")");
  sequence.out = path;
  sequence.video = choose_video_format("", path.string());
  sequence.fps = fps.value_or(figure.scene.timeline.fps);
  FigureProgress report;
  if (!progress.is_none()) {
    report.frame_done = [&progress] {
      py::gil_scoped_acquire held;
      progress();
    };
  }
  Outcome outcome;
  {
    py::gil_scoped_release unlocked;
    outcome = write_sequence(figure, sequence, python_stop, report);
    auto held = renderers().lock();
    renderers().forget_current();
  }
  if (outcome.stopped) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return outcome.frames;
}

}  // namespace

void bind_figure(py::module_& m) {
  py::class_<Figure>(m, "_Figure")
      .def(py::init(&make_figure), py::arg("scene"), py::arg("frame"), py::arg("time"),
           py::arg("t"), py::arg("size"), py::arg("transparent"), py::arg("supersample"),
           py::arg("latex_width"), py::arg("data"), py::arg("tracks"), py::arg("parameters"))
      .def("render", &render)
      .def("save", &save, py::arg("path"), py::arg("latex"))
      .def("animate", &animate, py::arg("path"), py::arg("frames"), py::arg("fps"),
           py::arg("progress"))
      .def("changed", &changed, py::arg("frame"), py::arg("keep_frame"), py::arg("parameters"))
      .def("describe",
           [](const Figure& f) {
             py::dict d;
             d["name"] = f.scene.name;
             d["title"] = f.scene.title;
             d["description"] = f.scene.description;
             d["parameters"] = parameter_table(f.scene.parameters, &f.values);
             return d;
           })
      .def_property_readonly("frames", &frames_of)
      .def_property_readonly("frame", [](const Figure& f) { return figure_frame(f, "frame"); })
      .def_property_readonly(
          "size", [](const Figure& f) { return std::make_pair(f.size.width, f.size.height); })
      .def_property_readonly("name", [](const Figure& f) { return f.scene.name; })
      .def("parameters", [](const Figure& f) {
        py::dict d;
        for (const scene::ParameterSpec& p : f.scene.parameters)
          d[py::str(p.name)] = py::str(scene::format_value(p, f.values.get(p.name)));
        return d;
      });
  m.def("_close_renderer", [] { renderers().close(); });
  // What the pytest plugin records with its results, as `rotviz test` records its workers'.
  m.def("_renderer_identity", [] {
    py::gil_scoped_release unlocked;
    auto held = renderers().lock();
    return renderers().identity();
  });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scene::EvaluationStopped&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

}  // namespace rotviz::python
