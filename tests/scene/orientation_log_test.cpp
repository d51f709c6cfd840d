// The orientation-log readers (issue 25): for each format a file written here from known
// rotations read back to 1e-12 (files hold %.17g, full precision), sample_at against Eigen's own
// slerp, sign flips, gaps, repeated times (a warning; strict: an error), and one clear error,
// naming the file and the line, for each kind of bad file.
#include "scene/orientation_log.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error_of.hpp"
#include "so3/euler.hpp"
#include "so3/so3.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/rotviz_log_test_" + std::to_string(::getpid()) + "_" +
         name;
}

// Writes `text` to a temporary file, removed at the end of the test.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text) : path_(temp_path(name)) {
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string g(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// n random unit quaternions [w, x, y, z], consecutive ones on the same side (dot >= 0).
std::vector<Eigen::Quaterniond> known_rotations(int n, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Quaterniond> out;
  for (int i = 0; i < n; ++i) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    if (!out.empty() && out.back().dot(q) < 0) q.coeffs() = -q.coeffs();
    out.push_back(q);
  }
  return out;
}

// The same rotation up to sign, to `tol` in each component.
void expect_same_rotation(const so3::Quaternion& a, const Eigen::Quaterniond& b, double tol) {
  const double s = a.w * b.w() + a.x * b.x() + a.y * b.y() + a.z * b.z() < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(a.w, s * b.w(), tol);
  EXPECT_NEAR(a.x, s * b.x(), tol);
  EXPECT_NEAR(a.y, s * b.y(), tol);
  EXPECT_NEAR(a.z, s * b.z(), tol);
}

LogOptions with(LogFormat f, const std::string& columns = "") {
  LogOptions o;
  o.format = f;
  o.columns = columns;
  return o;
}

// Checks a log read from a file written with `known` at times 0.25 i: every sample, and
// sample_at at times between them against Eigen's slerp of the two known neighbours.
void expect_known(const OrientationLog& log, const std::vector<Eigen::Quaterniond>& known) {
  ASSERT_EQ(log.times.size(), known.size());
  for (std::size_t i = 0; i < known.size(); ++i) {
    EXPECT_NEAR(log.times[i], 0.25 * static_cast<double>(i), 1e-12);
    expect_same_rotation(log.rotations[i], known[i], 1e-12);
  }
  for (std::size_t i = 0; i + 1 < known.size(); ++i)
    for (const double u : {0.1, 0.5, 0.77}) {
      const double t = 0.25 * (static_cast<double>(i) + u);
      expect_same_rotation(sample_at(log, t), known[i].slerp(u, known[i + 1]), 1e-12);
    }
}

TEST(OrientationLog, TumReadsKnownRotationsAndPositions) {
  const auto known = known_rotations(20);
  std::string text = "# timestamp tx ty tz qx qy qz qw\n\n";
  for (std::size_t i = 0; i < known.size(); ++i) {
    const auto& q = known[i];
    text += g(1305031098.0 + 0.25 * static_cast<double>(i)) + " " + g(static_cast<double>(i)) +
            " 2 3 " + g(q.x()) + " " + g(q.y()) + " " + g(q.z()) + "\t" + g(q.w()) + "\n";
  }
  TempFile f("known.txt", text);
  const OrientationLog log = read_orientation_log(f.path(), with(LogFormat::Tum));
  expect_known(log, known);
  EXPECT_DOUBLE_EQ(log.t0, 1305031098.0);
  ASSERT_EQ(log.positions.size(), known.size());
  EXPECT_EQ(log.positions[5], so3::Vector3(5, 2, 3));
  EXPECT_EQ(log.lines[0], 3);
  EXPECT_TRUE(log.warnings.empty());
}

