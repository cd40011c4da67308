// Elementary functions for the right-hand side's hot path, exact to rounding where they take
// their fast branch and the C library's call elsewhere.
//
// atan2_near_axis(y, x): the flow angles of a glider (angle of attack, sideslip) are a few
// degrees, where atan(t), t = y / x, is its odd Taylor series
//   atan t = sum_k (-1)^k t^(2k+1) / (2k+1)       (|t| <= 1; Abramowitz & Stegun 1964, 4.4.42)
// For |t| <= 1/4 the series cut after the t^25 term has a truncation error below
// t^27 / 27 <= 2^-52 |t| / 27 < 2^-56 |t|, under a sixteenth of an ulp; the Horner
// evaluation adds about one ulp, the division y / x half an ulp. So the result is within
// two ulps of the correctly rounded atan2 (tests/core/test_fast_math.cpp checks it against
// std::atan2). Outside |y| <= x / 4 (angles beyond 14 deg, x <= 0, NaN) it is std::atan2.
#pragma once

#include <cmath>

namespace glidekit {

inline double atan2_near_axis(double y, double x) noexcept {
  if (!(x > 0.0 && std::abs(y) <= 0.25 * x)) return std::atan2(y, x);
  const double t = y / x;
  const double t2 = t * t;
  // Horner in t^2 of 1 - t^2/3 + t^4/5 - ... - t^22/23 + t^24/25 (13 terms, A&S 4.4.42).
  double p = 1.0 / 25.0;
  p = -1.0 / 23.0 + t2 * p;
  p = 1.0 / 21.0 + t2 * p;
  p = -1.0 / 19.0 + t2 * p;
  p = 1.0 / 17.0 + t2 * p;
  p = -1.0 / 15.0 + t2 * p;
  p = 1.0 / 13.0 + t2 * p;
  p = -1.0 / 11.0 + t2 * p;
  p = 1.0 / 9.0 + t2 * p;
  p = -1.0 / 7.0 + t2 * p;
  p = 1.0 / 5.0 + t2 * p;
  p = -1.0 / 3.0 + t2 * p;
  return t * (1.0 + t2 * p);  // t (1 + ...): keeps the sign of t = -0
}

inline double exp_near_zero(double x) noexcept {
  if (!(std::abs(x) <= 0.03125)) return std::exp(x);
  // 1 + x (1 + x/2 (1 + x/3 (... (1 + x/8)))): the series sum_k x^k / k!, k <= 8 (Abramowitz
  // & Stegun 1964, 4.2.1); for |x| <= 1/32 the first term left out, x^9 / 9! < 1e-19, is under
  // a thousandth of an ulp of the result (about 1).
  double p = 1.0 + x * (1.0 / 8.0);
  p = 1.0 + x * (1.0 / 7.0) * p;
  p = 1.0 + x * (1.0 / 6.0) * p;
  p = 1.0 + x * (1.0 / 5.0) * p;
  p = 1.0 + x * (1.0 / 4.0) * p;
  p = 1.0 + x * (1.0 / 3.0) * p;
  p = 1.0 + x * 0.5 * p;
  return 1.0 + x * p;
}

}  // namespace glidekit
