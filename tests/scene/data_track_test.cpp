// A recorded log as a rotation track (issue 25, item 2): for each format a file written here from
// known rotations is a scene's data track, and the figure's body frame at every frame equals
// the slerp of the two known neighbouring samples to 1e-12; the window, zero, scale and offset
// of the time axis; "duration": "data"; trails drawn from the logged samples themselves,
// thinned, never jumping at a sign flip; and the refusals.
#include "scene/data_track.hpp"
#include "scene/evaluate.hpp"
#include "scene/primitives_of.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error_of.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

// A folder of its own for the test's logs, removed at the end.
class Folder {
 public:
  Folder() {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir ? dir : "/tmp") + "/rotviz_data_track_test_" + std::to_string(getpid());
    mkdir(path_.c_str(), 0700);
  }
  ~Folder() {
    for (const std::string& f : files_) std::remove((path_ + "/" + f).c_str());
    rmdir(path_.c_str());
  }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(path_ + "/" + name, std::ios::binary) << bytes;
    files_.push_back(name);
  }
  // Opens a file the scene names inside the folder (the app's opener confines it: tested in
  // tests/cli/log_cli_test.py).
  DataFiles files() const {
    DataFiles f;
    f.open = [dir = path_](const std::string& name) {
      const int fd = ::open((dir + "/" + name).c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) throw SceneError("cannot open " + name);
      return fd;
    };
    return f;
  }

 private:
  std::string path_;
  std::vector<std::string> files_;
};

std::string g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// n random unit quaternions, every second one negated: a log full of sign flips.
std::vector<Eigen::Quaterniond> known_rotations(int n, unsigned seed = 11) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Quaterniond> out;
  for (int i = 0; i < n; ++i) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    if (!out.empty() && (out.back().dot(q) < 0) == (i % 2 == 0)) q.coeffs() = -q.coeffs();
    out.push_back(q);
  }
  return out;
}

// The known rotation at `s` seconds for samples at 0.25 i: Eigen's slerp of the two neighbours
// (Eigen's slerp takes the shorter arc).
Eigen::Matrix3d known_at(const std::vector<Eigen::Quaterniond>& known, double s) {
  const double k = s / 0.25;
  const std::size_t i = std::min(static_cast<std::size_t>(std::floor(k)), known.size() - 1);
  if (i + 1 >= known.size()) return known.back().toRotationMatrix();
  return known[i].slerp(k - static_cast<double>(i), known[i + 1]).toRotationMatrix();
}

std::string scene_with(
    const std::string& data,
    const std::string& elements = R"({"type": "frame", "rotation": {"track": "imu"}})") {
  return R"({"name": "log", "timeline": {"duration": "data", "fps": 30, "tracks": [{"rotation": "imu", "data": )" +
         data + "}]}, \"elements\": [" + elements + "]}";
}

// The body frame's axes at every frame against the known slerp at the frame's time.
void expect_frames_follow(const SceneDescription& d, const std::vector<Eigen::Quaterniond>& known,
                          double seconds_per_frame) {
  const ParameterSet params(d.parameters);
  const int frames = frame_count(d, params);
  EXPECT_EQ(frames, static_cast<int>(std::lround(0.25 * static_cast<double>(known.size() - 1) /
                                                 seconds_per_frame)) +
                        1);
  for (int f = 0; f < frames; ++f) {
    const auto arrows = all_of<Arrow>(evaluate(d, params, f).primitives);
    ASSERT_EQ(arrows.size(), 3u);
    const Eigen::Matrix3d R = known_at(known, f * seconds_per_frame);
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((arrows[c].vector - R.col(c)).norm(), 1e-12) << "frame " << f << " axis " << c;
  }
}

struct Written {
  std::string file, data;  // the file's name, and the data block reading it
};

