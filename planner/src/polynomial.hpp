#pragma once
// Small dense polynomials (degree <= 4) and their real roots on an interval, to machine precision.
// Internal to the planner: every switching and intersection condition of the speed profile is a
// polynomial of degree <= 4 in arc length (see speed_profile.cpp), so the profile's events are found
// exactly rather than on a grid.
#include <array>

namespace huygens::detail {

struct Poly {
  static constexpr int kMaxDegree = 4;
  std::array<double, kMaxDegree + 1> c{};  ///< c[i] multiplies x^i

  Poly() = default;
  Poly(double c0, double c1 = 0.0) {
    c[0] = c0;
    c[1] = c1;
  }

  double operator()(double x) const;
  int degree() const;
  Poly derivative() const;
  double scale() const;  ///< largest |coefficient| contribution magnitude, for tolerances

  friend Poly operator+(const Poly& a, const Poly& b);
  friend Poly operator-(const Poly& a, const Poly& b);
  friend Poly operator*(const Poly& a, const Poly& b);  ///< degrees must sum to <= kMaxDegree
  friend Poly operator*(double s, const Poly& a);
};

/// A short sorted list of roots, held in place (no allocation): a polynomial of degree <= 4 has at most 4,
/// and one more slot covers a root that sits exactly on the interval's end.
struct Roots {
  static constexpr int kCapacity = Poly::kMaxDegree + 1;
  std::array<double, kCapacity> x{};
  int n = 0;

  const double* begin() const { return x.data(); }
  const double* end() const { return x.data() + n; }
  bool empty() const { return n == 0; }
  double back() const { return x[n - 1]; }
  void push(double r) {
    if (n < kCapacity) x[n++] = r;
  }
};

/// Real roots of p in [lo, hi], sorted; roots of even multiplicity (touching zero without a sign change)
/// may be omitted. Isolation by the roots of p' (recursively), then bisection polished to full precision.
Roots roots_in(const Poly& p, double lo, double hi);

/// First x in [lo, hi) after which p becomes positive: the left end of the first sub-interval between
/// consecutive roots (roots closer to lo than `skip` are ignored) whose midpoint has p > 0.
/// Returns hi (no event) when p stays <= 0.
double first_rise(const Poly& p, double lo, double hi, double skip);

/// first_rise for a p that vanishes at lo (the difference of a curve leaving another at lo): the factor
/// (x - lo) is divided out, up to twice, while the value at lo is round-off (kContactRel of the terms'
/// magnitude), so that the sign just after lo is that of the first derivative that is not. At a tangency
/// the roots near lo are only sqrt(eps)-accurate and their spurious sign changes would read as a rise.
double first_rise_from_contact(const Poly& p, double lo, double hi, double skip);

}  // namespace huygens::detail
