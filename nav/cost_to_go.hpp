#pragma once
// The mid-range planner (DESIGN.md §3): a grid search on the mid-range costmap from the
// goal outwards — Dijkstra's algorithm over 8-connected cells with integer costs and a
// bucket queue (Dial's), O(cells) — that gives every cell of the window its cost to go.
// The local planner reads that field at its primitives' ends, as progress; the path down
// its gradient from the robot is the plan, for pictures and for whoever wants one.
//
// What a cell costs to cross, per metre, is judged at the heading of the move: the
// search's eight moves are the layers' eight headings, so a gap the robot fits through
// lengthwise stays open where the worst heading would close it. Each cell is taken from
// the finest layer that sees it:
//   - the short range's fused costmap, where it has seen the cell: the best of its 0.1 m
//     cells under the mid cell (a gap the coarse footprint closes stays open), blocked
//     where all it saw there is lethal. Where its view has no return now (the blind
//     radius, a shadow, the far side of a crest) its last traversable verdict on the cell
//     stands, unless the mid range sees a negative there: a gap stays open as the robot
//     drives into it (the Telemax through the mine's 1.1 m passage, which it had turned
//     back from). Where the short range never saw the cell traversable, the mid range's
//     steps there came from grazing views and cost the unknown rate; its negatives still
//     block, and so do its steps where the long range sees a wall (beside the robot,
//     where no beam of the short range's ring reached a tunnel's wall, the way led
//     through it into the unseen rock behind);
//   - the mid range, out to trusted_m from the robot: a lethal cell cannot be entered —
//     unless roughness or slope alone made it lethal, which at these coarse cells and
//     registered scans is as often the registration's noise as the ground's (the mine's
//     rough floor reads so in bands across the tunnel), so it costs the most a
//     traversable one does and the short range decides; an unseen one with the negative
//     reason (ground around it, none under: a rim, a hole) cannot be entered either, as
//     the local planner will not enter it;
//   - beyond trusted_m the mid range sees the ground at grazing angles, and its steps and
//     negatives there are as often a crest's shadow or the foot of a slope as a hole (the
//     mine's 12° ramp down from a landing reads as a maze of them): only the long range's
//     walls block, and the cells the mid range last judged from within trusted_m a step,
//     as long as it still calls them lethal — a wall the robot drove past stays a wall once
//     it is farther (the long range's wall grid has gaps a metre wide where its beams
//     barely reached a wall's top: in the mine the way led back through one, into the rock,
//     and the Husky circled at the end of leg 1); any other lethal cell costs the most.
// An unknown cell costs unknown_factor, so the search explores the unseen rather than give
// up but prefers ground it has seen; a traversable one 1 + cost_weight × cost/252.
// Where the wheels slipped — a non-geometric hazard no layer sees: mud, sand, ice; the
// odometry multiplexer says so (nav/odometry_mux.hpp) — the cells marked (mark_slip) cost
// at least slip_factor, so the way leads round them where there is one, and through them,
// as through any ground, where there is none.
// Beyond the window nothing is known, so a way may leave it and come back: every edge cell
// starts with the straight-line distance on to the goal at the unknown rate — the only
// way to a goal beyond the window, and the way round a tunnel that turns outside it. The
// cells within free_radius_m of the robot are never lethal to it, unless the long range
// sees a wall there: the robot is there already, and the short range, not this coarse
// layer, says whether it may move.
//
// The search stops once it has settled the robot's cell and every cell the local planner
// could reach from it (reach_m); what lies farther keeps an upper bound, which is all the
// local planner needs to see it as no progress. Recomputed whole at each replan (an
// incremental D* Lite would repair instead; the whole search fits its budget).
// The window is the costmap grid's: same cells, same origin. Sized at construction; a
// plan allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "nav/cell_cost.hpp"
#include "nav/planar_motion.hpp"
#include "nav/progress_field.hpp"
#include "nav/rolling_grid.hpp"
#include "nav/settling.hpp"
#include "nav/short_range_layer.hpp"

namespace talus::nav {

struct CostToGoConfig {
  double cost_weight = 2.0;     // a cell of cost 252 costs 1 + this per metre
  double unknown_factor = 1.5;  // an unseen cell's cost per metre
  double free_radius_m = 1.0;
  double trusted_m = 10.0;  // farther from the robot, only the long range's walls block
  double reach_m = 10.0;        // settled around the robot at least this far
  double slip_factor = 6.0;     // a cell where the wheels slipped, per metre
  double slip_mark_m = 2.5;     // marked round the robot when its wheels slip: the verdict
                                // comes a consistency window late, and mud is wider than a footprint
};

class CostToGo final : public ProgressField {
 public:
  using CostGrid = RollingGrid<std::array<CellCost, kHeadings>, 2>;
  using WallGrid = RollingGrid<CellCost, 2>;  // the long range's (long_range_layer.hpp)
  // The short range's fused costmap, centred on the robot at its pose.
  struct NearView {
    const Costmap& costmap;
    std::size_t cells_per_side;
    double resolution_m;
  };

