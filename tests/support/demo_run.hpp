#pragma once
// Records demo runs for tests through the same path `talus demo` takes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "platform/cli/sessions.hpp"

namespace talus::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The directories fresh_dir() made, removed at exit once every test of the process has
// passed (ctest runs each test in a process of its own); a failed test's are kept to look
// at. A mission's recording is hundreds of megabytes: a suite left gigabytes behind.
class FreshDirs {
 public:
  static FreshDirs& made() {
    static FreshDirs dirs;
    return dirs;
  }
  void add(const std::string& dir) { dirs_.push_back(dir); }
  ~FreshDirs() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    // Each directory and the files named after it beside it (a fault file, a world):
    // gathered first, removed after, so nothing is removed under the iteration.
    std::error_code ignored;
    std::vector<std::filesystem::path> doomed;
    for (const std::string& dir : dirs_) {
      const std::filesystem::path path(dir);
      for (const auto& entry : std::filesystem::directory_iterator(path.parent_path(), ignored)) {
        if (entry.path().filename().string().rfind(path.filename().string(), 0) == 0) doomed.push_back(entry.path());
      }
    }
    for (const auto& path : doomed) std::filesystem::remove_all(path, ignored);
  }

 private:
  FreshDirs() = default;
  std::vector<std::string> dirs_;
};

// A new empty directory under the system's temporary one, private to this process (two
// checkouts testing at once must not share it).
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("talus-test-" + std::to_string(::getpid()) + "-" + name)).string();
  std::filesystem::remove_all(dir);
  FreshDirs::made().add(dir);
  return dir;
}

// Records the demo with the repository's configuration; returns the exit code.
// `schedule_text` replaces config/demo/schedule.yaml when given.
inline int record_demo(const std::string& dir, const std::string& mode, rt::Tick ticks,
                       bool verify_after = false, const std::string& schedule_text = "") {
  platform::cli::RecordRequest r;
  r.header.app = "demo";
  r.header.mode = mode;
  r.header.build = "test";
  const std::string table = std::string(TALUS_SOURCE_DIR) + "/config/demo/schedule.yaml";
  const std::string config = std::string(TALUS_SOURCE_DIR) + "/config/demo/demo.yaml";
  r.header.add("schedule", table, schedule_text.empty() ? read_text(table) : schedule_text);
  r.header.add("config", config, read_text(config));
  r.out_dir = dir;
  r.ticks = ticks;
  r.verify_after = verify_after;
  return platform::cli::record_run(r);
}

}  // namespace talus::testing
