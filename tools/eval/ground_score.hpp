#pragma once
// Scoring ground segmentation against SemanticKITTI labels: ground is road (40), parking
// (44), sidewalk (48), other-ground (49), lane-marking (60) and terrain (72); unlabeled (0)
// and outlier (1) are not scored. A point the segmenter leaves unknown counts as not
// ground: an estimator that abstains must not gain recall or lose false positives by it.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nav/ground_segmentation.hpp"

namespace talus::eval {

struct GroundScore {
  std::uint64_t true_positives = 0, false_positives = 0, false_negatives = 0, true_negatives = 0;
  std::uint64_t not_scored = 0;

  double precision() const noexcept;
  double recall() const noexcept;
  double f1() const noexcept;
  GroundScore& operator+=(const GroundScore& other) noexcept;
};

bool is_semantic_kitti_ground(std::uint16_t class_id) noexcept;

// `labels` (the segmenter's) and `classes` (SemanticKITTI's, one per point) are as long.
GroundScore score_ground(std::span<const nav::GroundLabel> labels, std::span<const std::uint16_t> classes) noexcept;

// A SemanticKITTI .label file: uint32 per point, the low 16 bits the class. nullopt with
// `error` (starting with the path) when unreadable or not a whole number of labels.
std::optional<std::vector<std::uint16_t>> read_semantic_kitti_labels(const std::string& path, std::string& error);

}  // namespace talus::eval
