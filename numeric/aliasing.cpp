#include "numeric/aliasing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "numeric/rank.h"
#include "symbolic/harmonics.h"

namespace harmonid::numeric {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// Reduced row echelon form, pivots taken in `order`; rows without a pivot dropped.
MatrixXd rref(MatrixXd a, const std::vector<Index>& order) {
  Index r = 0;
  for (Index c : order) {
    if (r == a.rows()) break;
    Index best = r;
    for (Index i = r + 1; i < a.rows(); ++i)
      if (std::fabs(a(i, c)) > std::fabs(a(best, c))) best = i;
    if (std::fabs(a(best, c)) < 1e-9) continue;
    a.row(r).swap(a.row(best));
    a.row(r) /= a(r, c);
    for (Index i = 0; i < a.rows(); ++i)
      if (i != r) a.row(i) -= a(i, c) * a.row(r);
    ++r;
  }
  MatrixXd out = a.topRows(r);
  for (Index i = 0; i < out.size(); ++i)
    if (std::fabs(out.data()[i]) < 1e-12) out.data()[i] = 0;
  return out;
}

// Gram-Schmidt: appends `v` to the orthonormal columns of `q` if it leaves their span.
bool extend_basis(MatrixXd& q, const VectorXd& v) {
  VectorXd r = v;
  for (int pass = 0; pass < 2; ++pass)  // twice, for orthogonality to rounding level
    if (q.cols()) r -= q * (q.transpose() * r);
  if (r.norm() <= 1e-6 * v.norm()) return false;
  q.conservativeResize(v.size(), q.cols() + 1);
  q.col(q.cols() - 1) = r / r.norm();
  return true;
}

class Explainer {
 public:
  Explainer(const Evaluator& ev, const std::vector<double>& noise)
      : np_(static_cast<Index>(ev.parameters())) {
    std::map<std::pair<std::size_t, std::vector<int>>, Index> index;
    std::vector<std::tuple<Index, std::size_t, double, double>> entries;
    for (const auto& t : ev.coefficients()) {
      if (t.parameter >= ev.parameters()) continue;
      auto it =
          index.emplace(std::make_pair(t.channel, t.key), static_cast<Index>(index.size())).first;
      entries.emplace_back(it->second, t.parameter, t.value / noise[t.channel],
                           t.bound / noise[t.channel]);
    }
    c_ = MatrixXd::Zero(static_cast<Index>(index.size()), np_);
    MatrixXd bound = MatrixXd::Zero(c_.rows(), np_);
    for (const auto& [r, p, v, b] : entries) {
      c_(r, static_cast<Index>(p)) += v;
      bound(r, static_cast<Index>(p)) += b;
    }
    row_channel_.resize(index.size());
    row_key_.resize(index.size());
    for (const auto& [k, r] : index) {
      row_channel_[r] = k.first;
      row_key_[r] = k.second;
    }
    // The column scaling and the null space of C by numeric_rank's rule.
    const RankResult rr = numeric_rank(c_, bound);
    scale_ = rr.scale.cwiseInverse();
    c_ = c_ * rr.scale.asDiagonal();
    for (Index p = 0; p < np_; ++p)
      if (rr.zero_column[static_cast<std::size_t>(p)]) c_.col(p).setZero();
    continuum_null_ = rr.null_space;
  }

  Index parameters() const { return np_; }
  const MatrixXd& continuum_null() const { return continuum_null_; }
  const VectorXd& scale() const { return scale_; }

  // The harmonics of program angle jj in C, in harmonic_rank order.
  std::vector<int> harmonics(std::size_t jj) const {
    std::vector<int> hs;
    for (const auto& k : row_key_)
      if (std::find(hs.begin(), hs.end(), k[jj]) == hs.end()) hs.push_back(k[jj]);
    std::sort(hs.begin(), hs.end(),
              [](int x, int y) { return symbolic::harmonic_rank(x) < symbolic::harmonic_rank(y); });
    return hs;
  }

