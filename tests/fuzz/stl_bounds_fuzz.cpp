// Any bytes as an STL collision mesh: bounds come out finite and ordered, or an error says
// why there are none; never a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "platform/robot/mesh_bounds.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto bounds = talus::platform::stl_bounds(std::span(reinterpret_cast<const char*>(data), size), error);
  if (!bounds) {
    if (error.empty()) std::abort();
    return 0;
  }
  const auto& lo = bounds->min_m;
  const auto& hi = bounds->max_m;
  for (const double v : {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}) {
    if (!std::isfinite(v)) std::abort();
  }
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) std::abort();
  return 0;
}
