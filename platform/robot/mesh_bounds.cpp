#include "platform/robot/mesh_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

namespace talus::platform {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 80;
constexpr std::size_t kBinaryTriangleBytes = 50;  // normal, 3 vertices (float32), attribute

void grow(Aabb& box, double x, double y, double z) {
  box.min_m = {std::min(box.min_m.x, x), std::min(box.min_m.y, y), std::min(box.min_m.z, z)};
  box.max_m = {std::max(box.max_m.x, x), std::max(box.max_m.y, y), std::max(box.max_m.z, z)};
}

Aabb empty_box() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {{inf, inf, inf}, {-inf, -inf, -inf}};
}

}  // namespace

std::optional<Aabb> stl_bounds(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open";
    return std::nullopt;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return stl_bounds(std::span<const char>(bytes), error);
}

std::optional<Aabb> stl_bounds(std::span<const char> bytes, std::string& error) {
  Aabb box = empty_box();
  std::size_t vertices = 0;
  // A binary file's size is exact; an ASCII one starts with "solid" and is not that size.
  std::uint32_t triangles = 0;
  if (bytes.size() >= kBinaryHeaderBytes + 4) std::memcpy(&triangles, bytes.data() + kBinaryHeaderBytes, 4);
  if (bytes.size() >= kBinaryHeaderBytes + 4 &&
      bytes.size() == kBinaryHeaderBytes + 4 + std::size_t{triangles} * kBinaryTriangleBytes) {
    for (std::uint32_t t = 0; t < triangles; ++t) {
      const char* triangle = bytes.data() + kBinaryHeaderBytes + 4 + std::size_t{t} * kBinaryTriangleBytes;
      for (std::size_t v = 0; v < 3; ++v) {
        float xyz[3];
        std::memcpy(xyz, triangle + 12 + v * 12, sizeof xyz);
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
          error = "a vertex is not a finite number";
          return std::nullopt;
        }
        grow(box, xyz[0], xyz[1], xyz[2]);
        ++vertices;
      }
    }
  } else {
    std::istringstream text(std::string(bytes.begin(), bytes.end()));
    for (std::string word; text >> word;) {
      if (word != "vertex") continue;
      double x = 0, y = 0, z = 0;
      if (!(text >> x >> y >> z)) break;
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        error = "a vertex is not a finite number";
        return std::nullopt;
      }
      grow(box, x, y, z);
      ++vertices;
    }
  }
  if (vertices == 0) {
    error = "no triangles (neither binary nor ASCII STL)";
    return std::nullopt;
  }
  return box;
}

}  // namespace talus::platform