  // The stack of op * G_o over the groups o of angle jj (op has |H_j| columns).
  MatrixXd stack(std::size_t jj, const std::vector<int>& hs, const MatrixXd& op) const {
    std::map<std::pair<std::size_t, std::vector<int>>, MatrixXd> groups;
    const Index nh = static_cast<Index>(hs.size());
    for (std::size_t r = 0; r < row_key_.size(); ++r) {
      std::vector<int> other = row_key_[r];
      const int h = other[jj];
      other.erase(other.begin() + static_cast<std::ptrdiff_t>(jj));
      auto it = groups.find({row_channel_[r], other});
      if (it == groups.end())
        it = groups.emplace(std::make_pair(row_channel_[r], other), MatrixXd::Zero(nh, np_)).first;
      const Index hi = std::find(hs.begin(), hs.end(), h) - hs.begin();
      it->second.row(hi) += c_.row(static_cast<Index>(r));
    }
    MatrixXd out(static_cast<Index>(groups.size()) * op.rows(), np_);
    Index k = 0;
    for (const auto& [o, g] : groups) {
      out.middleRows(k, op.rows()) = op * g;
      k += op.rows();
    }
    return out;
  }

  // A reduced echelon basis of span(z) modulo span(base), in parameter units.
  std::vector<Direction> beyond(const MatrixXd& z, const MatrixXd& base) const {
    MatrixXd q(np_, 0);
    for (Index k = 0; k < base.cols(); ++k) extend_basis(q, base.col(k));
    std::vector<Index> order(static_cast<std::size_t>(np_));
    for (Index p = 0; p < np_; ++p) order[static_cast<std::size_t>(p)] = p;
    const MatrixXd e = rref(z.transpose(), order);
    std::vector<Direction> out;
    for (Index i = 0; i < e.rows(); ++i) {
      const VectorXd v = e.row(i).transpose();
      if (!extend_basis(q, v)) continue;
      // Back to the parameters' units: x = D z with D = diag(1 / column norm of C).
      const VectorXd x = scale_.cwiseInverse().cwiseProduct(v);
      const double big = x.cwiseAbs().maxCoeff();
      Direction d;
      double lead = 0;
      for (Index p = 0; p < np_; ++p) {
        if (std::fabs(x(p)) <= 1e-9 * big) continue;
        if (lead == 0) lead = x(p);
        d.terms.emplace_back(static_cast<std::size_t>(p), x(p) / lead);
      }
      out.push_back(std::move(d));
    }
    return out;
  }

