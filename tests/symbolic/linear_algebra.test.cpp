// The modular rank bound against exact elimination: never above the exact rank, equal to it
// on random matrices of rational functions, and the exact fallback where the point or the
// prime is unlucky.
#include "symbolic/linear_algebra.h"

#include <catch2/catch.hpp>

#include <random>

#include "symbolic/analysis.h"
#include "symbolic/gramian.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

// rows x cols of rank at most `rank`: a product of random polynomial factors, each entry a
// sum of products (and, with `fractions`, divided by a random non-zero polynomial).
ExMatrix random_matrix(std::mt19937& gen, std::size_t rows, std::size_t cols, std::size_t rank,
                       bool fractions) {
  const GiNaC::symbol x("x"), y("y"), z("z");
  const std::vector<ex> vars{x, y, z};
  std::uniform_int_distribution<int> coef(-3, 3), pick(0, 2);
  auto poly = [&]() {
    ex e = coef(gen);
    for (int t = 0; t < 2; ++t) e += coef(gen) * vars[pick(gen)] * (t ? vars[pick(gen)] : ex(1));
    return e;
  };
  ExMatrix l(rows, std::vector<ex>(rank)), r(rank, std::vector<ex>(cols));
  for (auto& row : l)
    for (auto& e : row) e = poly();
  for (auto& row : r)
    for (auto& e : row) e = poly();
  ExMatrix out(rows, std::vector<ex>(cols, 0));
  for (std::size_t i = 0; i < rows; ++i) {
    const ex d = fractions ? ex(1 + x * x + vars[pick(gen)]) : ex(1);
    for (std::size_t j = 0; j < cols; ++j) {
      ex s = 0;
      for (std::size_t k = 0; k < rank; ++k) s += l[i][k] * r[k][j];
      out[i][j] = s / d;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the modular rank bound equals the exact rank on random matrices",
          "[symbolic][linear_algebra][property]") {
  std::mt19937 gen(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t rows = 2 + trial % 4, cols = 2 + (trial / 4) % 4;
    const std::size_t rank = 1 + trial % std::min(rows, cols);
    const ExMatrix m = random_matrix(gen, rows, cols, rank, trial % 2 == 1);
    const std::size_t exact = exact_rank(m, cols);
    INFO("trial " << trial);
    CHECK(exact <= rank);
    CHECK(rank_lower_bound(m, cols) == exact);
    CHECK(rank_at_most(m, cols, exact) == exact);
    CHECK(rank_at_most(m, cols, std::min(rows, cols)) == exact);
  }
}

TEST_CASE("the modular rank bound is never above the rank", "[symbolic][linear_algebra]") {
  const GiNaC::symbol x("x"), y("y");
  // Rank 1 identically, though no entry is zero and the rows are not equal term by term.
  const ExMatrix dependent{{x, y}, {x * (x + y), (x + y) * y}, {(x * x - 1) / (x - 1), y + y / x}};
  CHECK(exact_rank(dependent, 2) == 1);
  CHECK(rank_lower_bound(dependent, 2) == 1);
  CHECK(rank_at_most(dependent, 2, 2) == 1);  // the bound falls short: exact elimination

  // A minor divisible by the prime: rank 2 over the rationals, 1 modulo the prime.
  const ExMatrix unlucky{{1, 0}, {0, GiNaC::numeric(4294967291L)}};
  CHECK(rank_lower_bound(unlucky, 2) == 1);
  CHECK(rank_at_most(unlucky, 2, 2) == 2);

  // Entries outside the rational functions give the trivial bound, never a wrong one.
  const ExMatrix trig{{GiNaC::sin(x), 1}, {1, GiNaC::cos(x)}};
  CHECK(rank_lower_bound(trig, 2) == 0);
  CHECK(rank_at_most(trig, 2, 2) == 2);

  const ExMatrix zeros{{0, 0}, {0, 0}};
  CHECK(rank_lower_bound(zeros, 2) == 0);
  CHECK(rank_at_most(zeros, 2, 0) == 0);
}

TEST_CASE("the Gramian's rank confirmed at a point equals the exact one",
          "[symbolic][linear_algebra][gramian]") {
  const Model m = load_model_text(R"(name: small
angles: {t: {}, a: {fixed: true}}
constants: {k: {value: 2}}
parameters: {p: [p0, p1, p2, p3]}
measurements: {y: p0 + k*cos(a)*p1 + cos(t)*p2 + sin(t - a)*p3 + sin(a)*cos(t)*p1}
)", "small.yaml");
  const Analysis a = analyze(m);
  const Gramian exact = gramian(a.problem, a.matrix);
  const Gramian fast = gramian(a.problem, a.matrix, a.identifiability.rank);
  CHECK(exact.rank == a.identifiability.rank);
  CHECK(fast.rank == exact.rank);
  for (std::size_t i = 0; i < exact.matrix.size(); ++i)
    for (std::size_t j = 0; j < exact.matrix.size(); ++j)
      CHECK((exact.matrix[i][j] - fast.matrix[i][j]).expand().is_zero());
}

}  // namespace HARMONID_TEST_UNIT