// The known rotations at times 100 + 0.25 i in each format.
std::vector<Written> write_every_format(Folder& dir, const std::vector<Eigen::Quaterniond>& known) {
  std::string tum,
      euroc =
          "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y "
          "[],q_RS_z []\n",
      kitti, csv = "t,qx,qy,qz,qw\n", jsonl;
  std::vector<double> npy_rows;
  for (std::size_t i = 0; i < known.size(); ++i) {
    const auto& q = known[i];
    const double t = 100 + 0.25 * static_cast<double>(i);
    tum += g(t) + " 1 2 3 " + g(q.x()) + " " + g(q.y()) + " " + g(q.z()) + " " + g(q.w()) + "\n";
    euroc += std::to_string(100000000000LL + 250000000LL * static_cast<long long>(i)) + ",1,2,3," +
             g(q.w()) + "," + g(q.x()) + "," + g(q.y()) + "," + g(q.z()) + "\n";
    const Eigen::Matrix3d R = q.toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      kitti += g(R(r, 0)) + " " + g(R(r, 1)) + " " + g(R(r, 2)) + " 0" + (r < 2 ? " " : "\n");
    csv += g(t) + "," + g(q.x()) + "," + g(q.y()) + "," + g(q.z()) + "," + g(q.w()) + "\n";
    jsonl += "{\"t\": " + g(t) + ", \"quat\": [" + g(q.w()) + ", " + g(q.x()) + ", " + g(q.y()) +
             ", " + g(q.z()) + "]}\n";
    for (const double v : {t, q.w(), q.x(), q.y(), q.z()}) npy_rows.push_back(v);
  }
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" +
                       std::to_string(known.size()) + ", 5), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string npy = std::string("\x93NUMPY\x01\x00", 8);
  npy += static_cast<char>(header.size() & 0xff);
  npy += static_cast<char>(header.size() >> 8);
  npy += header;
  npy.append(reinterpret_cast<const char*>(npy_rows.data()), npy_rows.size() * sizeof(double));
  dir.write("log.tum", tum);
  dir.write("log.euroc", euroc);
  dir.write("log.kitti", kitti);
  dir.write("log.csv", csv);
  dir.write("log.jsonl", jsonl);
  dir.write("log.npy", npy);
  return {
      {"log.tum", R"({"file": "log.tum", "format": "tum"})"},
      {"log.euroc", R"({"file": "log.euroc", "format": "euroc"})"},
      {"log.kitti", R"({"file": "log.kitti", "format": "kitti", "rate": 4})"},
      {"log.csv",
       R"({"file": "log.csv", "format": "csv", "columns": {"time": "t", "quat": ["qw", "qx", "qy", "qz"]}})"},
      {"log.jsonl", R"({"file": "log.jsonl", "format": "jsonl"})"},
      {"log.npy",
       R"({"file": "log.npy", "format": "npy", "columns": {"time": 0, "quat": [1, 2, 3, 4]}})"},
  };
}

TEST(DataTrack, EveryFormatsTrackIsTheSlerpOfItsKnownSamples) {
  Folder dir;
  const auto known = known_rotations(9);  // 2 s: 61 frames at 30 fps, 7.5 frames a sample
  for (const Written& w : write_every_format(dir, known)) {
    SCOPED_TRACE(w.file);
    const SceneDescription d = parse_scene(scene_with(w.data), "log.json", dir.files());
    ASSERT_EQ(d.timeline.rotation_tracks.size(), 1u);
    ASSERT_TRUE(d.timeline.rotation_tracks[0].data);
    EXPECT_EQ(d.timeline.rotation_tracks[0].data->times.size(), known.size());
    expect_frames_follow(d, known, 1.0 / 30);
  }
}

