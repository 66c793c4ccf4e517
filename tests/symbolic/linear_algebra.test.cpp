// The modular rank bound against exact elimination: never above the exact rank, equal to it
// on random matrices of rational functions, and the exact fallback where the point or the
// prime is unlucky.
#include "symbolic/linear_algebra.h"

#include <catch2/catch.hpp>

#include <random>

#include "fixtures/models.h"
#include "symbolic/analysis.h"
#include "symbolic/gramian.h"
#include "symbolic/model_file.h"

namespace HARMONID_TEST_UNIT {

using namespace harmonid::symbolic;
using GiNaC::ex;

namespace {

// rows x cols of rank at most `rank`: a product of random polynomial factors, each entry a
// sum of products (and, with `fractions`, divided by a random non-zero polynomial).
// With `radicals`, the coefficients are drawn from sqrt(2), sqrt(3), sqrt(6), sqrt(1/3), I and
// sums of them as well, whose relations (sqrt(2) sqrt(3) = sqrt(6), sqrt(3) sqrt(1/3) = 1,
// I^2 = -1) the product makes use of.
ExMatrix random_matrix(std::mt19937& gen, std::size_t rows, std::size_t cols, std::size_t rank,
                       bool fractions, bool radicals = false) {
  const GiNaC::symbol x("x"), y("y"), z("z");
  const std::vector<ex> vars{x, y, z};
  const std::vector<ex> roots{1, GiNaC::sqrt(ex(2)), GiNaC::sqrt(ex(3)), GiNaC::sqrt(ex(6)),
                              GiNaC::sqrt(ex(GiNaC::numeric(1, 3))), GiNaC::I, 1 + GiNaC::sqrt(ex(2))};
  std::uniform_int_distribution<int> coef(-3, 3), pick(0, 2), root(0, static_cast<int>(roots.size()) - 1);
  auto poly = [&]() {
    ex e = coef(gen) * (radicals ? roots[static_cast<std::size_t>(root(gen))] : ex(1));
    for (int t = 0; t < 2; ++t)
      e += coef(gen) * (radicals ? roots[static_cast<std::size_t>(root(gen))] : ex(1)) * vars[pick(gen)] *
           (t ? vars[pick(gen)] : ex(1));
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

// `trials` random matrices of 2 to 1 + `sides` rows and columns (every shape within the first
// sides^2 trials): the modular bound equals the exact rank, and rank_at_most agrees. With
// `radicals`, square roots and i in the coefficients, split over the primes as the
// regressors' coefficients are.
void modular_bound_is_exact_rank(unsigned seed, int trials, std::size_t sides, bool radicals) {
  std::mt19937 gen(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const std::size_t rows = 2 + trial % sides, cols = 2 + (trial / sides) % sides;
    const std::size_t rank = 1 + trial % std::min(rows, cols);
    ExMatrix m = random_matrix(gen, rows, cols, rank, radicals ? trial % 4 == 3 : trial % 2 == 1, radicals);
    if (radicals)
      for (auto& row : m)
        for (auto& e : row) e = split_square_roots(e);
    const std::size_t exact = exact_rank(m, cols);
    INFO("trial " << trial);
    CHECK(exact <= rank);
    CHECK(rank_lower_bound(m, cols) == exact);
    CHECK(rank_at_most(m, cols, exact) == exact);
    CHECK(rank_at_most(m, cols, std::min(rows, cols)) == exact);
  }
}

}  // namespace

TEST_CASE("the modular rank bound equals the exact rank on random matrices",
          "[symbolic][linear_algebra][property]") {
  // Under the sanitizers the first twenty: every shape from 2 x 2 to 5 x 5 at least once.
  modular_bound_is_exact_rank(7, harmonid::testing::kSanitized ? 20 : 40, 4, false);
}

TEST_CASE("the modular rank bound equals the exact rank with square roots and i in the coefficients",
          "[symbolic][linear_algebra][property]") {
  modular_bound_is_exact_rank(11, harmonid::testing::kSanitized ? 8 : 16, 2, true);
}

TEST_CASE("square roots and i at the modular point obey their relations", "[symbolic][linear_algebra]") {
  const ex s2 = GiNaC::sqrt(ex(2)), s3 = GiNaC::sqrt(ex(3)), s6 = GiNaC::sqrt(ex(6));
  const GiNaC::symbol x("x");
  // Rank 1 each: the second row is the first times sqrt(2) (2 is no square modulo the prime,
  // its root lies in the extension), times sqrt(3) (3 is one), times sqrt(6) = sqrt(2) sqrt(3),
  // times I, and sqrt(1/2) sqrt(2) = 1, sqrt(12) = 2 sqrt(3), sqrt(3/4) = sqrt(3)/2.
  const std::vector<ExMatrix> dependent{
      {{1, s2 * x}, {s2, 2 * x}},
      {{s3, 1 + x}, {3, s3 * (1 + x)}},
      {{s2, s3}, {2 * s3, s2 * 3}},
      {{s6, x}, {s2 * s3 * s6, s2 * s3 * x}},
      {{GiNaC::I, x}, {-1, GiNaC::I * x}},
      {{GiNaC::sqrt(ex(GiNaC::numeric(1, 2))), x}, {1, s2 * x}},
      {{GiNaC::sqrt(ex(12)), x}, {GiNaC::sqrt(ex(GiNaC::numeric(3, 4))), x / 4}},
  };
  for (std::size_t k = 0; k < dependent.size(); ++k) {
    INFO("matrix " << k);
    CHECK(rank_lower_bound(dependent[k], 2) == 1);
    ExMatrix split = dependent[k];
    for (auto& row : split)
      for (auto& e : row) e = split_square_roots(e);
    CHECK(exact_rank(split, 2) == 1);
    CHECK(rank_lower_bound(split, 2) == 1);
  }
  // Full rank, decided at the point rather than by exact elimination.
  const ExMatrix full{{s2, s3}, {s3, s2}};
  CHECK(rank_lower_bound(full, 2) == 2);
  const ExMatrix phases{{GiNaC::sqrt(ex(3)) / 2, GiNaC::numeric(1, 2) + x}, {s2 / 2, s2 / 2 * x}};
  CHECK(rank_lower_bound(phases, 2) == 2);
  // Proportional over the constants, though the constant is irrational.
  CHECK(proportional(s6 * x, s2 * s3 * x * 5));
  CHECK_FALSE(proportional(s2 * x, s3 * x * x));
  // Roots of other orders and of symbols stay outside: the trivial bound.
  CHECK(rank_lower_bound(ExMatrix{{GiNaC::pow(ex(2), GiNaC::numeric(1, 3)), 1}, {1, 1}}, 2) == 0);
  CHECK(rank_lower_bound(ExMatrix{{GiNaC::sqrt(x), 1}, {1, 1}}, 2) == 0);
}

TEST_CASE("square roots over the primes: relations among them are seen", "[symbolic][linear_algebra]") {
  const ex s2 = GiNaC::sqrt(ex(2)), s3 = GiNaC::sqrt(ex(3)), s6 = GiNaC::sqrt(ex(6));
  CHECK((split_square_roots(s6) - s2 * s3).is_zero());
  CHECK((split_square_roots(GiNaC::sqrt(ex(12))) - 2 * s3).is_zero());
  CHECK((split_square_roots(GiNaC::sqrt(ex(GiNaC::numeric(1, 2)))) - s2 / 2).is_zero());
  CHECK((split_square_roots(GiNaC::pow(ex(6), GiNaC::numeric(-1, 2))) - s2 * s3 / 6).is_zero());
  CHECK((split_square_roots(GiNaC::pow(ex(18), GiNaC::numeric(3, 2))) - 54 * s2).is_zero());
  CHECK((split_square_roots(s2 * s3 - s6)).expand().is_zero());
  const GiNaC::symbol x("x");
  // The minor sqrt(2) sqrt(3) - sqrt(6) vanishes: rank 1 once the roots are split (exact
  // elimination alone takes sqrt(6) for an unknown of its own).
  ExMatrix m{{s2 * s3 / 4, 1 + x}, {s6, 4 + 4 * x}};
  for (auto& row : m)
    for (auto& e : row) e = split_square_roots(e);
  CHECK(exact_rank(m, 2) == 1);
  CHECK(rank_lower_bound(m, 2) == 1);
  CHECK(prime_factors(360) == std::vector<std::uint64_t>{2, 3, 5});
  CHECK(prime_factors(1).empty());
  CHECK(prime_factors(4294967291ULL) == std::vector<std::uint64_t>{4294967291ULL});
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