TEST(OrientationLog, EurocFindsColumnsByNameAndKeepsNanosecondsExact) {
  const auto known = known_rotations(12);
  // Reordered and further columns; 1403636579758555392 is beyond a double's 53 bits.
  std::string text =
      "#timestamp [ns], v_RS_R_x [m s^-1], q_RS_x [], q_RS_y [], q_RS_z [], q_RS_w [], "
      "p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m]\n";
  const long long ns0 = 1403636579758555392LL;
  for (std::size_t i = 0; i < known.size(); ++i) {
    const auto& q = known[i];
    text += std::to_string(ns0 + 250000000LL * static_cast<long long>(i)) + ",9," + g(q.x()) + "," +
            g(q.y()) + "," + g(q.z()) + "," + g(q.w()) + ",1,2,3\n";
  }
  TempFile f("euroc.csv", text);
  const OrientationLog log = read_orientation_log(f.path(), with(LogFormat::Euroc));
  expect_known(log, known);
  for (std::size_t i = 0; i < known.size(); ++i)
    EXPECT_EQ(log.times[i], static_cast<double>(250000000LL * i) / 1e9);  // exact
  // One nanosecond apart is 1e-9 s, not lost to the size of the timestamps.
  TempFile close("euroc_ns.csv",
                 "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],"
                 "q_RS_y [],q_RS_z []\n" +
                     std::to_string(ns0) + ",0,0,0,1,0,0,0\n" + std::to_string(ns0 + 1) +
                     ",0,0,0,1,0,0,0\n");
  EXPECT_EQ(read_orientation_log(close.path(), with(LogFormat::Euroc)).times[1], 1e-9);
}

TEST(OrientationLog, KittiMatricesWithTimesFileOrRate) {
  const auto known = known_rotations(10);
  std::string text, times;
  for (std::size_t i = 0; i < known.size(); ++i) {
    const Eigen::Matrix3d R = known[i].toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      text += g(R(r, 0)) + " " + g(R(r, 1)) + " " + g(R(r, 2)) + " " +
              g(r + 10.0 * static_cast<double>(i)) + (r < 2 ? " " : "\n");
    times += g(100 + 0.25 * static_cast<double>(i)) + "\n";
  }
  TempFile f("poses.txt", text), t("times.txt", times);
  LogOptions o = with(LogFormat::Kitti);
  o.times_file = t.path();
  const OrientationLog log = read_orientation_log(f.path(), o);
  expect_known(log, known);
  EXPECT_EQ(log.positions[2], so3::Vector3(20, 21, 22));
  o.times_file.clear();
  o.rate = 4;
  expect_known(read_orientation_log(f.path(), o), known);
  o.rate = 0;
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(f.path(), o); }),
                       "a KITTI file has no times; give a times file (--times FILE) or a rate"));
  TempFile short_times("short_times.txt", "0\n0.25\n");
  o.times_file = short_times.path();
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(f.path(), o); }),
                       ", line 3: a sample beyond the 2 times of " + short_times.path()));
}

