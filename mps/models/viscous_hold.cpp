#include "mps/models/viscous_hold.hpp"

#include <algorithm>
#include <cmath>

#include "mps/loop.hpp"

namespace mps {
namespace {

// by value, not std::min's reference to one of two temporaries, which a vectorised loop cannot select
Real smaller(Real a, Real b) { return a < b ? a : b; }
Real larger(Real a, Real b) { return a > b ? a : b; }

}  // namespace

void ViscousHold::reset(Real hold_distance, const CellGrid& grid, int capacity) {
  travel_limit_ = 2 * hold_distance;
  const std::size_t cells = static_cast<std::size_t>(grid.nx()) * grid.ny();
  box_.assign(cells, DisplacementBox{});
  for (auto* a : {&around_x0_, &around_x1_, &around_y0_, &around_y1_}) a->assign(cells, 0);
  stamp_.assign(cells, -1);
  for (auto* a : {&dx_, &dy_}) a->reserve(capacity);
  cell_.reserve(capacity);
  flag_.reserve(capacity);
  due_.reserve(capacity);
}

const std::vector<int>& ViscousHold::due(FluidParticles& f, const CellGrid& grid, const NeighbourList& walls, Real move, Real dt) {
  const int n = f.size(), nx = grid.nx(), ny = grid.ny();
  due_.clear();
  if (travel_limit_ <= 0) {  // evaluated every step
    for (int i = 0; i < n; ++i) due_.push_back(i);
    return due_;
  }
  ++step_;
  for (auto* a : {&dx_, &dy_}) a->resize(n);
  cell_.resize(n);
  flag_.resize(n);
  Real *x = f.x.data(), *y = f.y.data(), *xl = f.x_last.data(), *yl = f.y_last.data(), *dx = dx_.data(), *dy = dy_.data();
  int* cell = cell_.data();
  const Real *xlisted = f.x_listed.data(), *ylisted = f.y_listed.data();
  // d = x^n - x^{n-1}, and the cell of the lists' build. The two per-particle loops are written
  // out with their pointers and bounds first-private, which lets the compiler vectorise them
  // (through a lambda's captures it cannot tell that the stores do not alias them).
  const Real ox = grid.origin().x, oy = grid.origin().y, inv_h = grid.inverse_cell_size();
#pragma omp parallel for simd schedule(static) firstprivate(x, y, xl, yl, dx, dy, cell, xlisted, ylisted, ox, oy, inv_h, nx, ny)
  for (int i = 0; i < n; ++i) {
    const int cx = static_cast<int>((xlisted[i] - ox) * inv_h), cy = static_cast<int>((ylisted[i] - oy) * inv_h);
    cell[i] = std::clamp(cy, 0, ny - 1) * nx + std::clamp(cx, 0, nx - 1);  // CellGrid::cell_y * nx + cell_x
    dx[i] = x[i] - xl[i], dy[i] = y[i] - yl[i];
    xl[i] = x[i], yl[i] = y[i];
  }
  // the particles of one cell are contiguous (the lists' cell order): the first of each run boxes
  // the run's displacements
  for_each_particle(n, [&](int i) {
    if (i > 0 && cell[i] == cell[i - 1]) return;
    const int c = cell[i];
    DisplacementBox b;
    for (int k = i; k < n && cell[k] == c; ++k) b.add(dx[k], dy[k]);
    box_[c] = b;
    stamp_[c] = step_;
  });
  // each run's cell: the box of the 3 x 3 cells around it, which hold every neighbour of its particles
  for_each_particle(n, [&](int i) {
    if (i > 0 && cell[i] == cell[i - 1]) return;
    const int c = cell[i], cx = c % nx, cy = c / nx;
    DisplacementBox b;
    for (int yc = std::max(0, cy - 1); yc <= std::min(ny - 1, cy + 1); ++yc)
      for (int xc = std::max(0, cx - 1); xc <= std::min(nx - 1, cx + 1); ++xc)
        if (stamp_[yc * nx + xc] == step_) b.add(box_[yc * nx + xc]);
    around_x0_[c] = b.x0, around_x1_[c] = b.x1, around_y0_[c] = b.y0, around_y1_[c] = b.y1;
  });
  const int* wall_count = walls.count.data();  // the fluid -> wall list has a row per fluid particle
  const Real limit = travel_limit_ - 2 * move, held_limit = elapsed_limit, inf = std::numeric_limits<Real>::infinity();
  Real *travel = f.held_travel.data(), *held = f.held_time.data();
  int* flag = flag_.data();
  const Real *x0 = around_x0_.data(), *x1 = around_x1_.data(), *y0 = around_y0_.data(), *y1 = around_y1_.data();
#pragma omp parallel for simd schedule(static) firstprivate(cell, wall_count, x0, x1, y0, y1, travel, held, flag, dx, dy, limit, held_limit, inf, dt)
  for (int i = 0; i < n; ++i) {
    const int c = cell[i];
    const Real w = wall_count[i] > 0 ? Real(0) : inf;  // with wall neighbours the walls' d = 0 joins the box
    // max |d_i - e| over the e in the box: the distance from d_i to its farthest corner
    const Real ex = larger(dx[i] - smaller(x0[c], w), larger(x1[c], -w) - dx[i]);
    const Real ey = larger(dy[i] - smaller(y0[c], w), larger(y1[c], -w) - dy[i]);
    const Real t = travel[i] + std::sqrt(ex * ex + ey * ey);
    const bool due = (held[i] == inf) | (t > limit) | (held[i] + dt > held_limit);
    travel[i] = due ? Real(0) : t;
    held[i] = (due ? Real(0) : held[i]) + dt;  // held through this step
    flag[i] = due;
  }
  for (int i = 0; i < n; ++i)
    if (flag[i]) due_.push_back(i);
  return due_;
}

}  // namespace mps
