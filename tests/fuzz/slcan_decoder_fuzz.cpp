// Any bytes, in any two chunks: the slcan decoder answers with events, never a crash;
// every frame it reports is a valid frame, and encoding it gives a line it decodes again
// to the same frame.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string_view>

#include "drivers/slcan_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using talus::drivers::SlcanEvent;
  const auto check = [](const SlcanEvent& event) {
    if (event.kind != SlcanEvent::Kind::kFrame) return;
    if (!event.frame.valid()) std::abort();
    std::array<char, talus::drivers::kSlcanMaxLine> line{};
    const std::size_t n = talus::drivers::encode_slcan(event.frame, line);
    if (n < 2) std::abort();
    const SlcanEvent again = talus::drivers::parse_slcan_line(std::string_view(line.data(), n - 1));
    if (again.kind != SlcanEvent::Kind::kFrame || !talus::drivers::same_on_the_wire(again.frame, event.frame)) std::abort();
  };
  const auto* bytes = reinterpret_cast<const char*>(data);
  const std::size_t split = size == 0 ? 0 : data[0] % (size + 1);
  talus::drivers::SlcanDecoder decoder;
  decoder.feed(std::span<const char>(bytes, split), check);
  decoder.feed(std::span<const char>(bytes + split, size - split), check);
  return 0;
}