TEST(OrientationLog, CsvColumnsNamedByTheUser) {
  const auto known = known_rotations(9);
  std::string quat = "time,qx,qy,qz,qw,x\n", eul = "t,yaw,pitch,roll\n", mat = "t",
              rv = "t,a,b,c\n";
  for (int k = 0; k < 9; ++k) mat += ",m" + std::to_string(k);
  mat += "\n";
  const so3::Sequence zyx = so3::parse_sequence("ZYX");
  for (std::size_t i = 0; i < known.size(); ++i) {
    const auto& q = known[i];
    const std::string t = g(0.25 * static_cast<double>(i));
    quat += t + "," + g(q.x()) + "," + g(q.y()) + "," + g(q.z()) + "," + g(q.w()) + ",0\n";
    const so3::Matrix3 R = q.toRotationMatrix();
    const so3::Vector3 a = so3::matrix_to_euler(R, zyx).canonical;
    eul += t + "," + g(a[0] * 180 / M_PI) + "," + g(a[1] * 180 / M_PI) + "," +
           g(a[2] * 180 / M_PI) + "\n";
    mat += t;
    for (int k = 0; k < 9; ++k) mat += "," + g(R(k / 3, k % 3));
    mat += "\n";
    const Eigen::AngleAxisd aa(q);
    const Eigen::Vector3d r = aa.axis() * aa.angle();
    rv += t + "," + g(r[0]) + "," + g(r[1]) + "," + g(r[2]) + "\n";
  }
  TempFile fq("q.csv", quat), fe("e.csv", eul), fm("m.csv", mat), fr("r.csv", rv);
  expect_known(
      read_orientation_log(
          fq.path(), with(LogFormat::Csv, R"({"time": "time", "quat": ["qw", "qx", "qy", "qz"]})")),
      known);
  // Degrees: 1e-12 is out of reach after x 180 / pi and back; 1e-13 of an angle is ~1e-14 here.
  const OrientationLog le = read_orientation_log(
      fe.path(),
      with(
          LogFormat::Csv,
          R"({"time": "t", "euler": {"columns": ["yaw", "pitch", "roll"], "sequence": "ZYX", "unit": "deg"}})"));
  for (std::size_t i = 0; i < known.size(); ++i)
    expect_same_rotation(le.rotations[i], known[i], 1e-12);
  std::string m9 = R"({"time": "t", "matrix": [)";
  for (int k = 0; k < 9; ++k) m9 += std::string(k ? "," : "") + "\"m" + std::to_string(k) + "\"";
  expect_known(read_orientation_log(fm.path(), with(LogFormat::Csv, m9 + "]}")), known);
  expect_known(read_orientation_log(
                   fr.path(), with(LogFormat::Csv, R"({"time": "t", "rotvec": ["a", "b", "c"]})")),
               known);
  // A UTF-8 byte-order mark before the header (spreadsheets write one) is not part of a name.
  TempFile bom("bom.csv", "\xEF\xBB\xBFt,qw,qx,qy,qz\r\n0,1,0,0,0\r\n");
  EXPECT_EQ(
      read_orientation_log(
          bom.path(), with(LogFormat::Csv, R"({"time": "t", "quat": ["qw", "qx", "qy", "qz"]})"))
          .times.size(),
      1u);
  // A header naming columns that are not there.
  EXPECT_TRUE(contains(
      error_of([&] {
        read_orientation_log(
            fq.path(), with(LogFormat::Csv, R"({"time": "t", "quat": ["qw", "qx", "qy", "qz"]})"));
      }),
      ", line 1: the header has no column \"t\" named in --columns (its columns: time, qx, qy, qz, "
      "qw, x)"));
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(fq.path(), with(LogFormat::Csv)); }),
                       "the quaternion order is never guessed"));
  EXPECT_TRUE(contains(
      error_of(
          [&] { read_orientation_log(fq.path(), with(LogFormat::Csv, R"({"quat": ["a"]})")); }),
      "--columns: \"quat\" must list 4 columns (the columns of w, x, y, z in that order)"));
}

TEST(OrientationLog, JsonLinesShapes) {
  const auto known = known_rotations(8);
  std::string text;
  for (std::size_t i = 0; i < known.size(); ++i) {
    const auto& q = known[i];
    const std::string t = "{\"t\": " + g(7 + 0.25 * static_cast<double>(i)) + ", ";
    if (i % 3 == 0) {
      text += t + "\"quat\": [" + g(q.w()) + ", " + g(q.x()) + ", " + g(q.y()) + ", " + g(q.z()) +
              "]}\n";
    } else if (i % 3 == 1) {
      const Eigen::Matrix3d R = q.toRotationMatrix();
      text += t + "\"matrix\": [";
      for (int r = 0; r < 3; ++r)
        text += std::string(r ? "," : "") + "[" + g(R(r, 0)) + "," + g(R(r, 1)) + "," + g(R(r, 2)) +
                "]";
      text += "]}\n";
    } else {
      const Eigen::AngleAxisd aa(q);
      const Eigen::Vector3d r = aa.axis() * aa.angle();
      text += t + "\"rotvec\": [" + g(r[0]) + ", " + g(r[1]) + ", " + g(r[2]) + "]}\n";
    }
  }
  TempFile f("log.jsonl", text);
  expect_known(read_orientation_log(f.path(), with(LogFormat::Jsonl)), known);
  TempFile bad(
      "bad.jsonl",
      "{\"t\": 0, \"quat\": [1, 0, 0, 0]}\n{\"t\": 1, \"quat\": [1, 0, 0, 0], \"id\": 3}\n");
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(bad.path(), with(LogFormat::Jsonl)); }),
                       ", line 2: unknown key \"id\""));
}

