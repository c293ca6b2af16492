#include "platform/robot/urdf_attribute_check.hpp"

#include <tinyxml.h>

#include <cstdlib>
#include <cstring>
#include <sstream>

#include "platform/config/config_reader.hpp"

namespace talus::platform {
namespace {

// The numeric attributes of URDF elements and how many numbers each holds.
struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;
};
constexpr NumericAttribute kNumeric[] = {
    {"origin", "xyz", 3}, {"origin", "rpy", 3},   {"axis", "xyz", 3},     {"box", "size", 3},
    {"cylinder", "radius", 1}, {"cylinder", "length", 1}, {"sphere", "radius", 1}, {"mesh", "scale", 3},
    {"limit", "lower", 1}, {"limit", "upper", 1}, {"limit", "effort", 1}, {"limit", "velocity", 1},
    {"mass", "value", 1},
};

int count_numbers(const char* text) {
  std::istringstream in(text);
  std::string piece;
  int count = 0;
  while (in >> piece) {
    char* end = nullptr;
    std::strtod(piece.c_str(), &end);
    if (end == piece.c_str() || *end != '\0') return -1;
    ++count;
  }
  return count;
}

// "joint imu_joint" for the nearest enclosing link or joint.
std::string owner_of(const TiXmlElement* element) {
  for (const TiXmlNode* n = element; n != nullptr; n = n->Parent()) {
    const TiXmlElement* e = n->ToElement();
    if (e != nullptr && (std::strcmp(e->Value(), "link") == 0 || std::strcmp(e->Value(), "joint") == 0)) {
      const char* name = e->Attribute("name");
      return std::string(e->Value()) + " " + (name != nullptr ? name : "(unnamed)");
    }
  }
  return "robot";
}

void check_element(const TiXmlElement* element, const std::string& file) {
  for (const NumericAttribute& numeric : kNumeric) {
    if (std::strcmp(element->Value(), numeric.element) != 0) continue;
    const char* value = element->Attribute(numeric.attribute);
    if (value == nullptr || count_numbers(value) == numeric.count) continue;
    std::string message = "'" + std::string(value) + "' is not " +
                          (numeric.count == 1 ? std::string("a number") : std::to_string(numeric.count) + " numbers");
    if (std::strstr(value, "$(") != nullptr) message += " (an unexpanded xacro substitution: run xacro on the file first)";
    throw ConfigException({{file, element->Row()},
                           owner_of(element) + ": " + numeric.element + " " + numeric.attribute,
                           message});
  }
  for (const TiXmlElement* child = element->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    check_element(child, file);
  }
}

}  // namespace

void check_urdf_attributes(const std::string& text, const std::string& file) {
  TiXmlDocument document;
  document.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (document.Error()) {
    throw ConfigException({{file, document.ErrorRow()}, "xml", document.ErrorDesc()});
  }
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr || std::strcmp(robot->Value(), "robot") != 0) {
    throw ConfigException({{file, robot != nullptr ? robot->Row() : 1}, "robot", "the document's root is not <robot>"});
  }
  check_element(robot, file);
}

}  // namespace talus::platform
