// Fresnel integrals and clothoid displacements against an independent long-double Gauss-Legendre quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "huygens/planner/clothoid.hpp"

namespace huygens {
namespace {

using cld = std::complex<long double>;

// 16-point Gauss-Legendre on [0, s] split into pieces whose phase changes by at most 0.25 rad.
cld quadrature(long double kappa0, long double sigma, long double s) {
  static const long double x[8] = {0.0950125098376374401853193L, 0.2816035507792589132304605L,
                                   0.4580167776572273863424194L, 0.6178762444026437484466718L,
                                   0.7554044083550030338951012L, 0.8656312023878317438804679L,
                                   0.9445750230732325760779884L, 0.9894009349916499325961542L};
  static const long double w[8] = {0.1894506104550684962853967L, 0.1826034150449235888667637L,
                                   0.1691565193950025381893121L, 0.1495959888165767320815017L,
                                   0.1246289712555338720524763L, 0.0951585116824927848099251L,
                                   0.0622535239386478928628438L, 0.0271524594117540948517806L};
  const long double kmax = std::max(std::abs(kappa0), std::abs(kappa0 + sigma * s));
  const long double phase = kmax * s + 0.5L * std::abs(sigma) * s * s;
  const int pieces = 1 + static_cast<int>(phase / 0.25L);
  const long double h = s / pieces;
  cld sum = 0.0L;
  for (int p = 0; p < pieces; ++p) {
    const long double mid = (p + 0.5L) * h;
    for (int i = 0; i < 8; ++i)
      for (int sg : {-1, 1}) {
        const long double u = mid + sg * x[i] * h / 2;
        const long double th = kappa0 * u + 0.5L * sigma * u * u;
        sum += w[i] * h / 2 * cld(std::cos(th), std::sin(th));
      }
  }
  return sum;
}

TEST(Fresnel, KnownValues) {
  // C(1), S(1) to 16 digits (Abramowitz & Stegun table 7.7); F(x) -> (1+i)/2 as x -> infinity.
  EXPECT_NEAR(fresnel(1.0).real(), 0.7798934003768228, 2e-16);
  EXPECT_NEAR(fresnel(1.0).imag(), 0.4382591473903548, 2e-16);
  EXPECT_NEAR(fresnel(1e6).real(), 0.5, 1e-6);
  EXPECT_NEAR(fresnel(1e6).imag(), 0.5, 1e-6);
  EXPECT_EQ(fresnel(0.0), std::complex<double>(0.0, 0.0));
  EXPECT_EQ(fresnel(-2.5), -fresnel(2.5));
}

TEST(Fresnel, MatchesQuadratureAcrossTheSeriesAndContinuedFractionRanges) {
  for (double x = 0.01; x < 12.0; x += 0.0537) {
    // F(x) = int_0^x exp(i pi t^2 / 2) dt: a clothoid with kappa0 = 0 and sigma = pi.
    const cld ref = quadrature(0.0L, static_cast<long double>(M_PI), x);
    const std::complex<double> f = fresnel(x);
    ASSERT_NEAR(f.real(), static_cast<double>(ref.real()), 5e-15) << "x = " << x;
    ASSERT_NEAR(f.imag(), static_cast<double>(ref.imag()), 5e-15) << "x = " << x;
  }
}

TEST(ClothoidDisplacement, LinesAndArcsInClosedForm) {
  EXPECT_NEAR(std::abs(clothoid_displacement(0.0, 0.0, 3.0) - std::complex<double>(3.0, 0.0)), 0.0, 1e-15);
  // Quarter circle of radius 2, counter-clockwise: ends at (2, 2).
  const std::complex<double> q = clothoid_displacement(0.5, 0.0, M_PI);
  EXPECT_NEAR(q.real(), 2.0, 1e-14);
  EXPECT_NEAR(q.imag(), 2.0, 1e-14);
}

TEST(ClothoidDisplacement, RandomPiecesInEveryRegimeMatchQuadrature) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    const double s = std::pow(10.0, 1.5 * u(rng));                // 0.03 .. 30 m
    const double kappa0 = std::pow(10.0, 2.0 * u(rng)) * u(rng);  // |kappa0| up to 100
    const double sigma = (i % 4 == 0) ? 0.0 : std::pow(10.0, 4.0 * u(rng) - 2.0) * u(rng) / (s * s);
    const cld ref = quadrature(kappa0, sigma, s);
    const std::complex<double> d = clothoid_displacement(kappa0, sigma, s);
    ASSERT_LT(std::abs(std::complex<double>(static_cast<double>(ref.real()), static_cast<double>(ref.imag())) - d),
              2e-12 * s)
        << "kappa0 " << kappa0 << " sigma " << sigma << " s " << s;
  }
}

}  // namespace
}  // namespace huygens