// A .npy file written byte by byte as numpy.save does (version 1.0).
std::string npy(const std::string& descr, bool fortran, const std::string& shape,
                const std::vector<double>& values) {
  std::string header = "{'descr': '" + descr +
                       "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  out += header;
  for (const double v : values) {
    if (descr == "<f4") {
      const auto f = static_cast<float>(v);
      out.append(reinterpret_cast<const char*>(&f), 4);
    } else {
      out.append(reinterpret_cast<const char*>(&v), 8);
    }
  }
  return out;
}

TEST(OrientationLog, NpyOrdersShapesAndTypes) {
  const auto known = known_rotations(7);
  const std::size_t n = known.size();
  // N x 5: time, then x, y, z, w; C order and Fortran order (column after column).
  std::vector<double> c, fo(5 * n), m, rv;
  for (std::size_t i = 0; i < n; ++i) {
    const double row[5] = {3 + 0.25 * static_cast<double>(i), known[i].x(), known[i].y(),
                           known[i].z(), known[i].w()};
    for (int j = 0; j < 5; ++j) {
      c.push_back(row[j]);
      fo[j * n + i] = row[j];
    }
    const Eigen::Matrix3d R = known[i].toRotationMatrix();
    for (int k = 0; k < 9; ++k) m.push_back(R(k / 3, k % 3));
    const Eigen::AngleAxisd aa(known[i]);
    for (int k = 0; k < 3; ++k) rv.push_back(aa.axis()[k] * aa.angle());
  }
  const std::string shape = "(" + std::to_string(n) + ", 5)";
  const std::string spec = R"({"time": 0, "quat": [4, 1, 2, 3]})";
  TempFile fc("c.npy", npy("<f8", false, shape, c)), ff("f.npy", npy("<f8", true, shape, fo));
  expect_known(read_orientation_log(fc.path(), with(LogFormat::Npy, spec)), known);
  expect_known(read_orientation_log(ff.path(), with(LogFormat::Npy, spec)), known);
  LogOptions rate = with(LogFormat::Npy);
  rate.rate = 4;
  TempFile fm("m.npy", npy("<f8", false, "(" + std::to_string(n) + ", 3, 3)", m));
  expect_known(read_orientation_log(fm.path(), rate), known);
  TempFile fr("r.npy", npy("<f8", false, "(" + std::to_string(n) + ", 3)", rv));
  expect_known(read_orientation_log(fr.path(), rate), known);
  // float32: the values of the floats.
  TempFile f4("c4.npy", npy("<f4", false, shape, c));
  const OrientationLog l4 = read_orientation_log(f4.path(), with(LogFormat::Npy, spec));
  expect_same_rotation(l4.rotations[2], known[2], 1e-6);

  EXPECT_TRUE(contains(error_of([&] {
                         read_orientation_log(
                             TempFile("q4.npy", npy("<f8", false, "(1, 4)", {1, 0, 0, 0})).path(),
                             rate);
                       }),
                       "an N x 4 array's quaternion order is not guessed"));
  EXPECT_TRUE(contains(error_of([&] {
                         read_orientation_log(
                             TempFile("be.npy", npy(">f8", false, "(1, 3)", {0, 0, 0})).path(),
                             rate);
                       }),
                       "dtype '>f8' is not read"));
  std::string truncated = npy("<f8", false, "(2, 3)", {0, 0, 0, 0, 0, 0});
  truncated.resize(truncated.size() - 1);
  EXPECT_TRUE(
      contains(error_of([&] { read_orientation_log(TempFile("t.npy", truncated).path(), rate); }),
               "the header's shape (2, 3) needs 48 bytes of data, the file holds 47 (truncated)"));
  std::string badkey = npy("<f8", false, "(1, 3)", {0, 0, 0});
  badkey.replace(badkey.find("'shape'"), 7, "'shapf'");
  EXPECT_TRUE(
      contains(error_of([&] { read_orientation_log(TempFile("k.npy", badkey).path(), rate); }),
               "not a valid .npy header (at byte"));
  std::vector<double> nan_rows = {0, 0, 0, 0, std::nan(""), 0};
  EXPECT_TRUE(contains(error_of([&] {
                         read_orientation_log(
                             TempFile("nan.npy", npy("<f8", false, "(2, 3)", nan_rows)).path(),
                             rate);
                       }),
                       ", row 2: column 1 is NaN; every value must be finite"));
}

