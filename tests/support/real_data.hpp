#pragma once
// DESIGN.md §9: real inputs (../shared/data) live outside the repository; tests read them
// through TALUS_DATA_DIR (default ../shared/data) and skip, naming the file, when absent.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace talus::testing {

inline std::filesystem::path data_dir() {
  const char* env = std::getenv("TALUS_DATA_DIR");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env)
                                        : std::filesystem::path(TALUS_DEFAULT_DATA_DIR);
}

// The real file's path, or nullopt (the caller skips, naming it).
inline std::optional<std::string> data_file(const std::string& relative) {
  const auto path = data_dir() / relative;
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  return path.string();
}

}  // namespace talus::testing

#define TALUS_REQUIRE_DATA_FILE(var, relative)                                         \
  const auto var##_found = ::talus::testing::data_file(relative);                      \
  if (!var##_found) {                                                                  \
    GTEST_SKIP() << "real data absent: " << (::talus::testing::data_dir() / relative) \
                 << " (set TALUS_DATA_DIR)";                                           \
  }                                                                                    \
  const std::string var = *var##_found
