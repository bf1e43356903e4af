#include "huygens/planner/clothoid.hpp"

#include <algorithm>
#include <cmath>

namespace huygens {
namespace {

using cd = std::complex<double>;
constexpr double kSeriesLimit = 1.6;           // |x| below which the Fresnel power series is used
constexpr double kTaylorQuadraticPhase = 4.0;  // |sigma| s^2 / 2 up to which the Taylor form may be used
constexpr double kSmallQuadraticPhase = 1e-3;  // below this the Taylor form is always used
constexpr double kLargePhase = 100.0;          // kappa0^2 / (2|sigma|) above which completing the square loses digits
constexpr double kMomentSeriesLimit = 6.0;     // |w| below which moments use their power series
constexpr double kRoundoff = 1e-17;            // series truncation, relative

// |z|^2 without the hypot that std::norm and std::abs go through (libstdc++ without -ffast-math).
double norm2(cd z) { return z.real() * z.real() + z.imag() * z.imag(); }

// F(x) = sum_n (i pi/2)^n x^(2n+1) / (n! (2n+1)), in real arithmetic: with a_n = x q^n / n!, q = pi x^2 / 2,
// C = sum_m (-1)^m a_2m / (4m + 1) and S = sum_m (-1)^m a_2m+1 / (4m + 3). Each part is summed until its own
// terms fall below kRoundoff of it (C, S > 0 for x > 0), so S keeps full relative precision at small x too.
cd fresnel_series(double x) {
  const double q = M_PI / 2.0 * x * x;
  double a = x, c = x, s = 0.0;
  for (int n = 1; n < 200; ++n) {
    a *= q / n;
    const double term = a / (2 * n + 1);
    const double signed_term = (n & 2) ? -term : term;  // i^n: +1, +i, -1, -i, ...
    ((n & 1) ? s : c) += signed_term;
    if (term <= kRoundoff * std::min(c, s)) break;
  }
  return {c, s};
}

// erfc(z) for Re z > 0 by the Laplace continued fraction
// erfc z = e^{-z^2}/sqrt(pi) * 1/(z + (1/2)/(z + 1/(z + (3/2)/(z + ...)))), modified Lentz.
cd erfc_continued_fraction(cd z) {
  const double tiny = 1e-150;  // Lentz: a denominator below this in modulus is replaced by it
  cd f = z, c = z, d = 0.0;
  for (int n = 1; n < 5000; ++n) {
    const double an = 0.5 * n;
    d = z + an * d;
    if (norm2(d) < tiny * tiny) d = tiny;
    c = z + an / c;
    if (norm2(c) < tiny * tiny) c = tiny;
    d = 1.0 / d;
    const cd delta = c * d;
    f *= delta;
    if (norm2(delta - 1.0) < 1e-32) break;  // |delta - 1| < 1e-16
  }
  return std::exp(-z * z) / (std::sqrt(M_PI) * f);
}

// int_0^1 v^m e^{i w v} dv for m = 0..mmax, each by a form without cancellation:
//  |w| <= 6:  sum_j (i w)^j / (j! (m + j + 1))                  (terms bounded by e^6 / (m+1));
//  m < |w|:   upward recurrence I_m = (e^{iw} - m I_{m-1}) / (i w) from I_0 (errors shrink by m/|w|);
//  m >= |w|:  I_m = e^{iw} sum_j (-i w)^j m! / (m + j + 1)!     (term ratio |w| / (m + j + 2) < 1).
void moments(double w, int mmax, cd* out) {
  const cd iw(0.0, w);
  const cd e = std::exp(iw);
  for (int m = 0; m <= mmax; ++m) {
    if (std::abs(w) <= kMomentSeriesLimit) {
      cd term = 1.0;  // (i w)^j / j!
      cd sum = 1.0 / static_cast<double>(m + 1);
      for (int j = 1; j < 400; ++j) {
        term *= iw / static_cast<double>(j);
        sum += term / static_cast<double>(m + j + 1);
        if (norm2(term) < kRoundoff * kRoundoff) break;
      }
      out[m] = sum;
    } else if (m < std::abs(w)) {
      out[m] = (m == 0) ? (e - 1.0) / iw : (e - static_cast<double>(m) * out[m - 1]) / iw;
    } else {
      cd term = 1.0 / static_cast<double>(m + 1);  // (-i w)^j m! / (m + j + 1)!
      cd sum = term;
      for (int j = 1; j < 100000; ++j) {
        term *= -iw / static_cast<double>(m + j + 1);
        sum += term;
        if (norm2(term) < kRoundoff * kRoundoff * norm2(sum)) break;
      }
      out[m] = e * sum;
    }
  }
}

}  // namespace

cd fresnel(double x) {
  if (x < 0) return -fresnel(-x);
  if (x <= kSeriesLimit) return fresnel_series(x);
  const cd z = std::sqrt(M_PI) / 2.0 * cd(1.0, -1.0) * x;
  return cd(0.5, 0.5) * (1.0 - erfc_continued_fraction(z));
}

cd clothoid_displacement(double kappa0, double sigma, double s) {
  if (s == 0.0) return 0.0;
  if (sigma == 0.0) {  // line or arc: s e^{i w/2} sin(w/2)/(w/2), w = kappa0 s, without cancellation
    const double h = 0.5 * kappa0 * s;
    const double sinc = std::abs(h) < 1e-4 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
    return s * sinc * std::polar(1.0, h);
  }
  const double quad = 0.5 * std::abs(sigma) * s * s;
  // Completing the square loses about phase * eps to the phase kappa0^2 / (2 sigma) and sqrt(pi / (2 quad))
  // * eps to the difference of Fresnel values; the Taylor form is used where either would show.
  const double phase = sigma != 0.0 ? kappa0 * kappa0 / (2.0 * std::abs(sigma)) : 0.0;
  if (quad <= kSmallQuadraticPhase || (quad <= kTaylorQuadraticPhase && phase > kLargePhase)) {
    // Taylor in sigma: sum_k (i sigma s^2/2)^k / k! * s * M_{2k}(kappa0 s), truncated where quad^k / k! < 1e-17
    // (at most 40 terms: 4^40 / 40! < 1e-23).
    constexpr int kMaxTerms = 40;
    int terms = 1;
    for (double t = quad; terms < kMaxTerms && t > kRoundoff; ++terms) t *= quad / (terms + 1);
    cd mom[2 * kMaxTerms + 1];
    moments(kappa0 * s, 2 * terms, mom);
    const cd step(0.0, sigma < 0 ? -quad : quad);
    cd coef = s;
    cd sum = coef * mom[0];
    for (int k = 1; k <= terms; ++k) {
      coef *= step / static_cast<double>(k);
      sum += coef * mom[2 * k];
      if (norm2(coef) < kRoundoff * kRoundoff * s * s) break;
    }
    return sum;
  }
  if (sigma < 0) return std::conj(clothoid_displacement(-kappa0, -sigma, s));
  // sigma > 0: kappa0 u + sigma u^2/2 = (pi/2) t^2 - kappa0^2/(2 sigma), t = (u + kappa0/sigma) sqrt(sigma/pi).
  const double scale = std::sqrt(M_PI / sigma);
  const double t0 = kappa0 / std::sqrt(M_PI * sigma);
  const double t1 = (kappa0 + sigma * s) / std::sqrt(M_PI * sigma);
  const double shift = -kappa0 * kappa0 / (2.0 * sigma);
  return scale * std::exp(cd(0.0, shift)) * (fresnel(t1) - fresnel(t0));
}

}  // namespace huygens
