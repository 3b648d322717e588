#include "compare/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace compare {

ErrorMetrics error_metrics(std::span<const Real> a, std::span<const Real> b) {
  ErrorMetrics m;
  Real se = 0, sb = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    const Real e = a[i] - b[i];
    se += e * e;
    sb += b[i] * b[i];
    m.max_abs = std::max(m.max_abs, std::abs(e));
    ++m.n;
  }
  m.rmse = m.n ? std::sqrt(se / m.n) : std::nan("");
  m.rel_l2 = sb > 0 ? std::sqrt(se / sb) : std::nan("");
  if (!m.n) m.max_abs = std::nan("");
  return m;
}

}  // namespace compare