 private:
  Index np_;
  MatrixXd c_;  // C with rows divided by the channel's noise and columns scaled to unit norm
  std::vector<std::size_t> row_channel_;
  std::vector<std::vector<int>> row_key_;
  VectorXd scale_;
  MatrixXd continuum_null_;
};

MatrixXd hstack(const MatrixXd& a, const MatrixXd& b) {
  MatrixXd out(a.rows(), a.cols() + b.cols());
  out << a, b;
  return out;
}

MatrixXd directions_matrix(const std::vector<Direction>& ds, const VectorXd& scale) {
  MatrixXd out = MatrixXd::Zero(scale.size(), static_cast<Index>(ds.size()));
  for (std::size_t k = 0; k < ds.size(); ++k)
    for (const auto& [p, c] : ds[k].terms)
      out(static_cast<Index>(p), static_cast<Index>(k)) = c * scale(static_cast<Index>(p));
  return out;
}

// The aliasing of program angle jj on `values` (degrees, any order, repeats allowed), the
// other angles over their continuum; `hidden` receives the directions it hides (C's column
// scaling, the continuum's null space included).
AngleAliasing explain_one_angle(const symbolic::Analysis& a, const Explainer& ex, std::size_t jj,
                                const std::vector<double>& values, std::size_t continuum_rank,
                                MatrixXd& hidden_out) {
  const Index np = ex.parameters();
  AngleAliasing aa;
  aa.angle = a.problem.program[jj];
  for (double v : values) aa.values_deg.push_back(reduce_degrees(v));
  std::sort(aa.values_deg.begin(), aa.values_deg.end());
  aa.values_deg.erase(std::unique(aa.values_deg.begin(), aa.values_deg.end(),
                                  [](double x, double y) { return std::fabs(x - y) < 1e-9; }),
                      aa.values_deg.end());
  const std::size_t nv = aa.values_deg.size();
  if (nv >= 2) {
    const double step = aa.values_deg[1] - aa.values_deg[0];
    bool equal = true;
    for (std::size_t i = 2; i < nv; ++i)
      equal = equal && std::fabs(aa.values_deg[i] - aa.values_deg[i - 1] - step) < 1e-9;
    if (equal) {
      aa.step_deg = step;
      aa.full_circle = std::fabs(step * static_cast<double>(nv) - 360.0) < 1e-9;
    }
  }
  if (jj < a.grid.per_angle.size()) {
    aa.lower_bound = a.grid.per_angle[jj].lower_bound;
    aa.minimum = a.grid.per_angle[jj].minimum;
    aa.certified = a.grid.per_angle[jj].certified;
  }
  aa.harmonics = ex.harmonics(jj);
  const Index nh = static_cast<Index>(aa.harmonics.size());
  if (nh == 0) {
    aa.rank = continuum_rank;
    hidden_out = ex.continuum_null();
    return aa;
  }
  MatrixXd e(static_cast<Index>(nv), nh);
  for (std::size_t i = 0; i < nv; ++i)
    for (Index h = 0; h < nh; ++h)
      e(static_cast<Index>(i), h) = basis_value_degrees(aa.harmonics[h], aa.values_deg[i]);
  const MatrixXd rel_null = null_basis(e);
  MatrixXd singly = ex.continuum_null();
  if (rel_null.cols() > 0) {
    // Pivots on the highest harmonics: each relation expresses one in terms of lower ones.
    std::vector<Index> order;
    for (Index h = nh - 1; h >= 0; --h) order.push_back(h);
    const MatrixXd rels = rref(rel_null.transpose(), order);
    for (Index k = 0; k < rels.rows(); ++k) {
      const VectorXd r = rels.row(k).transpose();
      HarmonicRelation hr;
      Index pivot = -1;
      for (Index h : order)
        if (pivot < 0 && r(h) != 0) pivot = h;
      hr.harmonic = aa.harmonics[pivot];
      for (Index h = 0; h < nh; ++h)
        if (h != pivot && r(h) != 0) hr.equals.emplace_back(aa.harmonics[h], -r(h) / r(pivot));
      const MatrixXd q = MatrixXd::Identity(nh, nh) - r * r.transpose() / r.squaredNorm();
      const MatrixXd hidden = null_basis(ex.stack(jj, aa.harmonics, q));
      hr.rank = static_cast<std::size_t>(np - hidden.cols());
      hr.hidden = ex.beyond(hidden, ex.continuum_null());
      singly = hstack(singly, directions_matrix(hr.hidden, ex.scale()));
      aa.relations.push_back(std::move(hr));
    }
  }
  // All of the angle's relations: the projection onto the complement of ker E_j (the same
  // null space as E_j itself, with |H_j| rows per group however many values there are).
  const MatrixXd qj = MatrixXd::Identity(nh, nh) - rel_null * rel_null.transpose();
  hidden_out = null_basis(ex.stack(jj, aa.harmonics, qj));
  aa.rank = static_cast<std::size_t>(np - hidden_out.cols());
  aa.hidden_together = ex.beyond(hidden_out, singly);
  return aa;
}

}  // namespace

double reduce_degrees(double d) {
  double v = std::fmod(d, 360.0);
  if (v < 0) v += 360.0;
  if (std::fabs(v - 360.0) < 1e-9 || std::fabs(v) < 1e-9) v = 0;
  return v;
}

double basis_value_degrees(int h, double v_deg) {
  if (h == 0) return 1;
  const double x = reduce_degrees(std::abs(h) * v_deg);
  const bool sine = h < 0;
  if (x == 0) return sine ? 0 : 1;
  if (x == 90) return sine ? 1 : 0;
  if (x == 180) return sine ? 0 : -1;
  if (x == 270) return sine ? -1 : 0;
  return sine ? std::sin(radians(x)) : std::cos(radians(x));
}

