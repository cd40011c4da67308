// Kinematics stage: quaternion attitude, rotation matrix, relative velocity.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::dynamics {

void normalize_quaternion(StateVector& x) noexcept {
  // Fossen 2021, sec. 2.2.2: integrate q_dot = T(q) omega, then renormalize q / |q|.
  const double n = x.segment<4>(kQuat).norm();
  if (n > 0) x.segment<4>(kQuat) /= n;
}

Quaternion quaternion_from_euler(double roll, double pitch, double yaw) noexcept {
  // R = Rz(psi) Ry(theta) Rx(phi) (Fossen 2021, eq. 2.18 zyx order).
  return Quaternion(Eigen::AngleAxisd(yaw, Vector3::UnitZ()) *
                    Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
                    Eigen::AngleAxisd(roll, Vector3::UnitX()));
}

Vector3 euler_from_quaternion(const Quaternion& q) noexcept {
  // From the elements of R(q) (Fossen 2021, eq. 2.86): phi = atan2(R32, R33),
  // theta = -asin(R31), psi = atan2(R21, R11).
  const Matrix3 R = q.normalized().toRotationMatrix();
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(s), std::atan2(R(1, 0), R(0, 0))};
}

void kinematics(const Model& m, Data& d, const StateVector& x) noexcept {
  const double qw = x[kQuat], qx = x[kQuat + 1], qy = x[kQuat + 2], qz = x[kQuat + 3];
  // R(q), body -> NED, for a unit quaternion (Fossen 2021, eq. 2.72).
  d.R = Quaternion(qw, qx, qy, qz).toRotationMatrix();
  d.nu = x.segment<6>(kNu);
  // Current in body frame, irrotational: nu_c = [R^T v_c^n; 0] (eq. 10.3); zero in still water
  // (no current field: environment() set v_c^n = 0, and R^T 0 = 0).
  if (m.current != nullptr)
    d.nu_c.head<3>() = d.R.transpose() * d.v_c_n;
  else
    d.nu_c.head<3>().setZero();
  d.nu_c.tail<3>().setZero();
  d.nu_r = d.nu - d.nu_c;  // eq. 10.3
  // p_dot = R(q) v (eq. 2.83, translational block of J_q(eta)).
  d.p_dot = d.R * d.nu.head<3>();
  // q_dot = T(q) omega (eq. 2.83): eta_dot = -1/2 eps^T w, eps_dot = 1/2 (eta I + S(eps)) w.
  const double p = d.nu[3], q = d.nu[4], r = d.nu[5];
  d.q_dot[0] = -0.5 * (qx * p + qy * q + qz * r);
  d.q_dot[1] = 0.5 * (qw * p + qy * r - qz * q);
  d.q_dot[2] = 0.5 * (qw * q + qz * p - qx * r);
  d.q_dot[3] = 0.5 * (qw * r + qx * q - qy * p);
}

}  // namespace glidekit::dynamics
