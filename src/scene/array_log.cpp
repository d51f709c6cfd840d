#include "scene/log_reader.hpp"
#include "scene/orientation_log.hpp"
#include "scene/scene_error.hpp"

#include <cmath>
#include <string>

namespace rotviz::scene {

OrientationLog array_log(const std::string& name, const double* times, const double* rows,
                         std::size_t count, ArrayRows kind, bool strict) {
  if (count == 0) throw SceneError(name + " holds no sample: give at least one rotation");
  if (count > kMaxLogSamples)
    throw SceneError(name + " holds " + std::to_string(count) + " samples; a log holds at most " +
                     std::to_string(kMaxLogSamples));
  const std::size_t width = kind == ArrayRows::quat ? 4 : kind == ArrayRows::matrix ? 9 : 3;
  LogOptions opt;
  opt.strict = strict;
  opt.positions = false;
  log::Builder out(name, opt, "index");
  const log::Time first = log::split_time(times[0]);
  out.set_t0(times[0]);
  for (std::size_t i = 0; i < count; ++i) {
    const long index = static_cast<long>(i);
    const double* v = rows + i * width;
    for (std::size_t k = 0; k < width; ++k) {
      if (!std::isfinite(v[k]))
        log::fail(name, "index", index,
                  "a rotation value is " + std::string(std::isnan(v[k]) ? "NaN" : "infinite") +
                      "; every value must be finite");
    }
    if (!std::isfinite(times[i])) log::fail(name, "index", index, "the time is not finite");
    so3::Quaternion q;
    switch (kind) {
      case ArrayRows::quat:
        q = log::quat(v[0], v[1], v[2], v[3], name, index, "index");
        break;
      case ArrayRows::matrix: {
        double m[9];
        for (int k = 0; k < 9; ++k) m[k] = v[k];
        q = log::matrix(m, name, index, "index");
        break;
      }
      case ArrayRows::rotvec:
        q = log::rotvec(v[0], v[1], v[2]);
        break;
    }
    out.add(log::split_time(times[i]).minus(first), q, index);
  }
  return out.finish();
}

}  // namespace rotviz::scene
