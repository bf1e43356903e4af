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

std::vector<double> roots_in(const Poly& p, double lo, double hi) {
  std::vector<double> roots;
  if (!(hi > lo)) return roots;
  const int deg = p.degree();
  if (deg == 0) return roots;
  if (deg == 1) {
    const double r = -p.c[0] / p.c[1];
    if (r >= lo && r <= hi) roots.push_back(r);
    return roots;
  }
  // Monotone pieces between the critical points.
  std::vector<double> knots{lo};
  for (double r : roots_in(p.derivative(), lo, hi))
    if (r > knots.back()) knots.push_back(r);
  if (hi > knots.back()) knots.push_back(hi);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double a = knots[i], b = knots[i + 1];
    const double fa = p(a), fb = p(b);
    if (fa == 0.0) {
      if (roots.empty() || roots.back() != a) roots.push_back(a);
    } else if ((fa < 0) != (fb < 0) && fb != 0.0) {
      roots.push_back(bisect(p, a, b));
    }
    if (fb == 0.0 && i + 2 == knots.size()) roots.push_back(b);
  }
  return roots;
}

double first_rise(const Poly& p, double lo, double hi, double skip) {
  std::vector<double> cuts{lo};
  for (double r : roots_in(p, lo, hi))
    if (r > lo + skip && r < hi) cuts.push_back(r);
  cuts.push_back(hi);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (p(0.5 * (cuts[i] + cuts[i + 1])) > 0.0) return cuts[i];
  }
  return hi;
}

}  // namespace huygens::detail
