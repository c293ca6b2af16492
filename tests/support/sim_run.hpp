#pragma once
// Records simulated missions for tests through the same path `talus sim` takes.
#include <gtest/gtest.h>

#include <string>

#include "demo_run.hpp"
#include "platform/cli/sessions.hpp"
#include "platform/config/config_reader.hpp"
#include "platform/config/named_config.hpp"
#include "platform/run_header.hpp"
#include "platform/sim/sim_documents.hpp"
#include "rt/crc32c.hpp"
#include "rt/log_reader.hpp"

namespace talus::testing {

// `world` and `robot`: built-in names or paths. Returns the exit code.
// `sim_config` replaces config/sim.yaml when given. `drive`: "scripted" (the world's
// scripted drive, tracked: what the perception tests measure along) or "planned".
// `faults`: a fault set or file (talus sim --faults). `mode`: "virtual" or "realtime".
inline int record_sim(const std::string& dir, const std::string& world, const std::string& robot,
                      std::uint64_t seed = 0, std::optional<double> duration_s = std::nullopt,
                      bool verify_after = true, const std::string& sim_config = "",
                      const std::string& drive = "scripted", const std::string& faults = "",
                      const std::string& mode = "virtual") {
  platform::cli::RecordRequest r;
  r.header.app = "sim";
  r.header.mode = mode;
  r.header.build = "test";
  r.header.seed = seed;
  platform::sim::add_sim_documents(r.header, {world, robot, sim_config, "", "", drive, faults});
  r.out_dir = dir;
  r.duration_s = duration_s;
  r.verify_after = verify_after;
  return platform::cli::record_run(r);
}

// A world of tests/worlds/.
inline std::string test_world(const std::string& name) {
  return std::string(TALUS_SOURCE_DIR) + "/tests/worlds/" + name + ".yaml";
}

// The number after `"key": ` in a summary.json text (NaN when absent).
inline double summary_number(const std::string& summary, const std::string& key) {
  const std::size_t at = summary.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(summary.substr(at + key.size() + 4));
}

// CRC-32C over the tick and payload of every record of one stream of a run's log, the
// stream named by its line in the header's stream table ("=input lidar/velodyne
// lidar_ingest"); 0 and a test failure when the log or the stream is not there.
inline std::uint32_t stream_digest(const std::string& log_path, const std::string& declaration) {
  std::string error;
  const auto header = platform::read_run_header(log_path, error);
  if (!header) {
    ADD_FAILURE() << error;
    return 0;
  }
  const std::size_t at = header->stream_table.find(declaration);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no stream " << declaration << " in " << header->stream_table;
    return 0;
  }
  const auto stream = static_cast<std::uint16_t>(std::stoul(header->stream_table.substr(header->stream_table.rfind("stream.", at) + 7)));
  rt::log::LogReader reader;
  reader.open(log_path);
  std::uint32_t crc = 0;
  while (const auto r = reader.next()) {
    if ((r->type == rt::log::RecordType::kInput || r->type == rt::log::RecordType::kOutput) && r->stream == stream) {
      crc = rt::crc32c(std::as_bytes(std::span(&r->tick, 1)), crc);
      crc = rt::crc32c(r->payload, crc);
    }
  }
  return crc;
}

}  // namespace talus::testing
