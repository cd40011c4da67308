// Viscosity of seawater: (T, S) => dynamic viscosity, and kinematic viscosity at a density.
//
// Reference:
//   [SLZ10] Sharqawy, M. H., J. H. Lienhard V and S. M. Zubair, 2010: Thermophysical properties
//           of seawater: a review of existing correlations and data. Desalination and Water
//           Treatment 16, 354-380. Eq. 22 (seawater, a fit to Fabuss et al. 1969, Isdale et
//           al. 1972 and Millero 1974) and eq. 23 (pure water, a fit to the IAPWS 2008 release
//           on the viscosity of ordinary water substance); valid 0-180 degC, 0-150 g/kg at
//           0.1 MPa, accuracy +-1.5 %. The coefficients are those of the authors' MIT seawater
//           library (SW_Viscosity).
// No pressure dependence: over 0-200 dbar the viscosity of water changes by under 0.1 %.
#pragma once

namespace glidekit::ocean {

/// (SA g/kg, t degC) => dynamic viscosity of seawater mu_sw, Pa s [SLZ10 eqs. 22-23]:
///   mu_w = 4.2844e-5 + 1/(0.157 (t + 64.993)^2 - 91.296),
///   mu_sw = mu_w (1 + A S + B S^2), S in kg/kg,
///   A = 1.541 + 1.998e-2 t - 9.52e-5 t^2, B = 7.974 - 7.561e-2 t + 4.724e-4 t^2.
/// Allocation-free, no pow/log: it runs in the dynamics step.
double dynamic_viscosity(double SA_g_kg, double t_c) noexcept;

/// (SP, t, rho) => kinematic viscosity nu = mu_sw(SA, t) / rho, m^2/s, with SA = SR = uPS SP
/// (seawater.hpp, sa_from_sp) and rho the in-situ density the caller already has.
double kinematic_viscosity(double SP_psu, double t_c, double rho_kg_m3) noexcept;

}  // namespace glidekit::ocean
