// Cell-linked list against the brute-force oracle (after CompactNSearch's demo), with random
// particles and particles placed exactly on cell borders and corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "mps/neighbour_search.hpp"

namespace mps {
namespace {

struct Points {
  std::vector<double> x, y;
};

Points random_points(int n, Box box, double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y);
  Points p;
  for (int k = 0; k < n; ++k) {
    p.x.push_back(ux(rng));
    p.y.push_back(uy(rng));
  }
  // on cell borders and corners, and at distances of exactly h from one another
  for (int k = 0; k < 40; ++k) {
    p.x.push_back(box.min.x + (k % 7) * h);
    p.y.push_back(box.min.y + (k % 5) * h);
    p.x.push_back(box.min.x + (k % 6) * h);
    p.y.push_back(uy(rng));
  }
  return p;
}

std::vector<std::vector<int>> brute_force(const Points& s, const Points& t, double radius, bool same) {
  std::vector<std::vector<int>> out(t.x.size());
  for (std::size_t i = 0; i < t.x.size(); ++i)
    for (std::size_t j = 0; j < s.x.size(); ++j) {
      const double dx = s.x[j] - t.x[i], dy = s.y[j] - t.y[i];
      if (dx * dx + dy * dy < radius * radius && !(same && i == j)) out[i].push_back(static_cast<int>(j));
    }
  return out;
}

/// Puts the points in the order of a grid of cells of side h over box (the sources' order).
CellGrid grid_order(Points& p, Box box, double h) {
  CellGrid grid;
  grid.reset(box, h);
  grid.bin(p.x.data(), p.y.data(), static_cast<int>(p.x.size()));
  std::vector<double> scratch;
  apply_order(p.x, grid.order(), scratch);
  apply_order(p.y, grid.order(), scratch);
  return grid;
}

TEST(NeighbourSearch, SameSetMatchesBruteForce) {
  const Box box{{-0.1, 0.2}, {0.5, 0.6}};
  const double radius = 0.035;
  Points p = random_points(3000, box, radius, 7);
  const CellGrid grid = grid_order(p, box, radius);
  NeighbourList list;
  list.reset(static_cast<int>(p.x.size()), 256);
  find_neighbours(grid, p.x.data(), p.y.data(), p.x.data(), p.y.data(), static_cast<int>(p.x.size()), nullptr, radius, true, list);
  ASSERT_FALSE(list.overflow);
  const auto oracle = brute_force(p, p, radius, true);
  long pairs = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    std::vector<int> got(list.of(static_cast<int>(i)).begin(), list.of(static_cast<int>(i)).end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, oracle[i]) << "particle " << i << " at (" << p.x[i] << ", " << p.y[i] << ")";
    pairs += static_cast<long>(got.size());
  }
  EXPECT_GT(pairs, 3000);  // the check saw real neighbourhoods
}

TEST(NeighbourSearch, OtherSetWithMaskMatchesBruteForce) {
  const Box box{{0, 0}, {0.3, 0.2}};
  const double radius = 0.02;
  Points s = random_points(2000, box, radius, 11), t = random_points(500, box, radius, 13);
  const CellGrid grid = grid_order(s, box, radius);
  std::vector<std::uint8_t> active(t.x.size());
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = i % 3 != 0;
  NeighbourList list;
  list.reset(static_cast<int>(t.x.size()), 256);
  find_neighbours(grid, s.x.data(), s.y.data(), t.x.data(), t.y.data(), static_cast<int>(t.x.size()), active.data(), radius, false, list);
  const auto oracle = brute_force(s, t, radius, false);
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    std::vector<int> got(list.of(static_cast<int>(i)).begin(), list.of(static_cast<int>(i)).end());
    std::sort(got.begin(), got.end());
    if (active[i]) ASSERT_EQ(got, oracle[i]) << "target " << i;
    else ASSERT_TRUE(got.empty());
  }
}

/// The lists of `t`'s targets among `s`'s sources, built on a grid of `s` (already in its order).
NeighbourList build(const Points& s, const Points& t, Box box, double radius, bool same) {
  CellGrid grid;
  grid.reset(box, radius);
  grid.bin(s.x.data(), s.y.data(), static_cast<int>(s.x.size()));
  for (std::size_t k = 0; k < s.x.size(); ++k) EXPECT_EQ(grid.order()[k], static_cast<int>(k)) << "not in grid order";
  NeighbourList list;
  list.reset(static_cast<int>(t.x.size()) + 50, 256);  // room past the targets, as the solver's lists have
  find_neighbours(grid, s.x.data(), s.y.data(), t.x.data(), t.y.data(), static_cast<int>(t.x.size()), nullptr, radius, same, list);
  return list;
}

