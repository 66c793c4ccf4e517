// The one pseudo-random generator of harmonid: SplitMix64 (Steele, Lea, Flood, "Fast
// splittable pseudorandom number generators", OOPSLA 2014), with draws defined here rather
// than by std::*_distribution, whose algorithms differ between standard libraries. The same
// seed gives the same sequence with every compiler, library and address-space layout, so
// every witness point, numeric check and design is reproducible byte for byte.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace harmonid {

class Random {
 public:
  explicit Random(std::uint64_t seed = 1) : state_(seed) {}

  /// The next 64 random bits.
  std::uint64_t bits() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  /// Uniform on [0, n) for n >= 1, without modulo bias (rejection of the short last range).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x;
    do x = bits();
    while (x >= limit);
    return x % n;
  }

  /// Uniform integer on [lo, hi] (lo <= hi).
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

  /// Uniform on [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }

  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal, by the Box-Muller transform (two uniforms per draw, no cached
  /// second value, so a draw depends only on the state).
  double normal() {
    double u1;
    do u1 = uniform();
    while (u1 <= 0.0);
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// A uniformly random permutation of `v` (Fisher-Yates, with below()).
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::uint64_t state_;
};

}  // namespace harmonid
