#include "suite/figure_result.hpp"

#include "scene/json_field.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <stdexcept>

namespace rotviz {
namespace {

using nlohmann::json;

constexpr std::array<Verdict, 7> kVerdicts = {
    Verdict::identical,     Verdict::within_tolerance, Verdict::beyond_tolerance,
    Verdict::size_mismatch, Verdict::missing_golden,   Verdict::unreadable_golden,
    Verdict::error};

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::identical:
      return "identical";
    case Verdict::within_tolerance:
      return "within tolerance";
    case Verdict::beyond_tolerance:
      return "beyond tolerance";
    case Verdict::size_mismatch:
      return "size mismatch";
    case Verdict::missing_golden:
      return "missing golden";
    case Verdict::unreadable_golden:
      return "unreadable golden";
    case Verdict::error:
      return "error";
  }
  return "error";
}

const char* status_word(const FigureResult& r) {
  if (r.updated) return "updated";
  if (passed(r.verdict)) return "pass";
  return r.verdict == Verdict::error ? "error" : "fail";
}

std::string explain(const FigureResult& r, const FigureSpec& f, const Manifest& m) {
  const std::string size = std::to_string(r.width) + "x" + std::to_string(r.height);
  const std::string stats = "largest difference " + std::to_string(r.diff.largest) + ", " +
                            std::to_string(r.diff.beyond) + " pixels (" +
                            format("%.3f", 100.0 * r.diff.fraction) + "%) beyond " +
                            std::to_string(f.tolerance.max_channel) + " levels (at most " +
                            format("%.3f", 100.0 * f.tolerance.max_fraction) + "% allowed), RMS " +
                            format("%.2f", r.diff.rms);
  const std::string rewrite = m.update_command.empty()
                                  ? "rotviz test " + m.path.string() + " --update --only " + f.name
                                  : m.update_command;
  switch (r.verdict) {
    case Verdict::identical:
      return "identical pixels";
    case Verdict::within_tolerance:
      return "within tolerance: " + stats;
    case Verdict::beyond_tolerance:
      return stats;
    case Verdict::size_mismatch:
      return "the figure is " + size + ", its golden " + f.golden_label + " is " +
             std::to_string(r.golden_width) + "x" + std::to_string(r.golden_height);
    case Verdict::missing_golden:
      return "no golden " + f.golden_label + "; create it with `" + rewrite +
             "` and look at it before committing it";
    case Verdict::unreadable_golden:
      return "the golden " + f.golden_label + " is corrupt (" + r.message +
             "); if the result is right, rewrite it with `" + rewrite +
             "` and look at it before committing it";
    case Verdict::error:
      return r.message;
  }
  return r.message;
}

std::string report_image_name(const FigureSpec& figure, const char* kind) {
  return figure.name + "." + kind + ".png";
}

std::string report_image(const FigureSpec& figure, const char* kind) {
  return "figures/" + report_image_name(figure, kind);
}

std::string to_json_line(const FigureResult& r) {
  json j;
  j["verdict"] = static_cast<int>(r.verdict);
  j["same_size"] = r.diff.same_size;
  j["identical"] = r.diff.identical;
  j["largest"] = r.diff.largest;
  j["beyond"] = r.diff.beyond;
  j["fraction"] = r.diff.fraction;
  j["rms"] = r.diff.rms;
  j["pass"] = r.diff.pass;
  j["size"] = {r.width, r.height, r.golden_width, r.golden_height};
  j["message"] = r.message;
  j["images"] = {r.golden_image, r.diff_image};
  j["updated"] = r.updated;
  j["seconds"] = r.seconds;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

FigureResult from_json_line(const std::string& line) {
  try {
    const json j = scene::parse_json_text(line, "a test worker's answer");
    FigureResult r;
    const int v = j.at("verdict").get<int>();
    if (v < 0 || v >= static_cast<int>(kVerdicts.size())) throw std::runtime_error("verdict");
    r.verdict = kVerdicts[static_cast<std::size_t>(v)];
    r.diff.same_size = j.at("same_size").get<bool>();
    r.diff.identical = j.at("identical").get<bool>();
    r.diff.largest = j.at("largest").get<int>();
    r.diff.beyond = j.at("beyond").get<std::size_t>();
    r.diff.fraction = j.at("fraction").get<double>();
    r.diff.rms = j.at("rms").get<double>();
    r.diff.pass = j.at("pass").get<bool>();
    const json& size = j.at("size");
    r.width = size.at(0).get<int>();
    r.height = size.at(1).get<int>();
    r.golden_width = size.at(2).get<int>();
    r.golden_height = size.at(3).get<int>();
    r.message = j.at("message").get<std::string>();
    r.golden_image = j.at("images").at(0).get<bool>();
    r.diff_image = j.at("images").at(1).get<bool>();
    r.updated = j.at("updated").get<bool>();
    r.seconds = j.at("seconds").get<double>();
    return r;
  } catch (const std::exception&) {
    throw std::runtime_error("a test worker answered '" + line.substr(0, 200) +
                             "', not a figure's result");
  }
}

}  // namespace rotviz