TEST(OrientationLog, SignFlipsAreNoJumpAndSlerpTakesTheShortArc) {
  // q, then -q' with q' near q: the file flips the sign; the log does not.
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  std::string text;
  text += "0 0 0 0 " + g(a.x()) + " " + g(a.y()) + " " + g(a.z()) + " " + g(a.w()) + "\n";
  text += "1 0 0 0 " + g(-b.x()) + " " + g(-b.y()) + " " + g(-b.z()) + " " + g(-b.w()) + "\n";
  TempFile f("flip.txt", text);
  const OrientationLog log = read_orientation_log(f.path(), with(LogFormat::Tum));
  const so3::Quaternion& q0 = log.rotations[0];
  const so3::Quaternion& q1 = log.rotations[1];
  EXPECT_GE(q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z, 0.0);
  // Half way: 0.2 rad about z, not the long way round (0.2 + pi).
  expect_same_rotation(sample_at(log, 0.5),
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())), 1e-15);
}

TEST(OrientationLog, GapsAreSlerpedAcrossAndEndsClamped) {
  const auto known = known_rotations(3, 11);
  std::string text;
  const double times[3] = {0, 1, 11};  // a 10 s gap
  for (int i = 0; i < 3; ++i) {
    const auto& q = known[i];
    text += g(times[i]) + " 0 0 0 " + g(q.x()) + " " + g(q.y()) + " " + g(q.z()) + " " + g(q.w()) +
            "\n";
  }
  TempFile f("gap.txt", text);
  const OrientationLog log = read_orientation_log(f.path(), with(LogFormat::Tum));
  expect_same_rotation(sample_at(log, 6), known[1].slerp(0.5, known[2]), 1e-12);
  expect_same_rotation(sample_at(log, -5), known[0], 0);
  expect_same_rotation(sample_at(log, 50), known[2], 0);
}

TEST(OrientationLog, RepeatedTimeKeepsTheFirstWithAWarningAndStrictRefuses) {
  TempFile f("repeat.txt",
             "# x\n0 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 1 0\n0.5 0 0 0 1 0 0 0\n1 0 0 0 0 0 0 1\n");
  const OrientationLog log = read_orientation_log(f.path(), with(LogFormat::Tum));
  ASSERT_EQ(log.times.size(), 3u);
  EXPECT_EQ(log.lines, (std::vector<long>{2, 3, 5}));
  expect_same_rotation(log.rotations[1], Eigen::Quaterniond(0, 0, 0, 1), 0);  // the first kept
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0], f.path() +
                                 ", line 4: warning: the time of line 4 repeats line 3's (0.5 s "
                                 "after the first sample): the first of the two is kept");
  LogOptions strict = with(LogFormat::Tum);
  strict.strict = true;
  EXPECT_EQ(error_of([&] { read_orientation_log(f.path(), strict); }),
            f.path() +
                ", line 4: the time of line 4 repeats line 3's (0.5 s after the first sample); "
                "strict: a repeated time is an error");
}

struct BadCase {
  const char* name;
  LogFormat format;
  std::string text;
  std::string message;  // after "FILE"
};