  CostToGo(const CostToGoConfig& config, std::size_t cells_per_side, double resolution_m);

  // Plans toward (goal_x_m, goal_y_m) over `costs` (this planner's size and resolution)
  // for a robot at (robot_x_m, robot_y_m), with the long range's `walls` and, where it has
  // seen, the short range's `near` view; all in the costmap grid's frame.
  void plan(const CostGrid& costs, const WallGrid& walls, const NearView* near, double goal_x_m, double goal_y_m,
            double robot_x_m, double robot_y_m) noexcept;

  // The cost to go in metres of easy ground, bilinear between cell centres; in a cell no
  // way leads to, from the best cell within two that one does; +infinity where none does
  // or outside the window.
  double at(double x_m, double y_m) const noexcept override;
  // The plan: from (x_m, y_m) down the gradient, a point a cell, until the goal or the
  // window's edge, at most out.size() points. Returns how many.
  std::size_t path(double x_m, double y_m, std::span<Pose2D> out) const noexcept;

  // The wheels slip at (x_m, y_m): the window's cells within slip_mark_m are marked, from
  // the next plan on, for as long as they stay in the window.
  void mark_slip(double x_m, double y_m) noexcept;
  // Forgets where the short range saw the ground traversable (the maps are rebuilt).
  void forget() noexcept { seen_traversable_.forget(); }
  bool slipped_at(double x_m, double y_m) const noexcept;

  bool goal_in_window() const noexcept { return goal_in_window_; }
  std::uint64_t cells_settled() const noexcept { return settled_; }  // in the last plan

 private:
  static constexpr std::uint32_t kInfinite = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  static constexpr double kUnitsPerCell = 100;  // integer cost of one cell's straight step on easy ground
  static constexpr int kNearbyCells = 2;         // at() looks this far for a cell the search reached

  // Where the short range has seen a cell, its verdict replaces the mid range's; where it
  // does not see it now but last saw it traversable, that verdict; where it never has, the
  // mid range's steps cost `unknown`.
  void overlay(const NearView& near, const CostGrid& costs, const WallGrid& walls, std::uint16_t unknown) noexcept;
  // Whether the long range sees a wall at window cell (u, v).
  bool wall_at(const WallGrid& walls, std::int64_t u, std::int64_t v) const noexcept;
  // The centre of lattice cell `lattice` along either axis.
  double centre_m(std::int64_t lattice) const noexcept;
  // The integer cost of entering a traversable cell of `cost` straight.
  std::uint16_t traversable_step(std::uint8_t cost) const noexcept;
  void link(std::uint32_t cell, std::uint32_t distance) noexcept;
  void unlink(std::uint32_t cell) noexcept;
  // The window cell holding (x_m, y_m), or kNone.
  std::uint32_t cell_at(double x_m, double y_m) const noexcept;

  CostToGoConfig config_;
  std::size_t side_;
  double resolution_m_;
  CostGrid::Index origin_{};
  // A heading and its reverse: the 8-connected moves' four directions.
  static constexpr std::size_t kAxes = kHeadings / 2;

  // Blocked whichever way it is entered.
  bool blocked(std::uint32_t cell) const noexcept;

  // Per cell and axis: the cost of crossing it straight along that axis (the footprint at
  // that heading); 0: blocked.
  std::vector<std::uint16_t> step_;
  // Per cell of the odometry frame, in the window: 1 where the mid range last judged it a
  // step from within trusted_m (see the header).
  RollingGrid<std::uint8_t, 2> step_seen_near_;
  RollingGrid<std::uint8_t, 2> slipped_;  // 1 where the wheels slipped
  // Per cell of the odometry frame, in the window, and axis: the step the short range gave
  // it when it last saw it traversable; kNotSeen where it has not, or saw it lethal since.
  static constexpr std::uint16_t kNotSeen = std::numeric_limits<std::uint16_t>::max();
  RollingGrid<std::array<std::uint16_t, kAxes>, 2> seen_traversable_;
  std::vector<std::uint32_t> distance_;  // per cell, in cost units
  std::vector<std::uint32_t> next_, previous_;  // the bucket lists
  std::vector<std::uint32_t> buckets_;
  bool goal_in_window_ = false;
  std::uint64_t settled_ = 0;
};

}  // namespace talus::nav
