// Accuracy of rotviz's conversions beside Eigen's, against long-double references (x87 80-bit,
// 64-bit mantissa: ~3 more digits than double). Inputs: uniformly random rotations and the
// adversarial sets (angles near 0 and pi, Euler middle angles near the singularities).
// Euler results use the default singularity tolerance (1e-8: a singular answer snaps the middle
// angle, so its error is up to the tolerance by design) and, beside, tolerance 0.
// Errors:
//   quat -> matrix, axis-angle -> matrix: max |entry - exact entry of the same input|;
//   matrix -> quat, matrix -> axis-angle: distance to the exact answer for the long-double
//     rotation the double matrix was rounded from (q and -q, u and -u at pi are equal);
//   matrix -> Euler: geodesic angle between R(angles) (in long double) and R, the reconstruction
//     error, since individual angles are ill-conditioned near singularities; plus the middle
//     angle error, which is always well-conditioned.
#include "so3/axis_angle.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace so3 = rotviz::so3;
using LD = long double;
using M3L = Eigen::Matrix<LD, 3, 3>;
using V3L = Eigen::Matrix<LD, 3, 1>;
using V4L = Eigen::Matrix<LD, 4, 1>;

namespace {

const LD kPiL = 3.141592653589793238462643383279502884L;

M3L quat_matrix(const V4L& q) {  // q unit [w, x, y, z]
  const LD w = q[0], x = q[1], y = q[2], z = q[3];
  M3L R;
  R << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return R;
}

M3L rot_l(int axis, LD a) {
  const LD c = std::cos(a), s = std::sin(a);
  M3L R = M3L::Identity();
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  R(p, p) = c;
  R(q, q) = c;
  R(q, p) = s;
  R(p, q) = -s;
  return R;
}

LD angle_l(const M3L& R) {  // geodesic angle, long double
  const V3L v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(v.norm() / 2, (R.trace() - 1) / 2);
}

struct Case {
  V4L q;  // exact unit quaternion (long double)
};

std::vector<Case> cases(std::mt19937_64& rng, bool adversarial) {
  std::vector<Case> out;
  std::normal_distribution<double> g;
  if (!adversarial) {
    for (int i = 0; i < 100000; ++i) {
      V4L q(g(rng), g(rng), g(rng), g(rng));
      out.push_back({q / q.norm()});
    }
    return out;
  }
  std::vector<LD> angles = {0};
  for (int e = -15; e <= -6; ++e) {
    angles.push_back(std::pow(10.0L, e));
    angles.push_back(kPiL - std::pow(10.0L, e));
  }
  angles.push_back(kPiL);
  for (int i = 0; i < 200; ++i) {
    V3L u(g(rng), g(rng), g(rng));
    if (i < 3) u = V3L::Unit(i);
    u /= u.norm();
    for (LD a : angles) {
      V4L q;
      q << std::cos(a / 2), std::sin(a / 2) * u;
      out.push_back({q});
    }
  }
  return out;
}

struct Max {
  double rv = 0, ei = 0, rv0 = -1;
  void add(LD r, LD e) {
    rv = std::max(rv, double(r));
    ei = std::max(ei, double(e));
  }
  void add_tol0(LD r) { rv0 = std::max(rv0, double(r)); }
};

void print(const char* what, const Max& m) {
  std::printf("  %-34s rotviz %9.3g   Eigen %9.3g", what, m.rv, m.ei);
  if (m.rv0 >= 0) std::printf("   rotviz with tolerance 0: %9.3g", m.rv0);
  std::printf("\n");
}

void run(const char* title, const std::vector<Case>& cs) {
  std::printf("%s (%zu rotations)\n", title, cs.size());
  Max q2m, m2q, aa2m, m2aa;
  for (const Case& c : cs) {
    // Double inputs rounded from the exact rotation.
    const so3::Quaternion qd{double(c.q[0]), double(c.q[1]), double(c.q[2]), double(c.q[3])};
    const so3::Quaternion qn = so3::normalize(qd);
    const Eigen::Quaterniond eq(qn.w, qn.x, qn.y, qn.z);
    const V4L qn_l(qn.w, qn.x, qn.y, qn.z);
    const M3L R_of_qn = quat_matrix(qn_l / qn_l.norm());
    q2m.add((so3::to_matrix(qn).cast<LD>() - R_of_qn).cwiseAbs().maxCoeff(),
            (eq.toRotationMatrix().cast<LD>() - R_of_qn).cwiseAbs().maxCoeff());

    const M3L R_exact = quat_matrix(c.q);
    const Eigen::Matrix3d R = R_exact.cast<double>();
    auto qerr = [&](const V4L& q) { return std::min((q - c.q).norm(), (q + c.q).norm()); };
    const so3::Quaternion ours = so3::from_matrix(R);
    const Eigen::Quaterniond theirs(R);
    m2q.add(qerr(V4L(ours.w, ours.x, ours.y, ours.z)),
            qerr(V4L(theirs.w(), theirs.x(), theirs.y(), theirs.z())));

    // axis-angle -> matrix from the double axis and angle of the exact rotation.
    const LD vn = c.q.tail<3>().norm();
    if (vn > 0) {
      const V3L u_l = c.q.tail<3>() / vn;
      const Eigen::Vector3d u = u_l.cast<double>().normalized();
      const double a = double(2 * std::atan2(vn, c.q[0]));
      const V3L ul = u.cast<LD>() / u.cast<LD>().norm();
      V4L qa;
      qa << std::cos(LD(a) / 2), std::sin(LD(a) / 2) * ul;
      const M3L Ra = quat_matrix(qa);
      aa2m.add((so3::rot(u, a).cast<LD>() - Ra).cwiseAbs().maxCoeff(),
               (Eigen::AngleAxisd(a, u).toRotationMatrix().cast<LD>() - Ra).cwiseAbs().maxCoeff());
    }
    // matrix -> axis-angle: rotation-vector error (u and -u are equal at pi).
    {
      V3L r_exact = V3L::Zero();
      if (vn > 0)
        r_exact =
            c.q.tail<3>() / vn * (2 * std::atan2(vn, std::abs(c.q[0]))) * (c.q[0] < 0 ? -1 : 1);
      auto rerr = [&](const V3L& r) {
        LD e = (r - r_exact).norm();
        if (r_exact.norm() > kPiL - 1e-6L) e = std::min(e, (r + r_exact).norm());
        return e;
      };
      const so3::AxisAngle aa = so3::to_axis_angle(R);
      const V3L r_ours = aa.axis ? V3L(aa.axis->cast<LD>() * LD(aa.angle)) : V3L::Zero();
      const Eigen::AngleAxisd ea(R);
      const V3L r_eig = ea.axis().cast<LD>() * LD(ea.angle());
      m2aa.add(rerr(r_ours), rerr(r_eig));
    }
  }
  print("quat -> matrix (max entry error)", q2m);
  print("matrix -> quat (|q - q_exact|)", m2q);
  print("axis-angle -> matrix (entry error)", aa2m);
  print("matrix -> axis-angle (rotvec err)", m2aa);
}

void run_euler(const char* title, bool adversarial) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  struct Seq {
    const char* name;
    int a0, a1, a2;
  };
  for (const Seq& s : {Seq{"ZYZ", 2, 1, 2}, Seq{"XYZ", 0, 1, 2}}) {
    const so3::Sequence seq = so3::parse_sequence(s.name);
    const bool proper = seq.proper();
    Max rec, mid;
    long n = 0;
    for (int i = 0; i < (adversarial ? 200 : 100000); ++i) {
      std::vector<LD> mids;
      if (!adversarial) {
        mids.push_back(proper ? LD(std::abs(u(rng))) : LD(u(rng) / 2));
      } else {
        const LD sing = proper ? (i % 2 ? kPiL : 0) : (i % 2 ? kPiL / 2 : -kPiL / 2);
        const LD inward = sing > 0 ? -1 : 1;
        mids.push_back(sing);
        for (int e = -15; e <= -3; ++e) mids.push_back(sing + inward * std::pow(10.0L, e));
      }
      for (LD b : mids) {
        const LD a = u(rng), c = u(rng);
        const M3L R_exact = rot_l(s.a0, a) * rot_l(s.a1, b) * rot_l(s.a2, c);
        const Eigen::Matrix3d R = R_exact.cast<double>();
        const Eigen::Vector3d ours = so3::matrix_to_euler(R, seq).canonical;
        const Eigen::Vector3d theirs = R.eulerAngles(s.a0, s.a1, s.a2);
        auto recon = [&](const Eigen::Vector3d& e) {
          const M3L Re = rot_l(s.a0, e[0]) * rot_l(s.a1, e[1]) * rot_l(s.a2, e[2]);
          return angle_l(Re.transpose() * R_exact);
        };
        rec.add(recon(ours), recon(theirs));
        const Eigen::Vector3d ours0 = so3::matrix_to_euler(R, seq, 0.0).canonical;
        rec.add_tol0(recon(ours0));
        // Middle angle: Eigen's range differs (first angle in [0, pi]); compare |b| for proper
        // sequences and b up to the branch b -> pi - b for Tait-Bryan ones.
        auto mid_err = [&](double e) {
          LD d = std::abs(LD(e) - b);
          if (proper)
            d = std::min(d, std::abs(-LD(e) - b));
          else
            d = std::min(d, std::abs((b >= 0 ? kPiL : -kPiL) - LD(e) - b));
          return d;
        };
        mid.add(mid_err(ours[1]), mid_err(theirs[1]));
        mid.add_tol0(mid_err(ours0[1]));
        ++n;
      }
    }
    std::printf("%s Euler %s (%ld rotations)\n", title, s.name, n);
    print("matrix -> Euler, reconstruction", rec);
    print("matrix -> Euler, middle angle", mid);
  }
}

}  // namespace

int main() {
  std::mt19937_64 rng(2);
  std::printf(
      "Max errors (radians or unitless), rotviz vs Eigen %d.%d.%d, long-double "
      "references\n",
      EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  run("Uniformly random", cases(rng, false));
  run("Angles 0, 1e-15..1e-6, pi - 1e-15..1e-6, pi", cases(rng, true));
  run_euler("Random", false);
  run_euler("Middle angle 0, 1e-15..1e-3 from singular:", true);
  return 0;
}
