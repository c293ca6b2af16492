#pragma once
// The front door of a multi-command executable (talus, talus-eval): `PROGRAM COMMAND
// [options]`, usage on --help or no command, and the exit codes of DESIGN.md §6 — 2 for
// bad usage or configuration, 1 for any other failure — whatever the command throws.
#include <span>
#include <string_view>

namespace talus::platform::cli {

struct Subcommand {
  std::string_view name;
  int (*run)(int argc, char** argv);  // the arguments after the command's name
};

int run_subcommands(std::string_view program, const char* usage, std::span<const Subcommand> commands, int argc,
                    char** argv);

}  // namespace talus::platform::cli
