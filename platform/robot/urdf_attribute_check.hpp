#pragma once
// urdfdom reports a number it cannot parse without its line, and sometimes without the
// element it belongs to. Before urdfdom reads a file, this check walks the XML (tinyxml,
// the parser urdfdom itself uses) and names the file, line, link or joint and attribute of
// the first number that does not parse — an unexpanded xacro `$(optenv …)` above all.
#include <string>

namespace talus::platform {

// Throws ConfigException on malformed XML or on the first bad numeric attribute.
void check_urdf_attributes(const std::string& text, const std::string& file);

}  // namespace talus::platform
