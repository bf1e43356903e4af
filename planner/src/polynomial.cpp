#include "polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace huygens::detail {

double Poly::operator()(double x) const {
  double r = 0.0;
  for (int i = kMaxDegree; i >= 0; --i) r = r * x + c[i];
  return r;
}

int Poly::degree() const {
  for (int i = kMaxDegree; i > 0; --i)
    if (c[i] != 0.0) return i;
  return 0;
}

Poly Poly::derivative() const {
  Poly d;
  for (int i = 1; i <= kMaxDegree; ++i) d.c[i - 1] = i * c[i];
  return d;
}

double Poly::scale() const {
  double m = 0.0;
  for (double v : c) m = std::max(m, std::abs(v));
  return m;
}

Poly operator+(const Poly& a, const Poly& b) {
  Poly r;
  for (int i = 0; i <= Poly::kMaxDegree; ++i) r.c[i] = a.c[i] + b.c[i];
  return r;
}

Poly operator-(const Poly& a, const Poly& b) {
  Poly r;
  for (int i = 0; i <= Poly::kMaxDegree; ++i) r.c[i] = a.c[i] - b.c[i];
  return r;
}

Poly operator*(const Poly& a, const Poly& b) {
  Poly r;
  for (int i = 0; i <= Poly::kMaxDegree; ++i)
    for (int j = 0; i + j <= Poly::kMaxDegree; ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}

Poly operator*(double s, const Poly& a) {
  Poly r;
  for (int i = 0; i <= Poly::kMaxDegree; ++i) r.c[i] = s * a.c[i];
  return r;
}

namespace {

constexpr double kContactRel = 1e-12;  // a value below this fraction of its terms' magnitude is round-off

// Sum of |c_i| |x|^i: the magnitude of the terms, against which p(x) is compared.
double magnitude(const Poly& p, double x) {
  double r = 0.0;
  for (int i = Poly::kMaxDegree; i >= 0; --i) r = r * std::abs(x) + std::abs(p.c[i]);
  return r;
}

// q with p(x) = (x - a) q(x) + p(a) (synthetic division).
Poly deflate(const Poly& p, double a) {
  Poly q;
  for (int i = Poly::kMaxDegree; i > 0; --i) q.c[i - 1] = p.c[i] + (i < Poly::kMaxDegree ? a * q.c[i] : 0.0);
  return q;
}

// Root of p on [a, b] where p(a), p(b) have opposite signs: bisection to the last representable bit.
double bisect(const Poly& p, double a, double b) {
  double fa = p(a);
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const double fm = p(m);
    if (fm == 0.0) return m;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

Roots roots_in(const Poly& p, double lo, double hi) {
  Roots roots;
  if (!(hi > lo)) return roots;
  const int deg = p.degree();
  if (deg == 0) return roots;
  if (deg == 1) {
    const double r = -p.c[0] / p.c[1];
    if (r >= lo && r <= hi) roots.push(r);
    return roots;
  }
  // Monotone pieces between the critical points.
  std::array<double, Roots::kCapacity + 2> knots{};
  int nk = 0;
  knots[nk++] = lo;
  for (double r : roots_in(p.derivative(), lo, hi))
    if (r > knots[nk - 1]) knots[nk++] = r;
  if (hi > knots[nk - 1]) knots[nk++] = hi;
  for (int i = 0; i + 1 < nk; ++i) {
    const double a = knots[i], b = knots[i + 1];
    const double fa = p(a), fb = p(b);
    if (fa == 0.0) {
      if (roots.empty() || roots.back() != a) roots.push(a);
    } else if ((fa < 0) != (fb < 0) && fb != 0.0) {
      roots.push(bisect(p, a, b));
    }
    if (fb == 0.0 && i + 2 == nk) roots.push(b);
  }
  return roots;
}

double first_rise(const Poly& p, double lo, double hi, double skip) {
  std::array<double, Roots::kCapacity + 2> cuts{};
  int n = 0;
  cuts[n++] = lo;
  for (double r : roots_in(p, lo, hi))
    if (r > lo + skip && r < hi) cuts[n++] = r;
  cuts[n++] = hi;
  for (int i = 0; i + 1 < n; ++i) {
    if (p(0.5 * (cuts[i] + cuts[i + 1])) > 0.0) return cuts[i];
  }
  return hi;
}

double first_rise_from_contact(const Poly& p, double lo, double hi, double skip) {
  Poly q = p;
  for (int m = 0; m < 2 && q.degree() > 0 && std::abs(q(lo)) <= kContactRel * magnitude(q, lo); ++m) q = deflate(q, lo);
  return first_rise(q, lo, hi, skip);  // (x - lo)^m > 0 on (lo, hi]: q has the sign of p there
}

}  // namespace huygens::detail