TEST(DataTrack, WindowZeroScaleAndOffsetMapTheLogsTime) {
  Folder dir;
  const auto known = known_rotations(9);
  write_every_format(dir, known);
  const std::string tum = R"({"file": "log.tum", "format": "tum")";
  // A window between samples starts and ends with the slerp there.
  {
    const SceneDescription d =
        parse_scene(scene_with(tum + R"(, "window": [0.3, 1.8]})"), "log.json", dir.files());
    const DataTrack& data = *d.timeline.rotation_tracks[0].data;
    ASSERT_EQ(data.times.size(), 2u + 6u);  // the two ends and the samples at 0.5 .. 1.75
    EXPECT_DOUBLE_EQ(data.times.front(), 0.0);
    EXPECT_NEAR(data.times.back(), 1.5, 1e-12);
    for (const double s : {0.0, 0.1, 0.7, 1.5}) {
      const so3::Quaternion q = data.at(s);
      EXPECT_LT((so3::to_matrix(q) - known_at(known, s + 0.3)).norm(), 1e-12) << s;
    }
    EXPECT_EQ(frame_count(d, ParameterSet(d.parameters)), 46);  // 1.5 s at 30 fps
  }
  // scale 2: the log plays at half speed; offset shifts it; zero false keeps the file's times.
  {
    const SceneDescription d =
        parse_scene(scene_with(tum + R"(, "scale": 2, "offset": 1})"), "log.json", dir.files());
    const DataTrack& data = *d.timeline.rotation_tracks[0].data;
    EXPECT_DOUBLE_EQ(data.times.front(), 1.0);
    EXPECT_DOUBLE_EQ(data.times.back(), 5.0);
    EXPECT_LT((so3::to_matrix(data.at(1.0 + 2 * 0.6)) - known_at(known, 0.6)).norm(), 1e-12);
    EXPECT_LT((so3::to_matrix(data.at(0.2)) - known_at(known, 0)).norm(), 1e-12);  // held before
    const SceneDescription f =
        parse_scene(scene_with(tum + R"(, "zero": false})"), "log.json", dir.files());
    EXPECT_DOUBLE_EQ(f.timeline.rotation_tracks[0].data->times.front(), 100.0);
  }
}

TEST(DataTrack, TrailsAreTheLoggedSamplesAndNeverJumpAtASignFlip) {
  Folder dir;
  const auto known = known_rotations(9);
  write_every_format(dir, known);
  const std::string trail =
      R"({"type": "trail", "rotation": {"track": "imu"}, "point": [0, 0, 1], "from": 0, "to": "t"})";
  const SceneDescription d =
      parse_scene(scene_with(R"({"file": "log.tum"})", trail), "log.json", dir.files());
  const ParameterSet params(d.parameters);
  const auto tubes = all_of<Tube>(evaluate(d, params, 60).primitives);
  ASSERT_EQ(tubes.size(), 1u);
  // Every sample's point, in order: no resampled path (a uniform one would have 128 points).
  ASSERT_EQ(tubes[0].points.size(), known.size());
  for (std::size_t i = 0; i < known.size(); ++i)
    EXPECT_LT((tubes[0].points[i] - known[i].toRotationMatrix().col(2)).norm(), 1e-12) << i;
  // Half way: the samples up to 1 s, then the slerp at 1 s (frame 30) as its end.
  const auto half = all_of<Tube>(evaluate(d, params, 30).primitives);
  ASSERT_EQ(half[0].points.size(), 5u);
  EXPECT_LT((half[0].points.back() - known_at(known, 1.0).col(2)).norm(), 1e-12);

  // A slow turn logged 20,000 times, every line's quaternion negated against the one before:
  // the trail is thinned to points 1e-3 apart at least, and no step is longer than the
  // rotation between two samples allows (a flip would jump by up to 2).
  std::string slow;
  for (int i = 0; i < 20000; ++i) {
    const double a = 0.5 * i / 20000.0;  // 0.5 rad in all
    const double s = i % 2 ? -1 : 1;
    slow +=
        g(i * 1e-3) + " 0 0 0 0 0 " + g(s * std::sin(a / 2)) + " " + g(s * std::cos(a / 2)) + "\n";
  }
  dir.write("slow.txt", slow);
  const SceneDescription e = parse_scene(
      scene_with(
          R"({"file": "slow.txt"})",
          R"({"type": "trail", "rotation": {"track": "imu"}, "point": [1, 0, 0], "from": 0, "to": "t"})"),
      "log.json", dir.files());
  const ParameterSet pe(e.parameters);
  const auto thin = all_of<Tube>(evaluate(e, pe, frame_count(e, pe) - 1).primitives)[0].points;
  EXPECT_GT(thin.size(), 400u);  // 0.5 rad of arc at 1e-3
  EXPECT_LT(thin.size(), 520u);
  for (std::size_t i = 1; i < thin.size(); ++i) EXPECT_LT((thin[i] - thin[i - 1]).norm(), 2.05e-3);
  EXPECT_LT((thin.back() -
             Eigen::Vector3d(std::cos(0.5 * 19999 / 20000.0), std::sin(0.5 * 19999 / 20000.0), 0))
                .norm(),
            1e-12);
}