std::vector<std::vector<int>> rows(const NeighbourList& list, int n) {
  std::vector<std::vector<int>> out;
  for (int i = 0; i < n; ++i) out.emplace_back(list.of(i).begin(), list.of(i).end());
  return out;
}

// Points erased with the others' order kept (the outfall, FluidParticles::erase): the lists with
// the erased targets' rows and sources taken out equal, entry for entry and in order, the lists a
// build at the same positions makes of the remaining points (the sum order of every operator).
TEST(NeighbourSearch, ListsWithErasedPointsTakenOutEqualABuildOfTheRest) {
  const Box box{{0, 0}, {0.4, 0.3}};
  const double radius = 0.03;
  Points p = random_points(2500, box, radius, 17), walls = random_points(300, box, radius, 19);
  grid_order(p, box, radius);
  grid_order(walls, box, radius);
  NeighbourList ff = build(p, p, box, radius, true), fw = build(walls, p, box, radius, false), wf = build(p, walls, box, radius, false);
  // erase every 7th point and a run of neighbours: old index -> new (-1 erased), kept -> old
  const int n = static_cast<int>(p.x.size());
  std::vector<int> new_index(n), kept;
  Points rest;
  for (int j = 0; j < n; ++j) {
    const bool gone = j % 7 == 3 || (j >= 1200 && j < 1210);
    new_index[j] = gone ? -1 : static_cast<int>(kept.size());
    if (gone) continue;
    kept.push_back(j);
    rest.x.push_back(p.x[j]);
    rest.y.push_back(p.y[j]);
  }
  NeighbourList tmp;
  erase_from_lists(ff, &kept, new_index.data(), tmp);
  erase_from_lists(fw, &kept, nullptr, tmp);
  erase_from_lists(wf, nullptr, new_index.data(), tmp);
  const int m = static_cast<int>(kept.size());
  ASSERT_LT(m, n - 300);
  EXPECT_EQ(rows(ff, m), rows(build(rest, rest, box, radius, true), m));
  EXPECT_EQ(rows(fw, m), rows(build(walls, rest, box, radius, false), m));
  const int nw = static_cast<int>(walls.x.size());
  EXPECT_EQ(rows(wf, nw), rows(build(rest, walls, box, radius, false), nw));
  long pairs = 0;
  for (int i = 0; i < m; ++i) pairs += ff.count[i];
  EXPECT_GT(pairs, 10 * m);  // real neighbourhoods
}

TEST(NeighbourSearch, CountingSortIsStableAndGroupsCells) {
  const Box box{{0, 0}, {1, 1}};
  Points p = random_points(500, box, 0.1, 3);
  CellGrid grid;
  grid.reset(box, 0.1);
  grid.bin(p.x.data(), p.y.data(), static_cast<int>(p.x.size()));
  const auto& order = grid.order();
  auto cell = [&](int k) { return grid.cell_y(p.y[k]) * grid.nx() + grid.cell_x(p.x[k]); };
  for (std::size_t k = 1; k < order.size(); ++k) {
    ASSERT_LE(cell(order[k - 1]), cell(order[k]));
    if (cell(order[k - 1]) == cell(order[k])) ASSERT_LT(order[k - 1], order[k]);  // stable
  }
}

TEST(NeighbourSearch, OverflowIsReported) {
  const Box box{{0, 0}, {1, 1}};
  Points p;
  for (int k = 0; k < 50; ++k) {
    p.x.push_back(0.5 + 1e-4 * k);
    p.y.push_back(0.5);
  }
  CellGrid grid;
  grid.reset(box, 0.1);
  grid.bin(p.x.data(), p.y.data(), 50);
  NeighbourList list;
  list.reset(50, 10);
  find_neighbours(grid, p.x.data(), p.y.data(), p.x.data(), p.y.data(), 50, nullptr, 0.1, true, list);
  EXPECT_TRUE(list.overflow);
  EXPECT_EQ(list.count[0], 10);
}

}  // namespace
}  // namespace mps
