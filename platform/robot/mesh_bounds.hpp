#pragma once
// The axis-aligned bounds of an STL mesh (binary or ASCII), in the mesh's own frame: what
// a collision mesh is reduced to.
#include <optional>
#include <span>
#include <string>

#include "platform/robot/robot_model.hpp"

namespace talus::platform {

// nullopt when the file cannot be read or holds no triangle; `error` then says why.
std::optional<Aabb> stl_bounds(const std::string& path, std::string& error);
// The same over a file's bytes.
std::optional<Aabb> stl_bounds(std::span<const char> bytes, std::string& error);

}  // namespace talus::platform
