// Rolling grids: cells keep their values while they stay in the window, read empty once
// they have left it (and when they come back), a jump past the window clears it, negative
// lattice coordinates wrap like positive ones, and moving allocates nothing.
#include "nav/rolling_grid.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "rt/allocation_counter.hpp"

namespace talus::nav {
namespace {

using Grid2 = RollingGrid<int, 2>;

// Writes x * 1000 + y into every cell of the window.
void number_cells(Grid2& grid) {
  for (std::int64_t y = grid.origin()[1]; y < grid.origin()[1] + 4; ++y) {
    for (std::int64_t x = grid.origin()[0]; x < grid.origin()[0] + 5; ++x) grid.at({x, y}) = static_cast<int>(x * 1000 + y);
  }
}

TEST(RollingGrid, CellsStayPutAsTheWindowMovesAndLeaveEmpty) {
  Grid2 grid({5, 4}, 0.5, -1);
  number_cells(grid);
  grid.move_to({2, -1});  // two cells along +x, one along -y
  EXPECT_EQ(grid.get({2, 0}), 2000);
  EXPECT_EQ(grid.get({4, 2}), 4002);
  EXPECT_EQ(grid.get({3, -1}), -1);  // came in: empty
  EXPECT_EQ(grid.get({6, 1}), -1);   // came in: empty
  EXPECT_EQ(grid.get({1, 1}), -1);   // left: outside
  EXPECT_FALSE(grid.contains({1, 1}));
  grid.move_to({0, 0});              // back: what left does not come back
  EXPECT_EQ(grid.get({0, 0}), -1);
  EXPECT_EQ(grid.get({1, 2}), -1);
  EXPECT_EQ(grid.get({2, 2}), 2002);
  EXPECT_EQ(grid.get({4, 2}), 4002);
}

TEST(RollingGrid, AJumpPastTheWindowClearsIt) {
  Grid2 grid({5, 4}, 0.5, -1);
  number_cells(grid);
  grid.move_to({3, 10});
  for (std::int64_t y = 10; y < 14; ++y) {
    for (std::int64_t x = 3; x < 8; ++x) EXPECT_EQ(grid.get({x, y}), -1) << x << "," << y;
  }
}

TEST(RollingGrid, CentresOnPointsOfEitherSign) {
  RollingGrid<int, 3> grid({4, 4, 2}, 1.0, 0);
  grid.centre_on({-10.2, 3.7, -0.5});
  EXPECT_EQ(grid.origin(), (RollingGrid<int, 3>::Index{-13, 1, -2}));
  EXPECT_TRUE(grid.contains({-11, 3, -1}));
  grid.at({-11, 3, -1}) = 7;
  grid.at({-13, 1, -2}) = 9;
  grid.centre_on({-9.2, 3.7, -0.5});  // one cell along +x: x = -13 leaves
  EXPECT_EQ(grid.get({-11, 3, -1}), 7);
  EXPECT_EQ(grid.get({-13, 1, -2}), 0);
  EXPECT_EQ(grid.lattice(-0.01), -1);
  EXPECT_EQ(grid.lattice(0.99), 0);
}

TEST(RollingGrid, MovingAllocatesNothing) {
  RollingGrid<float, 3> grid({16, 64, 64}, 1.0, 0.f);
  const std::uint64_t before = rt::allocation_counter::count();
  rt::allocation_counter::arm();
  for (int i = 0; i < 100; ++i) grid.centre_on({0.0, 0.7 * i, -0.3 * i});
  rt::allocation_counter::disarm();
  EXPECT_EQ(rt::allocation_counter::count(), before);
}

}  // namespace
}  // namespace talus::nav
