// Google Benchmark: each rotviz conversion beside Eigen's own (AngleAxis <-> matrix,
// Quaternion <-> matrix, eulerAngles). Inputs are 1024 uniformly random rotations, cycled, so
// that nothing is constant-folded. Accuracy side by side is printed by so3_accuracy.
#include "so3/axis_angle.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include <random>
#include <vector>

namespace so3 = rotviz::so3;

namespace {

constexpr size_t kN = 1024;

struct Inputs {
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Quaterniond> eq;
  std::vector<so3::Quaternion> q;
  std::vector<Eigen::Vector3d> axis;
  std::vector<double> angle;
  std::vector<Eigen::Vector3d> euler;
  Inputs() {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (size_t i = 0; i < kN; ++i) {
      R.push_back(so3::random_rotation(rng));
      q.push_back(so3::from_matrix(R.back()));
      eq.emplace_back(q.back().w, q.back().x, q.back().y, q.back().z);
      const so3::AxisAngle aa = so3::to_axis_angle(q.back());
      axis.push_back(*aa.axis);
      angle.push_back(aa.angle);
      euler.emplace_back(u(rng), 0.5 * u(rng) + 1.6, u(rng));
    }
  }
};

const Inputs& in() {
  static const Inputs data;
  return data;
}

// --- axis-angle -> matrix ----------------------------------------------------------------------
void rotviz_axis_angle_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::rot(in().axis[i], in().angle[i]));
    i = (i + 1) % kN;
  }
}
void eigen_axis_angle_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(Eigen::AngleAxisd(in().angle[i], in().axis[i]).toRotationMatrix());
    i = (i + 1) % kN;
  }
}
// --- rotation vector -> matrix (exp) -----------------------------------------------------------
void rotviz_exp(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::exp(in().angle[i] * in().axis[i]));
    i = (i + 1) % kN;
  }
}
void eigen_rotvec_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const Eigen::Vector3d w = in().angle[i] * in().axis[i];
    const double n = w.norm();
    benchmark::DoNotOptimize(Eigen::AngleAxisd(n, w / n).toRotationMatrix());
    i = (i + 1) % kN;
  }
}
// --- matrix -> axis-angle ----------------------------------------------------------------------
void rotviz_matrix_to_axis_angle(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::to_axis_angle(in().R[i]));
    i = (i + 1) % kN;
  }
}
void eigen_matrix_to_axis_angle(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(Eigen::AngleAxisd(in().R[i]));
    i = (i + 1) % kN;
  }
}
// --- matrix -> rotation vector (log) -----------------------------------------------------------
void rotviz_log(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::log(in().R[i]));
    i = (i + 1) % kN;
  }
}
void eigen_matrix_to_rotvec(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const Eigen::AngleAxisd aa(in().R[i]);
    benchmark::DoNotOptimize(Eigen::Vector3d(aa.angle() * aa.axis()));
    i = (i + 1) % kN;
  }
}
// --- quaternion <-> matrix ---------------------------------------------------------------------
void rotviz_quat_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::to_matrix(in().q[i]));
    i = (i + 1) % kN;
  }
}
void eigen_quat_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(in().eq[i].toRotationMatrix());
    i = (i + 1) % kN;
  }
}
void rotviz_matrix_to_quat(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::from_matrix(in().R[i]));
    i = (i + 1) % kN;
  }
}
void eigen_matrix_to_quat(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(Eigen::Quaterniond(in().R[i]));
    i = (i + 1) % kN;
  }
}
// --- matrix -> Euler (ZYZ and XYZ intrinsic) ---------------------------------------------------
// rotviz returns more than Eigen: both branches, the singular flag and family, the distance.
template <int A0, int A1, int A2>
void rotviz_matrix_to_euler(benchmark::State& st) {
  so3::Sequence s;
  s.axes = {A0, A1, A2};
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::matrix_to_euler(in().R[i], s));
    i = (i + 1) % kN;
  }
}
template <int A0, int A1, int A2>
void eigen_euler_angles(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(in().R[i].eulerAngles(A0, A1, A2));
    i = (i + 1) % kN;
  }
}
// --- Euler -> matrix ---------------------------------------------------------------------------
void rotviz_euler_to_matrix(benchmark::State& st) {
  const so3::Sequence s = so3::parse_sequence("ZYZ");
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(so3::euler_to_matrix(in().euler[i], s));
    i = (i + 1) % kN;
  }
}
void eigen_euler_to_matrix(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const Eigen::Vector3d& a = in().euler[i];
    benchmark::DoNotOptimize(Eigen::Matrix3d((Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
                                              Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                                              Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
                                                 .toRotationMatrix()));
    i = (i + 1) % kN;
  }
}

}  // namespace

BENCHMARK(rotviz_axis_angle_to_matrix);
BENCHMARK(eigen_axis_angle_to_matrix);
BENCHMARK(rotviz_exp);
BENCHMARK(eigen_rotvec_to_matrix);
BENCHMARK(rotviz_matrix_to_axis_angle);
BENCHMARK(eigen_matrix_to_axis_angle);
BENCHMARK(rotviz_log);
BENCHMARK(eigen_matrix_to_rotvec);
BENCHMARK(rotviz_quat_to_matrix);
BENCHMARK(eigen_quat_to_matrix);
BENCHMARK(rotviz_matrix_to_quat);
BENCHMARK(eigen_matrix_to_quat);
BENCHMARK(rotviz_matrix_to_euler<2, 1, 2>)->Name("rotviz_matrix_to_euler_ZYZ");
BENCHMARK(eigen_euler_angles<2, 1, 2>)->Name("eigen_euler_angles_ZYZ");
BENCHMARK(rotviz_matrix_to_euler<0, 1, 2>)->Name("rotviz_matrix_to_euler_XYZ");
BENCHMARK(eigen_euler_angles<0, 1, 2>)->Name("eigen_euler_angles_XYZ");
BENCHMARK(rotviz_euler_to_matrix);
BENCHMARK(eigen_euler_to_matrix);

BENCHMARK_MAIN();
