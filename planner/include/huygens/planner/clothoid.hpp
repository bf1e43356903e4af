#pragma once
// Exact evaluation of clothoids (curvature linear in arc length) through Fresnel integrals.
//
// A clothoid from heading theta0 with curvature kappa0 and sharpness sigma = d kappa / d s reaches, after
// arc length s, the point  start + e^{i theta0} * I(kappa0, sigma, s),  I = int_0^s exp(i(kappa0 u + sigma u^2/2)) du.
// I is computed in closed form:
//  * in general: completing the square, I = sqrt(pi/|sigma|) e^{-i kappa0^2/(2 sigma)}
//    [F(t1) - F(t0)] with the Fresnel integral F(x) = int_0^x exp(i pi t^2 / 2) dt (conjugated for sigma < 0);
//  * where that would lose digits (|sigma| s^2/2 <= 1e-3, or kappa0^2/(2|sigma|) > 100 with |sigma| s^2/2 <= 4:
//    near-circular pieces): the Taylor series
//    of exp(i sigma u^2/2) in sigma (at most 40 terms), whose terms integrate in closed form against
//    exp(i kappa0 u) through the moments int_0^1 v^m e^{i w v} dv, each computed without cancellation.
// Accuracy: about 1e-14 relative to s, checked in tests against an independent long-double quadrature.
#include <complex>

namespace huygens {

/// F(x) = C(x) + i S(x) = int_0^x exp(i pi t^2 / 2) dt, to about 1e-15 (power series for |x| <= 1.6,
/// Laplace continued fraction of erfc for larger |x|).
std::complex<double> fresnel(double x);

/// I(kappa0, sigma, s) = int_0^s exp(i (kappa0 u + sigma u^2 / 2)) du: the displacement of a clothoid
/// that starts at the origin heading along +x.
std::complex<double> clothoid_displacement(double kappa0, double sigma, double s);

}  // namespace huygens