TEST(OrientationLog, EveryKindOfBadFileGetsOneLine) {
  const std::string euroc_head =
      "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z "
      "[]\n";
  const std::vector<BadCase> cases = {
      {"short", LogFormat::Tum, "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n",
       ", line 2: expected 8 values (timestamp tx ty tz qx qy qz qw), got 7"},
      {"word", LogFormat::Tum, "0 0 0 0 0 0 0 1\n1 0 zero 0 0 0 0 1\n",
       ", line 2: ty \"zero\" is not a number"},
      {"nan", LogFormat::Tum, "0 0 0 0 0 0 0 1\n1 0 0 0 nan 0 0 1\n",
       ", line 2: qx is NaN; every value must be finite"},
      {"inf", LogFormat::Tum, "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 -inf\n",
       ", line 2: qw \"-inf\" is infinite; every value must be finite"},
      {"huge", LogFormat::Tum, "0 0 0 1e999 0 0 0 1\n", ", line 1: tz \"1e999\" is infinite"},
      {"norm", LogFormat::Tum, "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1.02\n",
       ", line 2: the quaternion [w, x, y, z] = [1.02, 0, 0, 0] has norm 1.02; a rotation needs | "
       "|q| - 1 | <= 0.01"},
      {"backwards", LogFormat::Tum, "0 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n",
       ", line 3: time goes backwards: 1 s after the first sample, before line 2's 2 s (a log's "
       "times must increase)"},
      {"empty", LogFormat::Tum, "# only a comment\n\n", " holds no sample: an empty file?"},
      {"nul", LogFormat::Tum, std::string("0 0 0 0 0 0 0 1\n\x01\x00\x02\n", 19),
       ", line 2: a NUL byte: this is a binary file, not a text log"},
      {"utf8", LogFormat::Tum, "0 0 0 0 0 0 0 1\n\xff\xfe 0\n",
       ", line 2: not valid UTF-8 (byte \\xff at column 1): a binary file?"},
      {"mirror", LogFormat::Kitti, "1 0 0 0 0 1 0 0 0 0 -1 0\n",
       ", line 1: the matrix is not a rotation: ||R^T R - I||_F = 0, det = -1 (needs ||R^T R - "
       "I||_F <= 1e-04 and det > 0)"},
      {"skew", LogFormat::Kitti, "1 0 0 0 0 1 0 0 0 0.01 1 0\n",
       ", line 1: the matrix is not a rotation: ||R^T R - I||_F = 0.01"},
      {"euroc_header", LogFormat::Euroc,
       "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_x [],q_RS_y [],q_RS_z []\n",
       ", line 1: the header has no column \"q_RS_w\""},
      {"euroc_time", LogFormat::Euroc, euroc_head + "12.5,0,0,0,1,0,0,0\n",
       ", line 2: the timestamp \"12.5\" is not an integer number of nanoseconds"},
      {"euroc_columns", LogFormat::Euroc, euroc_head + "12,0,0,0,1,0,0\n",
       ", line 2: expected 8 columns as in the header, got 7"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempFile f(c.name, c.text);
    LogOptions o = with(c.format);
    o.rate = 1;
    const std::string msg = error_of([&] { read_orientation_log(f.path(), o); });
    EXPECT_TRUE(contains(msg, f.path() + c.message)) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(OrientationLog, LimitsOnLineLengthAndSamples) {
  // A line of 10 MB (no newline at all): refused at the limit, not held.
  const std::string huge(10u << 20, '1');
  TempFile f("huge.txt", "0 0 0 0 0 0 0 1\n" + huge);
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(f.path(), with(LogFormat::Tum)); }),
                       f.path() + ", line 2: the line is longer than 1048576 bytes"));
  TempFile four("four.txt", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n");
  LogOptions o = with(LogFormat::Tum);
  o.max_samples = 3;
  EXPECT_TRUE(contains(error_of([&] { read_orientation_log(four.path(), o); }),
                       ", line 4: more than 3 samples (the limit of a log)"));
  o.max_samples = 4;
  EXPECT_EQ(read_orientation_log(four.path(), o).times.size(), 4u);
}

