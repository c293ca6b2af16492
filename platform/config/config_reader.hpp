#pragma once
// Typed, range-checked access to YAML configuration that names the file, line and key of
// every problem (DESIGN.md §5). Unknown keys are errors too: a misspelt knob silently
// left at its default is the worst kind of configuration bug.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>

#include "rt/schedule.hpp"

namespace talus::platform {

class ConfigException : public std::runtime_error {
 public:
  explicit ConfigException(rt::ConfigError error)
      : std::runtime_error(error.to_string()), error_(std::move(error)) {}
  const rt::ConfigError& error() const noexcept { return error_; }

 private:
  rt::ConfigError error_;
};

// The whole text of a configuration file; throws ConfigException when it cannot be read.
std::string read_config_text(const std::string& path);

class ConfigReader {
 public:
  // Parses `text`, reporting errors against `file`. Throws ConfigException.
  ConfigReader(const std::string& text, std::string file);
  // Reads and parses a file. Throws ConfigException (unreadable files too).
  static ConfigReader from_file(const std::string& path);

  const YAML::Node& root() const noexcept { return root_; }
  const std::string& file() const noexcept { return file_; }
  const std::string& text() const noexcept { return text_; }

  int line_of(const YAML::Node& node) const noexcept { return node.Mark().line + 1; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const;

  // The map at `key` of `map`; `path` is the dotted path of `map` for messages.
  YAML::Node map(const YAML::Node& parent, const std::string& key, const std::string& path) const;
  YAML::Node sequence(const YAML::Node& parent, const std::string& key, const std::string& path) const;
  void allow_only(const YAML::Node& map, const std::string& path,
                  std::initializer_list<const char*> keys) const;

  template <class T>
  T required(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, join(path, key), "missing");
    return convert<T>(node, join(path, key));
  }
  template <class T>
  T optional(const YAML::Node& map, const std::string& key, const std::string& path,
             T fallback) const {
    const YAML::Node node = map[key];
    return node ? convert<T>(node, join(path, key)) : fallback;
  }
  template <class T>
  T in_range(const YAML::Node& map, const std::string& key, const std::string& path, T value,
             T low, T high) const {
    if (value < low || value > high) {
      fail(map[key] ? map[key] : map, join(path, key),
           "value " + to_text(value) + " is outside [" + to_text(low) + ", " + to_text(high) + "]");
    }
    return value;
  }

  // required() and in_range() together: the common case of a bounded number.
  template <class T>
  T required_in_range(const YAML::Node& map, const std::string& key, const std::string& path, T low, T high) const {
    return in_range(map, key, path, required<T>(map, key, path), low, high);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  template <class T>
  T convert(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, "'" + (node.IsScalar() ? node.Scalar() : std::string("<") + kind(node) + ">") +
                          "' is not " + expected<T>());
    }
  }
  template <class T>
  static std::string to_text(T value) {
    if constexpr (std::is_same_v<T, std::string>) return value;
    else return std::to_string(value);
  }
  template <class T>
  static const char* expected() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) return "a non-negative integer";
    else if constexpr (std::is_integral_v<T>) return "an integer";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else return "a string";
  }
  static const char* kind(const YAML::Node& node);

  std::string file_;
  std::string text_;
  YAML::Node root_;
};

}  // namespace talus::platform
