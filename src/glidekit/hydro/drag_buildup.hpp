// Axial drag build-up of a vehicle, per component, at the local speed and viscosity.
//
// (vehicle, options) => DragBuildup; (nu_r, rho, nu) => the drag force and moment, and each
// component's share. One function, forces(), serves the dynamics (through CoefficientModel)
// and the `glidekit hydro` breakdown, so the two cannot disagree.
//
// Components and equations (q = 1/2 rho u|u|, V = |(u, v, w)|, every force along -x):
//   hull      D = q C_f(Re_l) k S_w, Re_l = V l / nu,
//             k = 1 + 1.5 (d/l)^1.5 + 7 (d/l)^3 (Hoerner 1965, ch. 6, eq. 33: a body of
//             revolution's friction plus pressure drag on its wetted area S_w);
//   surface   profile: D = q 2 C_f(Re_c) (1 + 2 t/c + 60 (t/c)^4) S, Re_c = V c / nu, on the
//             planform area S of the panels (Hoerner 1965, ch. 6, eq. 25: a section's friction
//             on both sides with its thickness correction; the same formula Prestero 2001,
//             sec. 4.1 used with a constant C_f);
//             induced: C_Di = C_L^2 / (pi e AR) (lifting-line theory with span efficiency e;
//             e = 0.8 as Merckelbach et al. 2019 use for Slocum), with the lift coefficient of
//             the coefficient model's own lift, C_L = c_La u w_s / V^2 (w_s = w - x_s q for a
//             horizontal surface, v + x_s r for a vertical one: Prestero 2001, sec. 4.6), so
//             D_i = 1/2 rho S c_La^2 / (pi e AR) u^2 w_s^2 / V^2 along -x sign(u): an alpha^2
//             term that vanishes with the lift;
//   appendage D = q (C_D A), the given drag area (antenna mast, thruster housing, CTD...).
// Skin friction: the ITTC-1957 model-ship correlation line C_f = 0.075 / (log10 Re - 2)^2
// (ITTC 1957; e.g. Lewis 1988, Principles of Naval Architecture vol. II, sec. 3.4), held
// at its value at Re_min below Re_min (default 1e4: the line is singular at Re = 100, and a
// body at rest feels no drag anyway). The line is a turbulent correlation; at a wing's chord
// Reynolds number of a few 1e4 it lies above laminar friction (conservative).
// Where the drag acts: the hull's on the axis (no moment); a surface's at its quarter-chord
// point r_s, an appendage's at its position r_a: moment r x (D_x, 0, 0) = (0, z D_x, -y D_x).
// A mast above the axis (z < 0) moving forward (D_x < 0) gets M = z D_x > 0: nose up.
//
// Evaluation cost: one log10 (of V^2/nu^2) per call, whatever the part count; no allocation.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "glidekit/core/types.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::hydro {

struct DragOptions {
  double span_efficiency = 0.8;   // e of C_Di = C_L^2/(pi e AR) (Merckelbach et al. 2019)
  double thickness_ratio = 0.12;  // surfaces' t/c (NACA 0012-like), as PresteroOptions
  double min_reynolds = 1e4;      // C_f held below this Re
  // false: the hull and the surfaces' profile drag are left out (a given X_uu replaces them);
  // the induced drag and the appendages stay.
  bool hull_and_profile = true;
};

/// ITTC-1957 correlation line C_f = 0.075 / (log10 Re - 2)^2.
double ittc1957_cf(double reynolds) noexcept;
/// Hoerner's (1965) form factor of a body of revolution, k = 1 + 1.5 (d/l)^1.5 + 7 (d/l)^3.
double hoerner_form_factor(double diameter_over_length) noexcept;

class DragBuildup {
 public:
  enum class Kind { hull, profile, induced, appendage };
  struct Part {
    std::string name;
    Kind kind = Kind::hull;
    double area_m2 = 0;             // S_w (hull), S (surfaces); C_D A (appendage)
    double length_m = 0;            // Reynolds length: l (hull), mean chord (surfaces)
    double factor = 0;              // k (hull), 2 (1 + 2t/c + 60 (t/c)^4) (profile)
    double induced_k = 0;           // c_La^2 / (pi e AR) (induced)
    bool vertical = false;          // induced: the surface's plane
    Vector3 r_m = Vector3::Zero();  // where the drag acts, body frame
    double log10_length = 0;        // log10(length_m), precomputed
  };

  DragBuildup() = default;  // no drag at all
  DragBuildup(const vehicle::Vehicle& v, const DragOptions& opt = {});

  /// (nu_r, rho, nu) => tau of the drag (surge force and the moments of offset parts).
  /// When `part_x_n` is not null it receives each part's surge force (N, negative opposing
  /// forward motion), parts().size() values, in the order of parts(). noexcept, no allocation.
  Vector6 forces(const Vector6& nu_r, double rho_kg_m3, double nu_m2_s,
                 double* part_x_n = nullptr) const noexcept;

  const std::vector<Part>& parts() const { return parts_; }
  const DragOptions& options() const { return opt_; }
  bool empty() const { return parts_.empty(); }
  double frontal_area_m2() const { return frontal_area_m2_; }

 private:
  // What forces() reads of each part, in the order of parts_, without the name (the loop then
  // walks 48 bytes a part, not a Part's hundred): the products fixed per part precomputed.
  struct Term {
    Kind kind = Kind::hull;
    bool vertical = false;
    double log10_length_m2 = 0;        // log10(length_m) - 2 (ITTC-1957's log10 Re - 2)
    double coefficient = 0;            // factor * area_m2 (hull, profile); area_m2 * induced_k
                                       // (induced); area_m2 (appendage)
    double x_m = 0, y_m = 0, z_m = 0;  // r_m
  };
  std::vector<Part> parts_;
  std::vector<Term> terms_;
  DragOptions opt_;
  double frontal_area_m2_ = 0;
  double log10_min_re_ = 4;
};

/// One component of a breakdown at a straight run at speed U.
struct DragLine {
  std::string name;
  double drag_n = 0;              // opposing the motion, N
  double cd_area_m2 = 0;          // drag / (1/2 rho U^2)
  double cd_on_frontal_area = 0;  // drag / (1/2 rho U^2 A_f)
  double share = 0;               // of the total
};
struct DragBreakdown {
  double speed_m_s = 0, density_kg_m3 = 0, kinematic_viscosity_m2_s = 0;
  double hull_reynolds = 0, frontal_area_m2 = 0;
  std::vector<DragLine> lines;
  double total_n = 0;
  double cd_on_frontal_area = 0;  // total / (1/2 rho U^2 A_f)
};
/// The build-up at nu_r = (U, 0, w, 0, 0, 0) with w = U tan(alpha) (alpha = 0: a straight
/// run), through forces() itself.
DragBreakdown drag_breakdown(const DragBuildup& d, double speed_m_s, double rho_kg_m3,
                             double nu_m2_s, double alpha_rad = 0.0);

}  // namespace glidekit::hydro
