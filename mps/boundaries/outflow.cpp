#include "mps/boundaries/outflow.hpp"

#include <algorithm>
#include <cmath>

#include "mps/boundaries/buffer_column.hpp"

namespace mps {

Outflow::Outflow(Real x_out, Real width, Real DL, Real q, bool tailwater, Real level, Real rho_g, int capacity, Real height)
    : x_out_(x_out), width_(width), DL_(DL), q_(q), tailwater_(tailwater), level_(level), rho_g_(rho_g) {
  s_.lead_x = x_out + width + 0.5 * DL;  // no column yet
  leaving_.reserve(capacity);
  const int rows = static_cast<int>(std::ceil(height / DL)) + 2;
  row_u_.assign(rows, 0);
  row_n_.assign(rows, 0);
}

int Outflow::column_count() const { return std::max(1, static_cast<int>(std::lround(level_ / DL_))); }
// The buffer carries away what arrives at the speed U = q / h_t: at the target depth it passes q,
// so the level settles at h_t, the level of its hydrostatic pressure. (Not q / (N DL): with N =
// round(h_t / DL) columns that level would be N DL, up to DL/2 off the pressure's h_t.)
Real Outflow::velocity() const { return q_ / level_; }

std::optional<std::string> Outflow::draw_column_(FluidParticles& f, StoragePool& pool, Real x) {
  if (auto e = draw_buffer_column(f, pool, x, column_count(), DL_, 0, Role::outflow, "tailwater")) return e;  // step() sets u
  s_.lead_x = x;
  return std::nullopt;
}

// The buffer's columns at the start, DL apart from x_out + DL/2: DL from the fluid's last
// column at x_out - DL/2 (solver.cpp puts x_out on the lattice).
bool Outflow::room_for_column_() const { return s_.lead_x - DL_ > x_out_ + (0.5 - 1e-6) * DL_; }

std::optional<std::string> Outflow::fill(FluidParticles& f, StoragePool& pool) {
  if (!tailwater_) return std::nullopt;
  while (room_for_column_())
    if (auto e = draw_column_(f, pool, s_.lead_x - DL_)) return e;
  return std::nullopt;
}

int Outflow::row_of_(Real y) const { return std::clamp(static_cast<int>(std::floor(y / DL_)), 0, static_cast<int>(row_u_.size()) - 1); }

void Outflow::arriving_profile_(const FluidParticles& f) {
  std::fill(row_u_.begin(), row_u_.end(), Real(0));
  std::fill(row_n_.begin(), row_n_.end(), 0);
  Real sum = 0;
  int count = 0;
  for (int i = 0; i < f.size(); ++i)
    if (static_cast<Role>(f.role[i]) == Role::fluid && f.x[i] > x_out_ - width_ && f.x[i] <= x_out_) {
      const int k = row_of_(f.y[i]);
      row_u_[k] += f.u[i];
      ++row_n_[k];
      sum += f.u[i];
      ++count;
    }
  mean_u_ = count > 0 ? sum / count : Real(0);  // the phase mean ubar
  // rows with no water take the row below (above the surface) or the phase mean (below any water)
  Real below = mean_u_;
  for (std::size_t k = 0; k < row_u_.size(); ++k) {
    if (row_n_[k] > 0) below = row_u_[k] / row_n_[k];
    row_u_[k] = below;
  }
}

std::optional<std::string> Outflow::step(FluidParticles& f, StoragePool& pool, Real dt, Real ramp) {
  const Real U = ramp * velocity();  // from rest, with the inflow's start-up ramp
  const int n = f.size();
  leaving_.clear();
  if (tailwater_) arriving_profile_(f);
  // u(y) = a ubar(y) + b: mean U over the arriving water (outletPhaseMeanVelocity, header)
  Real a = 0, b = U;
  if (U > 0 && mean_u_ >= U) a = U / mean_u_, b = 0;
  else if (U > 0 && mean_u_ > 0) a = mean_u_ / U, b = (1 - mean_u_ / U) * (U + mean_u_);
  for (int i = 0; i < n; ++i) {
    const auto role = static_cast<Role>(f.role[i]);
    if (role == Role::fluid && f.x[i] > x_out_) {
      ++s_.returned;  // it has left the reach
      if (tailwater_) f.role[i] = static_cast<std::uint8_t>(Role::outflow);  // joins the tailwater buffer
      else leaving_.push_back(i);
    } else if (role == Role::outflow) {
      f.u[i] = std::max(Real(0), a * row_u_[row_of_(f.y[i])] + b);
      f.v[i] = 0;
      f.x[i] += f.u[i] * dt;
      if (f.x[i] > x_out_ + width_) leaving_.push_back(i);
    }
  }
  for (auto it = leaving_.rbegin(); it != leaving_.rend(); ++it) pool.put(f.id[*it]);
  f.erase(leaving_);
  return std::nullopt;
}

}  // namespace mps