Aliasing explain_aliasing(const symbolic::Analysis& a, const Evaluator& ev,
                          const std::vector<std::vector<double>>& values_deg,
                          const MatrixXd& program_null, const VectorXd& program_scale,
                          const std::vector<double>& noise, std::size_t program_rank) {
  const Explainer ex(ev, noise);
  const Index np = ex.parameters();
  Aliasing out;
  out.continuum_rank = static_cast<std::size_t>(np - ex.continuum_null().cols());
  out.program_rank = program_rank;

  MatrixXd explained = ex.continuum_null();  // spans what single angles hide, and ker C
  for (std::size_t jj = 0; jj < a.problem.program.size(); ++jj) {
    std::vector<double> values;
    for (const auto& pos : values_deg) values.push_back(pos[jj]);
    MatrixXd hidden;
    out.angles.push_back(explain_one_angle(a, ex, jj, values, out.continuum_rank, hidden));
    explained = hstack(explained, hidden);
  }

  // The program's null space in C's column scaling: y = diag(scale) diag(program_scale) z.
  MatrixXd pn = program_null;
  // (An empty null space has no rows to scale: Eigen's row() of a 0-column matrix offsets a
  // null pointer.)
  if (pn.cols() > 0)
    for (Index p = 0; p < np; ++p) pn.row(p) *= program_scale(p) * ex.scale()(p);
  pn = column_basis(pn);
  out.hidden = ex.beyond(pn, ex.continuum_null());
  out.hidden_jointly = ex.beyond(pn, explained);
  return out;
}

AngleAliasing explain_angle(const symbolic::Analysis& a, const Evaluator& ev, std::size_t jj,
                            const std::vector<double>& values_deg, const std::vector<double>& noise) {
  if (jj >= a.problem.program.size()) throw std::logic_error("explain_angle: no such program angle");
  const Explainer ex(ev, noise);
  const std::size_t continuum_rank = static_cast<std::size_t>(ex.parameters() - ex.continuum_null().cols());
  MatrixXd hidden;
  return explain_one_angle(a, ex, jj, values_deg, continuum_rank, hidden);
}

std::vector<EqualSpacingRule> equal_spacing_rules(const symbolic::Analysis& a, const Evaluator& ev,
                                                  const std::vector<double>& noise) {
  const Explainer ex(ev, noise);
  const std::size_t continuum_rank = static_cast<std::size_t>(ex.parameters() - ex.continuum_null().cols());
  std::vector<EqualSpacingRule> out;
  for (std::size_t jj = 0; jj < a.problem.program.size(); ++jj) {
    const symbolic::Angle& angle = a.model->angles[a.problem.program[jj]];
    if (angle.max_deg - angle.min_deg < 360 - 1e-9) continue;  // not a full circle
    int kmax = 0;
    for (int h : ex.harmonics(jj)) kmax = std::max(kmax, std::abs(h));
    const int lower = jj < a.grid.per_angle.size() ? std::max(1, a.grid.per_angle[jj].lower_bound) : 1;
    // n > 2 kmax equally spaced values separate every harmonic up to kmax: the table ends
    // at the first such n.
    for (int n = lower; n <= std::max(lower, 2 * kmax + 1); ++n) {
      for (int from_offset = 0; from_offset < 2; ++from_offset) {
        EqualSpacingRule rule;
        rule.angle = jj;
        rule.count = static_cast<std::size_t>(n);
        rule.offset_deg = from_offset ? 180.0 / n : 0.0;
        std::vector<double> values;
        for (int k = 0; k < n; ++k) values.push_back(angle.min_deg + rule.offset_deg + 360.0 * k / n);
        MatrixXd hidden;
        rule.aliasing = explain_one_angle(a, ex, jj, values, continuum_rank, hidden);
        rule.full_rank = rule.aliasing.rank == continuum_rank;
        out.push_back(std::move(rule));
      }
    }
  }
  return out;
}

}  // namespace harmonid::numeric
