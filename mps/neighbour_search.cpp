#include "mps/neighbour_search.hpp"

#include <hwy/highway.h>

#include <cmath>
#include <cstdint>

namespace mps {

void CellGrid::reset(Box bounds, Real h) {
  origin_ = bounds.min;
  h_ = h;
  inv_h_ = 1 / h;
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / h)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / h)));
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  cursor_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
}

void CellGrid::bin(const Real* x, const Real* y, int n) {
  cell_of_.resize(n);
  order_.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) cell_of_[i] = cell_y(y[i]) * nx_ + cell_x(x[i]);

  // counting sort: histogram, exclusive prefix sum, stable scatter
  const int ncell = nx_ * ny_;
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (int i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  std::copy(cell_start_.begin(), cell_start_.end() - 1, cursor_.begin());
  for (int i = 0; i < n; ++i) order_[cursor_[cell_of_[i]]++] = i;
}

namespace {

namespace hn = hwy::HWY_NAMESPACE;

/// The offsets of the set bits of a lane mask, in order: kLanes[bits] (for up to four lanes).
alignas(16) constexpr std::int32_t kLanes[16][4] = {
    {0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0}, {1, 2, 0, 0}, {0, 1, 2, 0},
    {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0}, {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};

/// Appends to out[count...] the j in [begin, end) with |r_j - r_i|^2 < radius2 and j != self, in
/// order; returns the new count. Sources are contiguous: a SIMD distance test over Lanes(d)
/// candidates at a time, the neighbours among them stored through the lane table. Within
/// `cap - 4` of the capacity it continues one candidate at a time, and past the capacity it
/// reuses the last slot (the caller marks the list overflowed).
int scan_range(const Real* xs, const Real* ys, int begin, int end, Real xi, Real yi, Real radius2, int self, int* out,
               int count, int cap) {
  const hn::ScalableTag<Real> d;
  const hn::Full128<std::int32_t> di;
  const int N = static_cast<int>(hn::Lanes(d));
  const auto vxi = hn::Set(d, xi), vyi = hn::Set(d, yi), vr2 = hn::Set(d, radius2);
  int j = begin;
  if (N <= 4) {
    for (; j + N <= end && count + 4 <= cap; j += N) {
      const auto dx = hn::Sub(hn::LoadU(d, xs + j), vxi), dy = hn::Sub(hn::LoadU(d, ys + j), vyi);
      const auto r2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));
      std::uint8_t bits = 0;
      hn::StoreMaskBits(d, hn::Lt(r2, vr2), &bits);
      if (self >= j && self < j + N) bits &= static_cast<std::uint8_t>(~(1u << (self - j)));
      hn::StoreU(hn::Add(hn::Load(di, kLanes[bits]), hn::Set(di, j)), di, out + count);
      count += __builtin_popcount(bits);
    }
  }
  for (; j < end; ++j) {
    const Real dx = xs[j] - xi, dy = ys[j] - yi;
    const bool inside = dx * dx + dy * dy < radius2 && j != self;
    out[count < cap ? count : cap - 1] = j;
    count += inside;
  }
  return count;
}

}  // namespace

void find_neighbours(const CellGrid& grid, const Real* xs, const Real* ys, const Real* xt,
                     const Real* yt, int n_targets, const std::uint8_t* active, Real radius,
                     bool same_set, NeighbourList& list) {
  const Real radius2 = radius * radius;
  const int cap = list.capacity;
  bool overflow = false;
#pragma omp parallel for schedule(static) reduction(|| : overflow)
  for (int i = 0; i < n_targets; ++i) {
    int count = 0;
    if (active == nullptr || active[i]) {
      int* out = list.index.data() + static_cast<std::size_t>(i) * cap;
      const Real xi = xt[i], yi = yt[i];
      const int self = same_set ? i : -1;
      grid.for_each_range_around(xi, yi, [&](int begin, int end) {
        count = scan_range(xs, ys, begin, end, xi, yi, radius2, self, out, count, cap);
      });
      if (count > cap) {
        overflow = true;
        count = cap;
      }
    }
    list.count[i] = count;
  }
  list.overflow = overflow;
}

void erase_from_lists(NeighbourList& list, const std::vector<int>* kept_targets, const int* new_source,
                      NeighbourList& scratch) {
  const int cap = list.capacity;
  // one row: its entries renumbered, the erased sources dropped (in place when in == out)
  auto renumber = [&](const int* in, int count, int* out) {
    if (!new_source) {
      if (in != out) std::copy(in, in + count, out);
      return count;
    }
    int kept = 0;
    for (int m = 0; m < count; ++m) {
      const int j = new_source[in[m]];
      out[kept] = j;
      kept += j >= 0;
    }
    return kept;
  };
  if (!kept_targets) {
    const int n = static_cast<int>(list.count.size());
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      int* row = list.index.data() + static_cast<std::size_t>(i) * cap;
      list.count[i] = renumber(row, list.count[i], row);
    }
    return;
  }
  const int n = static_cast<int>(kept_targets->size());
  scratch.capacity = cap;
  scratch.count.resize(list.count.size());  // the list's capacity of targets, rows past n unused
  scratch.index.resize(list.index.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) {
    const int o = (*kept_targets)[k];
    scratch.count[k] = renumber(list.index.data() + static_cast<std::size_t>(o) * cap, list.count[o],
                                scratch.index.data() + static_cast<std::size_t>(k) * cap);
  }
  list.count.swap(scratch.count);
  list.index.swap(scratch.index);
}

}  // namespace mps
