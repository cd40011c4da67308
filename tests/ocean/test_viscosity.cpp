// Seawater viscosity (Sharqawy, Lienhard & Zubair 2010, eqs. 22-23) against published values.
#include <gtest/gtest.h>

#include "glidekit/ocean/seawater.hpp"
#include "glidekit/ocean/viscosity.hpp"

namespace go = glidekit::ocean;

namespace {

TEST(Viscosity, PureWaterMatchesIapws2008) {
  // IAPWS 2008 release on the viscosity of ordinary water substance, at 0.1 MPa:
  // 1.0016 mPa s at 20 degC and 0.8900 mPa s at 25 degC; eq. 23 fits the release to 0.05 %.
  EXPECT_NEAR(go::dynamic_viscosity(0.0, 20.0) / 1.0016e-3, 1.0, 5e-4);
  EXPECT_NEAR(go::dynamic_viscosity(0.0, 25.0) / 0.8900e-3, 1.0, 5e-4);
}

TEST(Viscosity, SeawaterMatchesPublishedTables) {
  // Dorsey (1940), Table 87, as fitted by oce::swViscosity (0.2 % of the table): S = 30 psu,
  // 10 degC: 1.383779e-3 Pa s. Within the correlation's stated 1.5 % (it gives 0.07 % off).
  EXPECT_NEAR(go::dynamic_viscosity(go::sa_from_sp(30.0), 10.0) / 1.383779e-3, 1.0, 0.015);
  // ITTC 7.5-02-01-03 (2011), standard seawater (SA = 35.16504 g/kg) at 15 degC:
  // nu = 1.18831e-6 m^2/s at rho = 1025.9 kg/m^3.
  EXPECT_NEAR(go::kinematic_viscosity(35.0, 15.0, 1025.9) / 1.18831e-6, 1.0, 0.015);
}

TEST(Viscosity, ColdWaterIsMoreViscousAndSaltAddsViscosity) {
  // glider-facts.md: seawater nu ~ 1.0-1.8e-6 m^2/s, warm to cold.
  const double warm = go::kinematic_viscosity(34.0, 25.0, 1022.0);
  const double cold = go::kinematic_viscosity(34.1, 0.5, 1027.5);
  EXPECT_GT(warm, 0.9e-6);
  EXPECT_LT(warm, 1.0e-6);
  EXPECT_GT(cold, 1.75e-6);
  EXPECT_LT(cold, 1.85e-6);
  EXPECT_GT(go::dynamic_viscosity(35.0, 10.0), go::dynamic_viscosity(0.0, 10.0) * 1.05);
}

}  // namespace
