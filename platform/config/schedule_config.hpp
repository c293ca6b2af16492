#pragma once
// Reads config/schedule.yaml (or any table given with --schedule) into rt::ScheduleSpec.
#include <string>

#include "rt/schedule.hpp"

namespace talus::platform {

// Throws ConfigException naming file, line and key.
rt::ScheduleSpec parse_schedule(const std::string& text, const std::string& file);

// Parses and validates against the application's tasks; throws ConfigException.
rt::Schedule load_validated_schedule(const std::string& text, const std::string& file,
                                     const std::vector<std::string>& known_tasks);

// An application whose `downstream` task reads `upstream`'s output directly (not through a
// LET channel) requires them chained in one rate group; throws ConfigException otherwise.
void require_chain(const rt::Schedule& schedule, const std::string& file, const std::string& upstream,
                   const std::string& downstream);
// Throws ConfigException unless `writer` and `reader` run in one rate group.
void require_one_thread(const rt::Schedule& schedule, const std::string& file, const std::string& writer,
                        const std::string& reader);

}  // namespace talus::platform