TEST(DataTrack, Refusals) {
  Folder dir;
  write_every_format(dir, known_rotations(3));
  auto refused = [&](const std::string& scene, const DataFiles& files) {
    return error_of([&] { parse_scene(scene, "log.json", files); });
  };
  EXPECT_TRUE(contains(refused(scene_with(R"({"file": "log.tum"})"), DataFiles{}),
                       "log.json.timeline.tracks[0].data.file: this scene has no folder"));
  EXPECT_TRUE(contains(refused(scene_with(R"({"file": "missing.txt"})"), dir.files()),
                       "log.json.timeline.tracks[0].data: cannot open missing.txt"));
  EXPECT_TRUE(contains(
      refused(
          R"({"name": "x", "timeline": {"tracks": [{"rotation": "imu", "keys": [[0, {"quat": [1, 0, 0, 0]}]], "data": {"file": "log.tum"}}]}, "elements": []})",
          dir.files()),
      "log.json.timeline.tracks[0]: give \"keys\" or \"data\", not both"));
  EXPECT_TRUE(contains(
      refused(R"({"name": "x", "timeline": {"duration": "data"}, "elements": []})", dir.files()),
      "log.json.timeline.duration: \"data\" takes the length of the data tracks"));
  EXPECT_TRUE(contains(refused(scene_with(R"({"file": "log.tum", "window": [5, 9]})"), dir.files()),
                       "data.window: [5, 9] s holds nothing of the log, which spans 0 to 0.5 s"));
  const std::string scale = refused(scene_with(R"({"file": "log.tum", "scale": 0})"), dir.files());
  EXPECT_TRUE(contains(scale, "log.json.timeline.tracks[0].data.scale: 0 is outside (0, 1e+09]"))
      << scale;
  const std::string format =
      refused(scene_with(R"({"file": "log.tum", "format": "tsv"})"), dir.files());
  EXPECT_TRUE(contains(format, "log.json.timeline.tracks[0].data.format: unknown value 'tsv'"))
      << format;
  EXPECT_TRUE(contains(refused(scene_with(R"({"file": "log.csv"})"), dir.files()),
                       "a CSV file's quaternion order is not guessed"));
  dir.write("bad.txt", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 0.5\n");
  EXPECT_TRUE(contains(refused(scene_with(R"({"file": "bad.txt"})"), dir.files()),
                       "data: bad.txt, line 2: the quaternion"));
}

// A track written into the scene as its samples (a figure record's form) reads back bit for bit,
// and so does a log held in arrays.
TEST(DataTrack, SamplesBlocksAndArraysAreTheSameTrack) {
  Folder dir;
  const auto known = known_rotations(9);
  write_every_format(dir, known);
  const SceneDescription from_file = parse_scene(
      scene_with(R"({"file": "log.tum", "format": "tum", "window": [0.3, 1.6], "scale": 1.7})"),
      "log.json", dir.files());
  const DataTrack& track = *from_file.timeline.rotation_tracks[0].data;
  const SceneDescription inline_samples =
      parse_scene(scene_with(samples_block(track).dump()), "log.json", DataFiles{});
  const DataTrack& again = *inline_samples.timeline.rotation_tracks[0].data;
  ASSERT_EQ(again.times.size(), track.times.size());
  for (std::size_t i = 0; i < track.times.size(); ++i) {
    EXPECT_EQ(again.times[i], track.times[i]) << i;
    EXPECT_EQ(again.rotations[i].w, track.rotations[i].w) << i;
    EXPECT_EQ(again.rotations[i].x, track.rotations[i].x) << i;
    EXPECT_EQ(again.rotations[i].y, track.rotations[i].y) << i;
    EXPECT_EQ(again.rotations[i].z, track.rotations[i].z) << i;
  }
  EXPECT_EQ(frame_count(inline_samples, ParameterSet(inline_samples.parameters)),
            frame_count(from_file, ParameterSet(from_file.parameters)));

  // The same samples as arrays: times 100 + 0.25 i, quaternions [w, x, y, z].
  std::vector<double> times, rows;
  for (std::size_t i = 0; i < known.size(); ++i) {
    times.push_back(100 + 0.25 * static_cast<double>(i));
    for (const double v : {known[i].w(), known[i].x(), known[i].y(), known[i].z()})
      rows.push_back(v);
  }
  DataFiles arrays;
  arrays.arrays["imu"] = std::make_shared<const OrientationLog>(
      array_log("imu", times.data(), rows.data(), known.size(), ArrayRows::quat));
  const SceneDescription d = parse_scene(scene_with(R"({"array": "imu"})"), "log.json", arrays);
  expect_frames_follow(d, known, 1.0 / 30);
}

TEST(DataTrack, SamplesAndArrayRefusals) {
  auto refused = [&](const std::string& data, const DataFiles& files = {}) {
    return error_of([&] { parse_scene(scene_with(data), "log.json", files); });
  };
  const std::string at = "log.json.timeline.tracks[0].data";
  EXPECT_EQ(refused(R"({"samples": [[0, 1, 0, 0, 0], [0, 1, 0, 0, 0]]})"),
            at + ".samples[1]: the time 0 s does not follow 0 s (times must increase)");
  EXPECT_EQ(refused(R"({"samples": [[0, 1, 0, 0]]})"),
            at + ".samples[0]: expected [s, w, x, y, z], five finite numbers");
  EXPECT_EQ(refused(R"({"samples": [[0, 2, 0, 0, 0]]})"),
            at + ".samples[0]: the quaternion has norm 2; a rotation needs | |q| - 1 | <= 0.01");
  EXPECT_EQ(refused(R"({"samples": [[0, 1, 0, 0, 0]], "scale": 2})"),
            at + ".scale: a data block with \"samples\" holds the track as it is, and takes "
                 "nothing else");
  EXPECT_EQ(refused(R"({"window": [0, 1]})"),
            at + ": needs one of \"file\", \"array\", \"samples\"");
  EXPECT_EQ(refused(R"({"file": "log.tum", "array": "imu"})"),
            at + ": give \"file\" or \"array\", not both");
  DataFiles arrays;
  const double t = 0, q[4] = {1, 0, 0, 0};
  arrays.arrays["imu"] =
      std::make_shared<const OrientationLog>(array_log("imu", &t, q, 1, ArrayRows::quat));
  EXPECT_EQ(refused(R"({"array": "ium"})", arrays),
            at + ".array: no array 'ium' (did you mean imu?); the arrays given: imu");
  EXPECT_EQ(refused(R"({"array": "imu", "format": "tum"})", arrays),
            at + ".format: a data block names a file or an array, and an array is read as it is "
                 "(no format)");
}

}  // namespace
}  // namespace rotviz::scene
