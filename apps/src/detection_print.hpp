#pragma once
// How `corridor_push detect` prints one frame's detections: a JSON line
// (docs/formats.md) or a human-readable block.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "perception/tag_detector.hpp"

namespace cp::app {

/// {"source", "frame", "detections": [{id, family, hamming, decision_margin, center, corners}]}
nlohmann::ordered_json detectionsJson(const std::string& source, int frame,
                                      const std::vector<perception::TagDetection>& dets);

/// "<source> frame N: K tags", then one line per tag, to stdout.
void printDetections(const std::string& source, int frame, const std::vector<perception::TagDetection>& dets);

}  // namespace cp::app
