#include "tools/eval/ground_score.hpp"

#include "drivers/byte_order.hpp"

#include <fstream>
#include <iterator>

namespace talus::eval {

double GroundScore::precision() const noexcept {
  const std::uint64_t predicted = true_positives + false_positives;
  return predicted == 0 ? 0.0 : static_cast<double>(true_positives) / static_cast<double>(predicted);
}

double GroundScore::recall() const noexcept {
  const std::uint64_t actual = true_positives + false_negatives;
  return actual == 0 ? 0.0 : static_cast<double>(true_positives) / static_cast<double>(actual);
}

double GroundScore::f1() const noexcept {
  const double p = precision(), r = recall();
  return p + r == 0.0 ? 0.0 : 2 * p * r / (p + r);
}

GroundScore& GroundScore::operator+=(const GroundScore& other) noexcept {
  true_positives += other.true_positives;
  false_positives += other.false_positives;
  false_negatives += other.false_negatives;
  true_negatives += other.true_negatives;
  not_scored += other.not_scored;
  return *this;
}

bool is_semantic_kitti_ground(std::uint16_t class_id) noexcept {
  switch (class_id) {
    case 40: case 44: case 48: case 49: case 60: case 72: return true;
    default: return false;
  }
}

GroundScore score_ground(std::span<const nav::GroundLabel> labels, std::span<const std::uint16_t> classes) noexcept {
  GroundScore score;
  for (std::size_t i = 0; i < labels.size() && i < classes.size(); ++i) {
    if (classes[i] == 0 || classes[i] == 1) {
      ++score.not_scored;
      continue;
    }
    const bool predicted = labels[i] == nav::GroundLabel::kGround;
    const bool actual = is_semantic_kitti_ground(classes[i]);
    if (predicted && actual) ++score.true_positives;
    else if (predicted) ++score.false_positives;
    else if (actual) ++score.false_negatives;
    else ++score.true_negatives;
  }
  return score;
}

std::optional<std::vector<std::uint16_t>> read_semantic_kitti_labels(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot be read";
    return std::nullopt;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() % 4 != 0) {
    error = path + ": " + std::to_string(bytes.size()) + " bytes is not a whole number of 4-byte labels";
    return std::nullopt;
  }
  std::vector<std::uint16_t> classes(bytes.size() / 4);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const std::uint32_t label = drivers::load_le32(reinterpret_cast<const std::byte*>(bytes.data()) + 4 * i);
    classes[i] = static_cast<std::uint16_t>(label & 0xFFFF);
  }
  return classes;
}

}  // namespace talus::eval
