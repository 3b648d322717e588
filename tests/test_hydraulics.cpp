// The hydraulics of a channel from its probe rows (mps/observers/hydraulics.hpp): the discharge
// is the slope of the cumulative volume, the steady time that of the 5 s drift test.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/observers/hydraulics.hpp"

namespace mps {
namespace {

const std::vector<std::string> columns{"t", "upstream_depth", "volume_in", "volume_out"};

// A filling reach: depth h(t) = h_inf - a exp(-t / T) with a seiche on top, the inflow
// delivering q exactly, the outflow q (1 - exp(-t / T)) (a period-tau oscillation on the
// volumes averages out over whole periods).
std::vector<std::vector<Real>> filling_reach(Real q, Real h_inf, Real a, Real T, Real t_end) {
  std::vector<std::vector<Real>> rows;
  for (int k = 0; k * 0.1 <= t_end + 1e-9; ++k) {
    const Real t = 0.1 * k;
    const Real seiche = 0.004 * std::sin(2 * M_PI * t / 1.0);
    rows.push_back({t, h_inf - a * std::exp(-t / T) + seiche, q * t + 1e-4 * std::sin(2 * M_PI * t),
                    q * (t - T * (1 - std::exp(-t / T)))});
  }
  return rows;
}

TEST(ChannelHydraulics, DischargeIsTheSlopeOfTheDeliveredVolume) {
  const Real q = 0.056125;
  const auto rows = filling_reach(q, 0.171, 0.02, 2.0, 30.0);
  const auto h = channel_hydraulics(columns, rows);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->t0, 25.0, 1e-9);
  EXPECT_NEAR(h->t1, 30.0, 1e-9);
  // the least-squares slope of A sin(2 pi t) over a window of W whole periods is -6 A / (pi W^2)
  EXPECT_NEAR(h->q_in, q - 6 * 1e-4 / (M_PI * 25), 1e-6);
  // q_out = q (1 - exp(-t/T)) is q within 1e-5 relative over 25-30 s
  EXPECT_NEAR(h->q_out, q, 1e-4 * q);
  // mean over whole seiche periods: the level itself
  EXPECT_NEAR(h->upstream_depth, 0.171, 1e-5);
  // the seiche's range as sampled every 0.1 s: 2 (0.004) sin(0.4 pi)
  EXPECT_NEAR(h->upstream_depth_max - h->upstream_depth_min, 0.008 * std::sin(0.4 * M_PI), 1e-6);
}

TEST(ChannelHydraulics, SteadyWhenTheFiveSecondMeanStopsDrifting) {
  // h = h_inf - a exp(-t/T): the mean over (t-5, t] minus the mean over (t-10, t-5] is
  // (a T / 5) (e^{5/T} - 1)^2 e^{-t/T} (the seiche's whole periods cancel), which falls below
  // the 0.5 mm drift at t = T ln(a T (e^{5/T} - 1)^2 / (5 drift)), 15.2 s here.
  const Real a = 0.02, T = 2.0;
  const auto rows = filling_reach(0.056, 0.171, a, T, 30.0);
  const Real found = first_steady_time(rows, 1);
  const Real expected = T * std::log(a * T * std::pow(std::exp(5 / T) - 1, 2) / (5 * steady_drift));
  EXPECT_NEAR(found, expected, 0.25);  // the 0.1 s sample spacing and the discrete windows
  EXPECT_FALSE(is_steady(std::span(rows).first(50), 1));  // 5 s of data cannot be steady
  EXPECT_TRUE(is_steady(rows, 1));
}

TEST(ChannelHydraulics, NothingWithoutTheChannelColumns) {
  const std::vector<std::vector<Real>> rows{{0, 1}, {0.1, 2}};
  EXPECT_FALSE(channel_hydraulics({"t", "max_speed"}, rows).has_value());
}

}  // namespace
}  // namespace mps