TEST(OrientationLog, AutoGuessesByExtensionAndFirstLineButNoQuaternionOrder) {
  TempFile tum("g.txt", "# c\n0 0 0 0 0 0 0 1\n");
  TempFile kitti("g2.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  TempFile csv("g.csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n");
  TempFile euroc("g3.csv", "#timestamp [ns],q_RS_w []\n");
  TempFile jsonl("g.jsonl", "{\"t\": 0, \"quat\": [1, 0, 0, 0]}\n");
  const LogOptions none;
  EXPECT_EQ(guess_log_format(tum.path(), none), LogFormat::Tum);
  EXPECT_EQ(guess_log_format(kitti.path(), none), LogFormat::Kitti);
  EXPECT_EQ(guess_log_format(euroc.path(), none), LogFormat::Euroc);
  EXPECT_EQ(guess_log_format(jsonl.path(), none), LogFormat::Jsonl);
  EXPECT_TRUE(contains(error_of([&] { guess_log_format(csv.path(), none); }),
                       "a CSV file's quaternion order is not guessed"));
  EXPECT_EQ(
      guess_log_format(csv.path(), with(LogFormat::Csv, R"({"quat": ["qw","qx","qy","qz"]})")),
      LogFormat::Csv);
}

// The readers' number parsing (a fast path for plain decimals) gives what std::from_chars gives,
// for decimals of every length, and the text the fast path leaves to it.
TEST(OrientationLog, NumbersAreReadAsFromCharsReadsThem) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> digits(1, 22), point(0, 22), sign(0, 2);
  for (int k = 0; k < 200000; ++k) {
    std::string s = sign(rng) == 0 ? "-" : sign(rng) == 1 ? "+" : "";
    const int n = digits(rng), p = point(rng);
    for (int d = 0; d < n; ++d) {
      if (d == p && d > 0) s += '.';
      s += static_cast<char>('0' + rng() % 10);
    }
    const std::string_view digits_only = s[0] == '+' ? std::string_view(s).substr(1) : s;
    double want = 0;
    std::from_chars(digits_only.data(), digits_only.data() + digits_only.size(), want);
    ASSERT_EQ(log::number(s, "f", 1, "v"), want) << s;
  }
  for (const char* s : {"1e3", "-2.5E-3", "0x1p3", ".5", "5.", "123456789012345678901234.5"}) {
    double want = 0;
    const auto res = std::from_chars(s, s + std::strlen(s), want);
    if (res.ec == std::errc() && res.ptr == s + std::strlen(s))
      EXPECT_EQ(log::number(s, "f", 1, "v"), want) << s;
    else
      EXPECT_TRUE(contains(error_of([&] { log::number(s, "f", 1, "v"); }), "is not a number")) << s;
  }
  // Times with the same number of decimals differ by the correctly rounded difference.
  const log::Time a = log::time("1305031098.6659", "f", 1, "t");
  const log::Time b = log::time("1305031098.6758", "f", 2, "t");
  EXPECT_EQ(b.minus(a), 0.0099);
  EXPECT_EQ(log::time("-3.25", "f", 1, "t").minus(log::time("1.5", "f", 1, "t")), -4.75);
  EXPECT_EQ(log::time("2", "f", 1, "t").minus(log::time("0.75", "f", 1, "t")), 1.25);
}

// The real TUM RGB-D log beside the project (../shared/data): read whole.
TEST(OrientationLog, RealTumLogReadsWhole) {
  const std::string path =
      std::string(ROTVIZ_SOURCE_DIR) + "/../shared/data/tum-fr1-xyz-groundtruth.txt";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " is absent";
  const OrientationLog log = read_orientation_log(path, with(LogFormat::Tum));
  EXPECT_EQ(log.times.size(), 3000u);
  EXPECT_EQ(log.lines.front(), 4);
  EXPECT_DOUBLE_EQ(log.t0, 1305031098.6659);
  EXPECT_NEAR(log.times[1], 0.0099, 1e-15);
  EXPECT_GT(log.times.back(), 29.0);
  EXPECT_LT(log.times.back(), 31.0);
  for (std::size_t i = 1; i < log.times.size(); ++i) {
    const so3::Quaternion& a = log.rotations[i - 1];
    const so3::Quaternion& b = log.rotations[i];
    EXPECT_GE(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z, 0.0);
  }
}

}  // namespace
}  // namespace rotviz::scene
