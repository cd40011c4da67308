// dynamics::Data: preallocated scratch written by the stages (MuJoCo's mjData). Fixed-size
// Eigen only, so a right-hand-side evaluation allocates nothing. Grouped by the stage that
// writes each field; each field names its symbol in Fossen (2021).
#pragma once

#include <cstdint>
#include <limits>

#include "glidekit/core/types.hpp"
#include "glidekit/dynamics/state.hpp"
#include "glidekit/ocean/profile.hpp"

namespace glidekit::dynamics {

struct Data {
  // environment: (t, p_n) => water, current
  ocean::WaterProperties water;     // T, S, p, rho at the body origin's depth
  Vector3 v_c_n = Vector3::Zero();  // current velocity, NED, m/s

  // kinematics: (q, nu, v_c) => R, nu_c, nu_r, eta_dot
  Matrix3 R = Matrix3::Identity();  // R(q), body -> NED (eq. 2.72)
  Vector6 nu = Vector6::Zero();     // velocity over ground, body frame
  Vector6 nu_c = Vector6::Zero();   // current in body frame [R^T v_c^n; 0] (eq. 10.3)
  Vector6 nu_r = Vector6::Zero();   // nu - nu_c (eq. 10.3)
  Vector3 p_dot = Vector3::Zero();  // R(q) nu_1 (eq. 2.83, upper block of J_q)
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  // T(q) omega (eq. 2.83), (w, x, y, z)

  // mass_matrix: (inputs, rho) => r_g, I_b, M_RB, M_A, M
  double m = 0;                    // total mass, kg
  Vector3 r_mm = Vector3::Zero();  // moving-mass CG, body frame
  Vector3 r_g = Vector3::Zero();   // CG of the whole vehicle, body frame
  Matrix3 I_b = Matrix3::Zero();   // inertia about the body origin CO
  Matrix6 M_RB = Matrix6::Zero();  // eq. 3.44
  Matrix6 M_A = Matrix6::Zero();   // eq. 6.53
  Matrix6 M = Matrix6::Zero();     // M_RB + M_A

  // mass_matrix's cache, keyed on (model, moving-mass travel and roll): while the moving mass
  // does not move, r_mm, r_g, I_b and M_RB above are still those of the key and are not
  // recomputed; after 48 evaluations at the same key (mass_matrix.cpp), M(rho)^-1 is the
  // factorisation below, built once, instead of a fresh block solve at every evaluation.
  struct MassCache {
    const void* model = nullptr;  // the Model the key belongs to (its address and id)
    std::uint64_t model_id = 0;
    double x_m = std::numeric_limits<double>::quiet_NaN();       // key: moving-mass travel, m
    double roll_rad = std::numeric_limits<double>::quiet_NaN();  // key: its roll, rad
    bool factored = false;  // W and lambda below belong to the key
    // M(rho) = M_RB + rho M_A' = L V (I + rho Lambda) V^T L^T with M_RB = L L^T and
    // L^-1 M_A' L^-T = V Lambda V^T, so M(rho)^-1 = W diag(1 / (1 + rho lambda)) W^T,
    // W = L^-T V: exact for every density, two 6x6 products per evaluation.
    Matrix6 W = Matrix6::Zero();
    Vector6 lambda = Vector6::Zero();
    int evaluations = 0;           // at this key so far (factorised after kFactoriseAfter)
    long long factorisations = 0;  // how many times W was built (tests, benchmarks)
  };
  MassCache mass_cache;
  bool mass_factored = false;  // this evaluation solves with mass_cache.W (acceleration)

  // coriolis: (M_RB, M_A, nu_r) => C_RB(nu_r) nu_r, C_A(nu_r) nu_r
  Vector6 C_RB_nu_r = Vector6::Zero();  // eq. 3.60 (linear-velocity-independent form)
  Vector6 C_A_nu_r = Vector6::Zero();   // eq. 6.43

  // hydrostatics: (R, water, inputs) => V, W, B, g(eta)
  double V_hull_m3 = 0;             // V_hull(p, T)
  double V_engine_m3 = 0;           // engine displaced-volume offset
  double W_n = 0;                   // weight m g
  double B_n = 0;                   // buoyancy rho g (V_hull + V_engine)
  Vector6 g_eta = Vector6::Zero();  // eq. 4.6 (restoring forces, left-hand side)

  // forces: (nu_r, rho, inputs) => tau
  Vector6 tau_hydro = Vector6::Zero();   // HydroModel::forces: damping, lift, fins
  Vector6 tau_thrust = Vector6::Zero();  // thruster force and moment about CO
  Vector6 tau = Vector6::Zero();         // sum of the right-hand-side forces

  // acceleration: M nu_r_dot = tau - C_RB nu_r - C_A nu_r - g(eta) (eq. 10.12 form)
  Vector6 nu_r_dot = Vector6::Zero();
  Vector6 nu_c_dot = Vector6::Zero();  // [-omega x v_c^b; 0] (current constant in NED)
  Vector6 nu_dot = Vector6::Zero();    // nu_r_dot + nu_c_dot
};

}  // namespace glidekit::dynamics
