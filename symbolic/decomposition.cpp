#include "symbolic/decomposition.h"

#include <algorithm>
#include <numeric>
#include <set>

namespace harmonid::symbolic {

std::vector<std::vector<std::size_t>> modulation(const Problem& p) {
  const std::size_t np = p.parameter_count();
  const std::size_t na = p.reg.angles.size();
  std::vector<std::vector<std::size_t>> out(np);
  for (std::size_t q = 0; q < np; ++q) {
    std::vector<bool> mod(na, false);
    for (const auto& ch : p.reg.channels)
      for (const auto& [k, c] : ch.form[q].terms)
        for (std::size_t j = 0; j < na; ++j)
          if (k[j] != 0) mod[j] = true;
    for (std::size_t j = 0; j < na; ++j)
      if (mod[j]) out[q].push_back(j);
  }
  return out;
}

std::vector<Block> decompose(const Problem& p, const CoefficientMatrix& c) {
  const std::size_t np = p.parameter_count();
  std::vector<std::size_t> parent(np);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  // (channel, harmonic of t_1) -> first parameter seen there.
  std::map<std::pair<std::size_t, int>, std::size_t> first;
  std::vector<std::set<int>> harmonics(np);
  std::vector<bool> used(np, false);
  // The separating angle: the first continuous program angle (a discrete angle has no
  // harmonics; its values are the channels' copies, already apart).
  std::optional<std::size_t> sep;
  for (std::size_t i = 0; i < p.program.size() && !sep; ++i)
    if (!p.model->angles[p.program[i]].discrete()) sep = i;
  for (std::size_t r = 0; r < c.field.size(); ++r) {
    const int h = sep ? c.row_key[r][*sep] : 0;
    const auto group = std::make_pair(c.row_channel[r], h);
    for (std::size_t q = 0; q < np; ++q) {
      if (c.field[r][q].is_zero()) continue;
      used[q] = true;
      harmonics[q].insert(h);
      auto it = first.find(group);
      if (it == first.end())
        first.emplace(group, q);
      else
        parent[find(q)] = find(it->second);
    }
  }
  std::map<std::size_t, Block> by_root;
  std::vector<Block> out;
  std::vector<std::size_t> order;
  for (std::size_t q = 0; q < np; ++q) {
    if (!used[q]) continue;
    const std::size_t root = find(q);
    auto it = by_root.find(root);
    if (it == by_root.end()) {
      Block b;
      if (sep) b.angle = p.program[*sep];
      it = by_root.emplace(root, b).first;
      order.push_back(root);
    }
    it->second.parameters.push_back(q);
    for (int h : harmonics[q])
      if (std::find(it->second.harmonics.begin(), it->second.harmonics.end(), h) ==
          it->second.harmonics.end())
        it->second.harmonics.push_back(h);
  }
  for (std::size_t root : order) {
    Block b = by_root[root];
    std::sort(b.harmonics.begin(), b.harmonics.end(),
              [](int a, int x) { return harmonic_rank(a) < harmonic_rank(x); });
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace harmonid::symbolic
