#pragma once
// The documents a simulated run is made of, as `talus sim`, the tests and the evaluation
// tools all read them: the world, the robot's YAML and URDF, the simulator's, the
// navigation stack's and the schedule's configuration. A run's log carries them all.
#include <string>

#include "platform/run_header.hpp"

namespace talus::platform::sim {

struct SimDocuments {
  std::string world = "mine";   // built-in name or path
  std::string robot = "husky";  // built-in name or path
  std::string sim_config;       // paths; empty: the file of that name in config/
  std::string navigation;
  std::string schedule;
  std::string drive = "scripted";  // the world's scripted drive, tracked; or "planned"
  std::string faults;              // built-in fault set (config/faults/) or path; empty: none
};

// Adds the documents to `header`, the drive as a document of its own ("drive"), and the
// fault script ("faults", empty text without one). Throws ConfigException naming a file it
// cannot read.
void add_sim_documents(RunHeader& header, const SimDocuments& documents);

}  // namespace talus::platform::sim
