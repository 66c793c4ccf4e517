#include "numeric/candidates.h"

#include <algorithm>

namespace harmonid::numeric {

std::size_t Candidates::size() const {
  std::size_t n = 1;
  for (const auto& v : values_deg) n *= v.size();
  return n;
}

std::size_t Candidates::stride(std::size_t j) const {
  std::size_t s = 1;
  for (std::size_t k = j + 1; k < values_deg.size(); ++k) s *= values_deg[k].size();
  return s;
}

std::size_t Candidates::index(const std::vector<std::size_t>& vi) const {
  std::size_t x = 0;
  for (std::size_t j = 0; j < vi.size(); ++j) x = x * values_deg[j].size() + vi[j];
  return x;
}

std::vector<std::size_t> Candidates::value_indices(std::size_t x) const {
  std::vector<std::size_t> vi(values_deg.size());
  for (std::size_t j = values_deg.size(); j-- > 0;) {
    vi[j] = x % values_deg[j].size();
    x /= values_deg[j].size();
  }
  return vi;
}

std::vector<double> Candidates::position_deg(std::size_t x) const {
  const auto vi = value_indices(x);
  std::vector<double> out(vi.size());
  for (std::size_t j = 0; j < vi.size(); ++j) out[j] = values_deg[j][vi[j]];
  return out;
}

Eigen::MatrixXd Candidates::outer(std::size_t x) const {
  const auto rows = z.middleRows(static_cast<Eigen::Index>(x * channels),
                                 static_cast<Eigen::Index>(channels));
  return rows.transpose() * rows;
}

std::vector<std::size_t> Candidates::neighbours(std::size_t x) const {
  std::vector<std::size_t> out;
  const auto vi = value_indices(x);
  for (std::size_t j = 0; j < vi.size(); ++j) {
    const std::size_t n = values_deg[j].size(), st = stride(j);
    if (n < 2) continue;
    const bool circle = j < circular.size() && circular[j];
    if (vi[j] > 0) out.push_back(x - st);
    else if (circle) out.push_back(x + (n - 1) * st);
    if (vi[j] + 1 < n) out.push_back(x + st);
    else if (circle) out.push_back(x - (n - 1) * st);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Eigen::MatrixXd information(const Candidates& c, const std::vector<std::size_t>& xs,
                            const std::vector<double>& w) {
  const Eigen::Index r = c.z.cols();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(r, r);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto rows = c.z.middleRows(static_cast<Eigen::Index>(xs[i] * c.channels),
                                     static_cast<Eigen::Index>(c.channels));
    m.noalias() += w[i] * (rows.transpose() * rows);
  }
  return (m + m.transpose()) / 2;
}

Eigen::VectorXd sensitivities(const Candidates& c, const Eigen::MatrixXd& g) {
  // In blocks that stay in cache, rather than one product as large as the candidates.
  constexpr Eigen::Index kBlock = 2048;
  const Eigen::Index rows = c.z.rows(), ch = static_cast<Eigen::Index>(c.channels);
  Eigen::VectorXd rowwise(rows);
  RowMatrix y;
  for (Eigen::Index b = 0; b < rows; b += kBlock) {
    const Eigen::Index len = std::min(kBlock, rows - b);
    y.noalias() = c.z.middleRows(b, len) * g;
    rowwise.segment(b, len) = y.cwiseProduct(c.z.middleRows(b, len)).rowwise().sum();
  }
  if (ch == 1) return rowwise;
  const Eigen::Index n = static_cast<Eigen::Index>(c.size());
  Eigen::VectorXd d(n);
  for (Eigen::Index x = 0; x < n; ++x) d(x) = rowwise.segment(x * ch, ch).sum();
  return d;
}

}  // namespace harmonid::numeric
