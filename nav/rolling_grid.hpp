#pragma once
// A window of cells of a fixed frame (the odometry frame) that moves with the robot, in
// D dimensions. Cell i of the infinite lattice (i = floor(p / resolution) per axis) is
// stored at slot i mod side of each axis — circular indexing — so moving the window
// copies nothing: it resets only the cells that left, which are exactly the slabs of
// slots the departed lattice coordinates used. Sized at construction; moving, reading and
// writing allocate nothing.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace talus::nav {

template <class T, std::size_t D>
class RollingGrid {
 public:
  using Index = std::array<std::int64_t, D>;  // a lattice cell
  using Sides = std::array<std::size_t, D>;

  // The window starts with its lowest corner at lattice cell 0 of every axis.
  RollingGrid(const Sides& sides, double resolution_m, const T& empty)
      : sides_(sides), resolution_m_(resolution_m), per_metre_(1 / resolution_m), empty_(empty), origin_{} {
    std::size_t total = 1;
    for (std::size_t d = 0; d < D; ++d) {
      strides_[d] = total;
      total *= sides_[d];
    }
    cells_.assign(total, empty_);
  }

  const Sides& sides() const noexcept { return sides_; }
  double resolution_m() const noexcept { return resolution_m_; }
  const Index& origin() const noexcept { return origin_; }  // the window's lowest lattice cell

  // floor(coordinate / resolution), inline (std::floor is a library call without SSE4.1);
  // coordinates beyond any window, and NaN, map far outside it.
  std::int64_t lattice(double coordinate_m) const noexcept {
    constexpr double kFar = 4e18;
    const double v = coordinate_m * per_metre_;
    if (!(v > -kFar && v < kFar)) return v > 0 ? static_cast<std::int64_t>(kFar) : -static_cast<std::int64_t>(kFar);
    const auto i = static_cast<std::int64_t>(v);
    return static_cast<double>(i) > v ? i - 1 : i;
  }
  bool contains(const Index& i) const noexcept {
    for (std::size_t d = 0; d < D; ++d) {
      if (i[d] < origin_[d] || i[d] >= origin_[d] + static_cast<std::int64_t>(sides_[d])) return false;
    }
    return true;
  }
  // Storage slot of a lattice cell inside the window (contains(i) must hold).
  std::size_t slot(const Index& i) const noexcept {
    std::size_t s = 0;
    for (std::size_t d = 0; d < D; ++d) s += wrap(i[d], d) * strides_[d];
    return s;
  }
  // The slot along axis `d` of lattice coordinate `i_d` (a ray walk steps from it without
  // a division per step).
  std::size_t wrap(std::int64_t i_d, std::size_t d) const noexcept {
    const auto side = static_cast<std::int64_t>(sides_[d]);
    return static_cast<std::size_t>(((i_d % side) + side) % side);
  }

  T& at(const Index& i) noexcept { return cells_[slot(i)]; }
  const T& at(const Index& i) const noexcept { return cells_[slot(i)]; }
  T& at_slot(std::size_t s) noexcept { return cells_[s]; }
  const T& at_slot(std::size_t s) const noexcept { return cells_[s]; }
  // Outside the window every cell reads empty.
  const T& get(const Index& i) const noexcept { return contains(i) ? cells_[slot(i)] : empty_; }

  // Moves the window's lowest corner to lattice cell `origin`; cells that leave read empty.
  void move_to(const Index& origin) noexcept {
    for (std::size_t d = 0; d < D; ++d) {
      const auto side = static_cast<std::int64_t>(sides_[d]);
      const std::int64_t shift = origin[d] - origin_[d];
      if (shift >= side || shift <= -side) {
        std::fill(cells_.begin(), cells_.end(), empty_);
        origin_ = origin;
        return;
      }
    }
    for (std::size_t d = 0; d < D; ++d) {
      const auto side = static_cast<std::int64_t>(sides_[d]);
      // The lattice coordinates along d in the old window but not in the new one.
      const std::int64_t lo = std::max(origin_[d], origin[d] + side), hi = std::min(origin_[d] + side, origin[d]);
      for (std::int64_t i = origin_[d]; i < origin_[d] + side; ++i) {
        if (i < hi || i >= lo) clear_slab(d, wrap(i, d));
      }
    }
    origin_ = origin;
  }
  // Centres the window on a point (metres, one per axis).
  // Every cell back to the empty value, where the window is.
  void forget() noexcept { std::fill(cells_.begin(), cells_.end(), empty_); }

  void centre_on(const std::array<double, D>& p) noexcept {
    Index origin{};
    for (std::size_t d = 0; d < D; ++d) origin[d] = lattice(p[d]) - static_cast<std::int64_t>(sides_[d] / 2);
    move_to(origin);
  }

 private:
  // Every cell whose slot along axis d is `s`.
  void clear_slab(std::size_t d, std::size_t s) noexcept {
    const std::size_t inner = strides_[d], outer = cells_.size() / (strides_[d] * sides_[d]);
    for (std::size_t o = 0; o < outer; ++o) {
      const auto first = cells_.begin() + static_cast<std::ptrdiff_t>(o * inner * sides_[d] + s * inner);
      std::fill(first, first + static_cast<std::ptrdiff_t>(inner), empty_);
    }
  }

  Sides sides_;
  Sides strides_{};
  double resolution_m_, per_metre_;
  T empty_;
  Index origin_;
  std::vector<T> cells_;
};

}  // namespace talus::nav
