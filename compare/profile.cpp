#include "compare/profile.hpp"

#include <algorithm>
#include <cmath>

namespace compare {

Real interpolate_linear(std::span<const Real> xs, std::span<const Real> fs, Real x) {
  if (xs.empty() || x < xs.front() - 1e-12 || x > xs.back() + 1e-12) return std::nan("");
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  if (it == xs.begin()) return fs.front();
  const std::size_t b = std::min<std::size_t>(it - xs.begin(), xs.size() - 1), a = b - 1;
  if (xs[b] == xs[a]) return fs[a];
  const Real s = std::clamp((x - xs[a]) / (xs[b] - xs[a]), Real(0), Real(1));
  return fs[a] + s * (fs[b] - fs[a]);
}

std::vector<Real> heights(Real lo, Real hi, Real h) {
  std::vector<Real> y;
  for (long k = static_cast<long>(std::ceil(lo / h - 1e-9)); k * h <= hi + 1e-9; ++k) y.push_back(k * h);
  return y;
}

Real spacing(std::span<const Real> xs) {
  if (xs.size() < 2) return 0;
  std::vector<Real> d;
  for (std::size_t i = 1; i < xs.size(); ++i) d.push_back(xs[i] - xs[i - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

}  // namespace compare
