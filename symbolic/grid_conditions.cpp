#include "symbolic/grid_conditions.h"

#include <algorithm>
#include <set>

#include "symbolic/random.h"

namespace harmonid::symbolic {

using GiNaC::ex;

namespace {

class RandomRationals {
 public:
  explicit RandomRationals(unsigned seed) : gen_(seed) {}
  GiNaC::numeric next() {
    // One draw per statement: the numerator, its sign, the denominator, in this order.
    const long num = static_cast<long>(gen_.between(1, 97));
    const bool negative = gen_.below(2) == 1;
    const long den = static_cast<long>(gen_.between(1, 89));
    return GiNaC::numeric(negative ? -num : num, den);
  }
  // n distinct half-angle tangents.
  std::vector<GiNaC::numeric> distinct(int n) {
    std::vector<GiNaC::numeric> out;
    while (static_cast<int>(out.size()) < n) {
      const GiNaC::numeric u = next();
      if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
    }
    return out;
  }

 private:
  Random gen_;
};

ex phi(int h, const AngleValue& v) {
  if (h == 0) return 1;
  return h > 0 ? v.cos_k[h] : v.sin_k[-h];
}

// C (unscaled) with the constants and free fixed angles at a random rational point.
ExMatrix at_random_point(const Problem& p, const CoefficientMatrix& c, RandomRationals& rnd) {
  GiNaC::exmap point;
  for (const ex& s : p.field_symbols()) point[s] = rnd.next();
  ExMatrix out = c.field;
  for (std::size_t r = 0; r < out.size(); ++r)
    for (auto& x : out[r])
      if (!x.is_zero()) x = GiNaC::normal((x / c.row_scale[r]).subs(point));
  return out;
}

HarmonicKey without(const HarmonicKey& k, std::size_t jj) {
  HarmonicKey o;
  for (std::size_t i = 0; i < k.size(); ++i)
    if (i != jj) o.push_back(k[i]);
  return o;
}

}  // namespace

GridConditions grid_conditions(const Problem& p, const CoefficientMatrix& c,
                               const Identifiability& id, unsigned seed) {
  GridConditions out;
  const std::size_t np = p.parameter_count();
  const std::size_t r = id.rank;
  RandomRationals rnd(seed);
  std::vector<int> kmax;
  for (std::size_t j : p.program) kmax.push_back(max_harmonic(p.reg, j));

  // Exact rank of each component (from the identifiability), for rank C_{not o} = sum
  // over components.
  std::vector<std::size_t> comp_of(np, id.components.size());
  const std::vector<std::size_t>& comp_rank = id.component_rank;
  for (std::size_t k = 0; k < id.components.size(); ++k)
    for (std::size_t q : id.components[k]) comp_of[q] = k;

  for (std::size_t jj = 0; jj < p.program.size(); ++jj) {
    MinimumValues mv;
    mv.angle = p.program[jj];
    // Groups o = (channel, other harmonics) -> rows.
    std::map<std::pair<std::size_t, HarmonicKey>, std::vector<std::size_t>> groups;
    for (std::size_t row = 0; row < c.field.size(); ++row)
      groups[{c.row_channel[row], without(c.row_key[row], jj)}].push_back(row);

    mv.lower_bound = r > 0 ? 1 : 1;
    for (const auto& [o, rows] : groups) {
      std::set<std::size_t> touched;
      for (std::size_t row : rows)
        for (std::size_t q = 0; q < np; ++q)
          if (!c.field[row][q].is_zero()) touched.insert(comp_of[q]);
      std::size_t dim = 0;
      std::vector<std::size_t> support;
      std::set<std::size_t> in_o(rows.begin(), rows.end());
      for (std::size_t k : touched) {
        ExMatrix rest;
        for (std::size_t row = 0; row < c.field.size(); ++row) {
          if (in_o.count(row)) continue;
          std::vector<ex> v;
          bool nz = false;
          for (std::size_t q : id.components[k]) {
            v.push_back(c.field[row][q]);
            if (!c.field[row][q].is_zero()) nz = true;
          }
          if (nz) rest.push_back(v);
        }
        // The rows outside o have rank at most the component's: reaching it at a point
        // proves no direction is lost, without the exact elimination.
        if (rank_lower_bound(rest, id.components[k].size()) >= comp_rank[k]) continue;
        const Echelon e = echelon(rest, id.components[k].size());
        dim += comp_rank[k] - e.rank;
        if (comp_rank[k] == e.rank) continue;
        for (const auto& v : null_space(e, id.components[k].size()))
          for (std::size_t i = 0; i < v.size(); ++i)
            if (!v[i].is_zero()) support.push_back(id.components[k][i]);
      }
      if (static_cast<int>(dim) > mv.lower_bound ||
          (static_cast<int>(dim) == mv.lower_bound && mv.witness_parameters.empty())) {
        mv.lower_bound = static_cast<int>(dim);
        // Name the parameters that the group's own terms carry.
        std::vector<std::size_t> seen;
        for (std::size_t q : support)
          for (std::size_t row : rows)
            if (!c.field[row][q].is_zero()) seen.push_back(q);
        support = seen;
        std::sort(support.begin(), support.end());
        support.erase(std::unique(support.begin(), support.end()), support.end());
        mv.witness_channel = o.first;
        mv.witness_other = o.second;
        mv.witness_parameters = support;
        std::set<int> hs;
        for (std::size_t row : rows)
          for (std::size_t q : support)
            if (!c.field[row][q].is_zero()) hs.insert(c.row_key[row][jj]);
        mv.witness_harmonics.assign(hs.begin(), hs.end());
        std::sort(mv.witness_harmonics.begin(), mv.witness_harmonics.end(),
                  [](int a, int b) { return harmonic_rank(a) < harmonic_rank(b); });
      }
    }

    // Witness: n values of t_j, the other angles over their continuum.
    const int upper = 2 * kmax[jj] + 1;
    mv.minimum = upper;
    bool found = false;
    for (int n = std::max(1, mv.lower_bound); n <= upper && !found; ++n) {
      for (int attempt = 0; attempt < 3 && !found; ++attempt) {
        const ExMatrix u = at_random_point(p, c, rnd);
        const std::vector<GiNaC::numeric> ts = rnd.distinct(n);
        std::vector<AngleValue> vals;
        for (const auto& t : ts) vals.push_back(angle_value_half_tangent(t, kmax[jj]));
        ExMatrix m;
        for (const auto& [o, rows] : groups)
          for (const AngleValue& v : vals) {
            std::vector<ex> line(np, 0);
            for (std::size_t row : rows)
              for (std::size_t q = 0; q < np; ++q)
                if (!u[row][q].is_zero()) line[q] += u[row][q] * phi(c.row_key[row][jj], v);
            m.push_back(line);
          }
        // The rows are combinations of those of C at a point: rank at most r.
        if (rank_at_most(m, np, r) == r) {
          found = true;
          mv.minimum = n;
          for (const AngleValue& v : vals) mv.witness_degrees.push_back(v.degrees);
          std::sort(mv.witness_degrees.begin(), mv.witness_degrees.end());
        }
      }
    }
    mv.certified = found && mv.minimum == mv.lower_bound;
    out.per_angle.push_back(mv);
  }

  // The joint grid of all minimum counts.
  if (!p.program.empty()) {
    for (int attempt = 0; attempt < 3 && !out.joint; ++attempt) {
      const ExMatrix u = at_random_point(p, c, rnd);
      std::vector<std::vector<AngleValue>> vals(p.program.size());
      for (std::size_t jj = 0; jj < p.program.size(); ++jj)
        for (const auto& t : rnd.distinct(out.per_angle[jj].minimum))
          vals[jj].push_back(angle_value_half_tangent(t, kmax[jj]));
      std::size_t positions = 1;
      for (const auto& v : vals) positions *= v.size();
      if (positions * p.reg.channels.size() > 200000) break;
      ExMatrix m;
      std::vector<std::size_t> idx(p.program.size(), 0);
      for (std::size_t pos = 0; pos < positions; ++pos) {
        for (std::size_t ch = 0; ch < p.reg.channels.size(); ++ch) {
          std::vector<ex> line(np, 0);
          for (std::size_t row = 0; row < c.field.size(); ++row) {
            if (c.row_channel[row] != ch) continue;
            ex f = 1;
            for (std::size_t jj = 0; jj < p.program.size(); ++jj)
              f *= phi(c.row_key[row][jj], vals[jj][idx[jj]]);
            for (std::size_t q = 0; q < np; ++q)
              if (!u[row][q].is_zero()) line[q] += u[row][q] * f;
          }
          m.push_back(line);
        }
        for (std::size_t jj = 0; jj < idx.size(); ++jj) {
          if (++idx[jj] < vals[jj].size()) break;
          idx[jj] = 0;
        }
      }
      if (rank_at_most(m, np, r) == r) {
        out.joint = true;
        out.joint_witness.clear();
        for (const auto& v : vals) {
          std::vector<double> d;
          for (const auto& a : v) d.push_back(a.degrees);
          std::sort(d.begin(), d.end());
          out.joint_witness.push_back(d);
        }
      }
    }
  }
  return out;
}

}  // namespace harmonid::symbolic
