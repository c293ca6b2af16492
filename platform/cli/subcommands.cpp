#include "platform/cli/subcommands.hpp"

#include <cstdio>
#include <exception>
#include <string>

#include "platform/cli/command_line.hpp"
#include "platform/config/config_reader.hpp"

namespace talus::platform::cli {

int run_subcommands(std::string_view program, const char* usage, std::span<const Subcommand> commands, int argc,
                    char** argv) {
  const std::string name(program);
  if (argc < 2 || std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "-h") {
    std::fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  try {
    for (const Subcommand& command : commands) {
      if (command.name == argv[1]) return command.run(argc - 2, argv + 2);
    }
    std::fprintf(stderr, "%s: unknown command '%s'\n\n%s", name.c_str(), argv[1], usage);
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const ConfigException& e) {
    std::fprintf(stderr, "%s: configuration rejected: %s\n", name.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return 1;
  }
}

}  // namespace talus::platform::cli
