#pragma once
// The one loop policy of the solver: OpenMP over particles, static schedule (deterministic, so a
// restarted run repeats the uninterrupted one to the last bit). Operators are per-particle
// functions of i and its neighbours; these helpers own the loop.
#include <algorithm>
#include <array>
#include <type_traits>

#include "mps/types.hpp"

namespace mps {

// Each thread calls its own copy of the function object: its captures are then locals the
// compiler may keep in registers, not shared memory that every store of the loop might alias.
template <class F>
void for_each_particle(int n, F&& f) {
#pragma omp parallel
  {
    std::decay_t<F> g = f;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) g(i);
  }
}

/// max over i of f(i) (>= 0 values; returns 0 for n = 0).
template <class F>
Real max_over_particles(int n, F&& f) {
  Real m = 0;
#pragma omp parallel for schedule(static) reduction(max : m)
  for (int i = 0; i < n; ++i) m = std::max(m, f(i));
  return m;
}

/// The componentwise max over i of f(i), an array of K values (the max of 0 and them).
template <std::size_t K, class F>
std::array<Real, K> max_over_particles_each(int n, F&& f) {
  Real m[K] = {};
#pragma omp parallel reduction(max : m[:K])
  {
    std::decay_t<F> g = f;
#pragma omp for schedule(static)
  for (int i = 0; i < n; ++i) {
    const std::array<Real, K> v = g(i);
    for (std::size_t k = 0; k < K; ++k) m[k] = std::max(m[k], v[k]);
  }
  }
  std::array<Real, K> out;
  for (std::size_t k = 0; k < K; ++k) out[k] = m[k];
  return out;
}

/// number of i with f(i) true.
template <class F>
long count_over_particles(int n, F&& f) {
  long c = 0;
#pragma omp parallel for schedule(static) reduction(+ : c)
  for (int i = 0; i < n; ++i) c += f(i) ? 1 : 0;
  return c;
}

}  // namespace mps
