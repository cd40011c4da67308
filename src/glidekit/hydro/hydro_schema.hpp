// Schema of `vehicle.hydro`: which hydrodynamic model a vehicle uses and its parameters.
//
//   model: prestero | coefficients | lift-drag
//
// prestero      coefficients estimated from the vehicle's geometry (hydro/prestero.hpp) at
//               rho_ref; any coefficient named as in coefficients.hpp (X_uu, Z_uw, M_uw, ...)
//               given beside `model` replaces the estimate (a Prestero-style total, SI, at
//               rho_ref). The axial drag is the drag build-up of hydro/drag_buildup.hpp
//               (ITTC-1957 friction at the local Reynolds number, Hoerner form factor,
//               profile and induced drag of the surfaces, the vehicle's `appendages:`), not a
//               constant X_uu; a given X_uu replaces the build-up's hull and profile parts.
//               span_efficiency (0..1, default 0.8): e of the induced drag.
// coefficients  the set given directly, Prestero-style totals (coefficients.hpp), SI units:
//               required: the added masses X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot
//               (each <= 0, Prestero's sign); the couplings Y_rdot = N_vdot and
//               Z_qdot = M_wdot default to 0 (give either or both; M_A must be symmetric).
//               A missing cross term that has an added-mass part (X_wq, X_qq, X_vr, X_rr,
//               Y_ur, Y_wp, Y_pq, Z_uq, Z_vp, Z_rp, M_uw, M_uq, M_vp, M_rp, N_uv, N_ur, N_wp,
//               N_pq) defaults to that Kirchhoff part (nothing beyond the added mass: e.g.
//               M_uw = -(Z_wdot - X_udot), no body lift); every other missing coefficient is 0.
//               reference_density_kg_m3: the density the values hold at (default rho_ref).
// lift-drag     the wind-frame model of hydro/lift_drag_model.hpp: K_L, K_D0, K_D, K_M and
//               added_mass_kg [m_f1, m_f2, m_f3] required; K_L0, K_M0, K_Omega (one value
//               for p, q, r) or K_Omega_p / K_Omega_q / K_Omega_r, and added_inertia_kg_m2
//               [J_f1, J_f2, J_f3] default 0; the lateral-directional and large-angle terms
//               K_beta, K_MR, K_MY, the rudder K_Y_dr, K_K_dr, K_N_dr, the quadratic
//               rotational damping K_Omega2_p/q/r and the crossflow K_cf_v, K_cf_w, K_Mcf_w,
//               K_Ncf_v default to the vehicle's geometric estimate (Prestero's method, the
//               Munk parts excluded; hydro_schema.cpp), stall_deg 15 and stall_width_deg 10;
//               reference_density_kg_m3 as above.
#pragma once

#include <memory>

#include "glidekit/core/config.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::hydro {

/// (vehicle.hydro, vehicle, rho_ref) => the model. Throws InputError naming the key.
std::shared_ptr<const HydroModel> read_hydro_model(cfg::Reader& hydro, const vehicle::Vehicle& v,
                                                   double rho_ref_kg_m3);

}  // namespace glidekit::hydro
