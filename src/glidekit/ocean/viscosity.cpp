// Seawater viscosity, Sharqawy, Lienhard & Zubair 2010, eqs. 22-23 (header).
#include "glidekit/ocean/viscosity.hpp"

#include "glidekit/ocean/seawater.hpp"

namespace glidekit::ocean {

double dynamic_viscosity(double SA_g_kg, double t_c) noexcept {
  // [SLZ10] eq. 23 (pure water) with the library's full-precision coefficients a1..a4.
  constexpr double a1 = 1.5700386464e-01, a2 = 6.4992620050e+01, a3 = -9.1296496657e+01,
                   a4 = 4.2844324477e-05;
  // [SLZ10] eq. 22 (seawater), a5..a10.
  constexpr double a5 = 1.5409136040e+00, a6 = 1.9981117208e-02, a7 = -9.5203865864e-05,
                   a8 = 7.9739318223e+00, a9 = -7.5614568881e-02, a10 = 4.7237011074e-04;
  const double t = t_c;
  const double s = 1e-3 * SA_g_kg;  // kg/kg
  const double tp = t + a2;
  const double mu_w = a4 + 1.0 / (a1 * tp * tp + a3);
  const double A = a5 + (a6 + a7 * t) * t;
  const double B = a8 + (a9 + a10 * t) * t;
  return mu_w * (1.0 + (A + B * s) * s);
}

double kinematic_viscosity(double SP_psu, double t_c, double rho_kg_m3) noexcept {
  return dynamic_viscosity(sa_from_sp(SP_psu), t_c) / rho_kg_m3;
}

}  // namespace glidekit::ocean
