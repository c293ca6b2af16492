#include "platform/config/config_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace talus::platform {

ConfigReader::ConfigReader(const std::string& text, std::string file)
    : file_(std::move(file)), text_(text) {
  try {
    root_ = YAML::Load(text_);
  } catch (const YAML::ParserException& e) {
    throw ConfigException({{file_, e.mark.line + 1}, "(syntax)", e.msg});
  }
  if (!root_.IsMap()) throw ConfigException({{file_, 1}, "(document)", "expected a map of keys"});
}

std::string read_config_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigException({{path, 0}, "(file)", "cannot be read"});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ConfigReader ConfigReader::from_file(const std::string& path) { return ConfigReader(read_config_text(path), path); }

void ConfigReader::fail(const YAML::Node& at, const std::string& key,
                        const std::string& message) const {
  throw ConfigException({{file_, line_of(at)}, key, message});
}

YAML::Node ConfigReader::map(const YAML::Node& parent, const std::string& key,
                             const std::string& path) const {
  const YAML::Node node = parent[key];
  if (!node) fail(parent, join(path, key), "missing");
  if (!node.IsMap()) fail(node, join(path, key), "expected a map");
  return node;
}

YAML::Node ConfigReader::sequence(const YAML::Node& parent, const std::string& key,
                                  const std::string& path) const {
  const YAML::Node node = parent[key];
  if (!node) fail(parent, join(path, key), "missing");
  if (!node.IsSequence()) fail(node, join(path, key), "expected a list");
  return node;
}

void ConfigReader::allow_only(const YAML::Node& map, const std::string& path,
                              std::initializer_list<const char*> keys) const {
  std::vector<std::string> seen;
  for (const auto& entry : map) {
    const std::string name = entry.first.as<std::string>();
    // yaml-cpp keeps duplicate keys silently; a second value would be ignored.
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      fail(entry.first, join(path, name), "given twice");
    }
    seen.push_back(name);
    bool known = false;
    for (const char* k : keys) known = known || name == k;
    if (!known) {
      std::string list;
      for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
      fail(entry.first, join(path, name), "unknown key (expected one of: " + list + ")");
    }
  }
}

const char* ConfigReader::kind(const YAML::Node& node) {
  if (node.IsMap()) return "map";
  if (node.IsSequence()) return "list";
  if (node.IsNull()) return "empty";
  return "value";
}

}  // namespace talus::platform
