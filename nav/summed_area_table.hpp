#pragma once
// A summed-area table (Crow 1984) over a square grid of cells: after build(), the sum of
// the values in any axis-aligned rectangle of cells costs four lookups. T needs +=, -=
// and a zero default. Sized at construction; clear() and build() allocate nothing.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace talus::nav {

// Cell index ranges, inclusive; empty when x0 > x1 or y0 > y1.
struct CellRect {
  std::int64_t x0, y0, x1, y1;
};

template <class T>
class SummedAreaTable {
 public:
  explicit SummedAreaTable(std::size_t cells_per_side)
      : side_(cells_per_side), table_((cells_per_side + 1) * (cells_per_side + 1)) {}

  void clear() noexcept { std::fill(table_.begin(), table_.end(), T{}); }
  // Before build(): the value of cell (x, y).
  T& cell(std::size_t x, std::size_t y) noexcept { return table_[at(x + 1, y + 1)]; }

  void build() noexcept {
    for (std::size_t y = 1; y <= side_; ++y) {
      for (std::size_t x = 1; x <= side_; ++x) {
        T& v = table_[at(x, y)];
        v += table_[at(x - 1, y)];
        v += table_[at(x, y - 1)];
        v -= table_[at(x - 1, y - 1)];
      }
    }
  }

  T sum(const CellRect& r) const noexcept {
    if (r.x0 > r.x1 || r.y0 > r.y1) return T{};
    const auto x0 = static_cast<std::size_t>(r.x0), y0 = static_cast<std::size_t>(r.y0);
    const auto x1 = static_cast<std::size_t>(r.x1) + 1, y1 = static_cast<std::size_t>(r.y1) + 1;
    T v = table_[at(x1, y1)];
    v -= table_[at(x0, y1)];
    v -= table_[at(x1, y0)];
    v += table_[at(x0, y0)];
    return v;
  }

 private:
  std::size_t at(std::size_t x, std::size_t y) const noexcept { return y * (side_ + 1) + x; }

  std::size_t side_;
  std::vector<T> table_;  // row 0 and column 0 stay zero
};

}  // namespace talus::nav
