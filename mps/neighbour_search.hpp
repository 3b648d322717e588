#pragma once
// Cell-linked list and neighbour lists: a small component with a narrow API and no solver
// dependency (after CompactNSearch). Points are binned by a stable counting sort into square
// cells of side h >= search radius; once the caller has permuted its arrays into the returned
// order, the points of the three cells of one row are one contiguous index range, so a query
// visits three ranges.
#include <span>
#include <vector>

#include "mps/types.hpp"

namespace mps {

class CellGrid {
 public:
  /// Cells of side `h` covering `bounds`; points outside are clamped into the border cells.
  void reset(Box bounds, Real h);

  /// Stable counting sort of n points by cell. After it, `order()[k]` is the index of the point
  /// that goes to position k; `cell_start` refers to positions in that order.
  void bin(const Real* x, const Real* y, int n);

  const std::vector<int>& order() const { return order_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  Real cell_size() const { return h_; }

  /// Calls f(begin, end) for the (up to) three contiguous ranges of binned positions holding the
  /// 3x3 cells around point (x, y).
  template <class F>
  void for_each_range_around(Real x, Real y, F&& f) const {
    const int cx = cell_x(x), cy = cell_y(y);
    const int x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
    const int y0 = cy > 0 ? cy - 1 : 0, y1 = cy + 1 < ny_ ? cy + 1 : ny_ - 1;
    for (int row = y0; row <= y1; ++row) {
      const int begin = cell_start_[row * nx_ + x0], end = cell_start_[row * nx_ + x1 + 1];
      if (begin < end) f(begin, end);
    }
  }

  int cell_x(Real x) const { return clamp_(static_cast<int>((x - origin_.x) * inv_h_), nx_); }
  int cell_y(Real y) const { return clamp_(static_cast<int>((y - origin_.y) * inv_h_), ny_); }

  Vec2 origin() const { return origin_; }
  Real inverse_cell_size() const { return inv_h_; }

 private:
  static int clamp_(int c, int n) { return c < 0 ? 0 : (c >= n ? n - 1 : c); }
  Vec2 origin_;
  Real h_ = 0, inv_h_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_of_, cell_start_, order_, cursor_;
};

/// Neighbour lists with a fixed capacity per target (allocated once, outside the time step).
struct NeighbourList {
  int capacity = 0;
  std::vector<int> count;
  std::vector<int> index;
  bool overflow = false;  // some target had more than `capacity` neighbours (list truncated)

  void reset(int n_targets, int cap) {
    capacity = cap;
    count.assign(n_targets, 0);
    index.assign(static_cast<std::size_t>(n_targets) * cap, 0);
  }
  std::span<const int> of(int i) const {
    return {index.data() + static_cast<std::size_t>(i) * capacity, static_cast<std::size_t>(count[i])};
  }
};

/// For each target i (with `active[i]` true, or all when `active` is null) lists the binned
/// sources j with |r_j - r_i| < radius. With `same_set` the target itself is left out.
/// Sources must be in the grid's binned order. Parallel over targets (OpenMP).
void find_neighbours(const CellGrid& grid, const Real* xs, const Real* ys, const Real* xt,
                     const Real* yt, int n_targets, const std::uint8_t* active, Real radius,
                     bool same_set, NeighbourList& list);

/// The lists after points were erased from their sets, the others keeping their order
/// (FluidParticles::erase): row k becomes the row of target `kept_targets[k]` (all rows stay when
/// it is null), and source j becomes `new_source[j]`, dropped where that is -1 (the sources stay
/// when it is null). The entries keep their order, so the lists equal those a build at the same
/// positions would make of the remaining points. `scratch` is reused storage.
void erase_from_lists(NeighbourList& list, const std::vector<int>* kept_targets, const int* new_source,
                      NeighbourList& scratch);

/// Reorders `a` into the grid order: a_new[k] = a_old[order[k]]. `scratch` is reused storage.
template <class T>
void apply_order(std::vector<T>& a, const std::vector<int>& order, std::vector<T>& scratch) {
  const int n = static_cast<int>(order.size());
  scratch.resize(a.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}

}  // namespace mps
