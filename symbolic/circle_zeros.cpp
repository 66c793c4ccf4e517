#include "symbolic/circle_zeros.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Core>
#include <unsupported/Eigen/Polynomials>

namespace harmonid::symbolic {

namespace {

// The zeros of f(u), u = tan(A/2), of degree D in u, as those of the form
//   h(t) = sum_k c_k sin(t)^k cos(t)^(D - k) = f(tan t) cos(t)^D,   t = A/2 in [0, 180) deg,
// which is bounded and keeps A = 180 deg (u = infinity) as an ordinary zero, t = 90 deg,
// where f drops degree. The derivative of such a form in t is a form of the same degree.
using Form = std::vector<double>;

double form_value(const Form& c, double t) {
  const int D = static_cast<int>(c.size()) - 1;
  const double s = std::sin(t), co = std::cos(t);
  double v = 0;
  for (int k = 0; k <= D; ++k) v += c[k] * std::pow(s, k) * std::pow(co, D - k);
  return v;
}

double form_norm(const Form& c) {
  double n = 0;
  for (double x : c) n += std::fabs(x);
  return n;  // bounds |h|
}

// dh/dt: d/dt s^k c^(D-k) = k s^(k-1) c^(D-k+1) - (D-k) s^(k+1) c^(D-k-1).
Form form_derivative(const Form& c) {
  const int D = static_cast<int>(c.size()) - 1;
  Form d(c.size(), 0.0);
  for (int j = 0; j <= D; ++j) {
    if (j + 1 <= D) d[j] += (j + 1) * c[j + 1];
    if (j - 1 >= 0) d[j] -= (D - j + 1) * c[j - 1];
  }
  return d;
}

// The roots of sum_k p_k z^k (p_D != 0): the eigenvalues of its companion matrix (Eigen's
// PolynomialSolver), a multiple root as a cluster of about eps^(1/m) around it (polished and
// merged by the caller).
std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& p) {
  if (p.size() < 2 || p.back() == 0) return {};
  const Eigen::Map<const Eigen::VectorXd> c(p.data(), static_cast<Eigen::Index>(p.size()));
  const Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(c);
  const auto& r = solver.roots();
  return {r.data(), r.data() + r.size()};
}

// The points t in [0, pi) near which h may vanish: the roots of h(t + a) as a polynomial in
// tan(t), its leading coefficient h(a + pi/2) made large by the choice of the turn a (so that
// no root runs off to infinity), that are real to within the spread of a multiple root.
std::vector<double> form_candidates(const Form& c) {
  const int D = static_cast<int>(c.size()) - 1;
  std::vector<double> out;
  if (D < 1) return out;
  double a = 0, best = -1;
  for (int i = 0; i < 2 * D + 3; ++i) {
    const double t = 0.1234 + M_PI * i / (2 * D + 3);
    const double v = std::fabs(form_value(c, t + M_PI / 2));
    if (v > best) {
      best = v;
      a = t;
    }
  }
  // s = sin(a) c' + cos(a) s', c = cos(a) c' - sin(a) s': the turned form's coefficients,
  // by powers of s'.
  const double sa = std::sin(a), ca = std::cos(a);
  std::vector<double> p(D + 1, 0.0);
  for (int k = 0; k <= D; ++k) {
    std::vector<double> term{c[k]};
    for (int i = 0; i < D; ++i) {
      const double lo = i < k ? sa : ca, hi = i < k ? ca : -sa;
      std::vector<double> next(term.size() + 1, 0.0);
      for (std::size_t j = 0; j < term.size(); ++j) {
        next[j] += term[j] * lo;
        next[j + 1] += term[j] * hi;
      }
      term = std::move(next);
    }
    for (int j = 0; j <= D; ++j) p[j] += term[j];
  }
  for (const auto& v : polynomial_roots(p)) {
    if (std::fabs(v.imag()) > 1e-4 * (1 + std::norm(v))) continue;  // d(atan v) = dv / (1 + v^2)
    double t = std::fmod(a + std::atan(v.real()), M_PI);
    if (t < 0) t += M_PI;
    out.push_back(t);
  }
  return out;
}

// Newton's iteration on the form g from t (g' its derivative); t itself when it does not settle.
double polish(const Form& g, const Form& dg, double t) {
  double x = t;
  for (int it = 0; it < 60; ++it) {
    const double d = form_value(dg, x);
    if (d == 0) break;
    const double step = form_value(g, x) / d;
    if (!std::isfinite(step)) break;
    x -= step;
    if (std::fabs(x - t) > 1e-3) return t;  // it left the root's neighbourhood
    if (std::fabs(step) < 1e-16) break;
  }
  return x;
}

}  // namespace

// The zeros in [0, 360) deg of f(tan(A/2)) for the coefficients `coef` of f (constants at
// their values), every one once. A zero of multiplicity m is a simple zero of the (m-1)-th
// derivative of h, where h vanishes too: the candidates of h and of its first derivatives,
// each polished by Newton on the form it came from, are kept where h vanishes (against its
// magnitude), and those within 1e-5 deg of each other are one zero, placed by the highest
// derivative (a double zero computed as two near simple ones, or a pair of complex ones,
// 180 +- 6e-7 deg, is one). Degrees are rounded to 1e-9: beyond what doubles place.
std::vector<double> zeros_degrees(const std::vector<double>& coef) {
  std::vector<double> out;
  const double norm = form_norm(coef);
  if (norm == 0 || coef.size() < 2) return out;
  struct Zero {
    double deg;
    int order;
  };
  std::vector<Zero> found;
  std::vector<Form> forms{coef};
  const int D = static_cast<int>(coef.size()) - 1;
  for (int m = 1; m <= std::min(D, 3) + 1; ++m) forms.push_back(form_derivative(forms.back()));
  for (int m = 0; m + 1 < static_cast<int>(forms.size()) && m <= std::min(D - 1, 3); ++m) {
    if (form_norm(forms[m]) <= 1e-12 * norm) break;  // (1 + u^2)^k: no zero, a constant form
    for (double t : form_candidates(forms[m])) {
      const double x = polish(forms[m], forms[m + 1], t);
      if (std::fabs(form_value(coef, x)) > 1e-11 * norm) continue;
      double d = std::fmod(2 * x * 180 / M_PI, 360.0);
      if (d < 0) d += 360;
      found.push_back({d, m});
    }
  }
  std::sort(found.begin(), found.end(), [](const Zero& a, const Zero& b) { return a.deg < b.deg; });
  auto near = [](double a, double b) {
    const double d = std::fabs(a - b);
    return std::min(d, 360 - d) < 1e-5;
  };
  std::vector<Zero> merged;
  for (const Zero& z : found) {
    Zero* same = nullptr;
    for (Zero& w : merged)
      if (near(w.deg, z.deg)) same = &w;
    if (!same) merged.push_back(z);
    else if (z.order > same->order) *same = z;
  }
  for (const Zero& z : merged) {
    double d = std::round(z.deg * 1e9) / 1e9;
    if (d >= 360) d -= 360;
    out.push_back(d);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace harmonid::symbolic
