#include "detection_print.hpp"

#include <iostream>

namespace cp::app {

nlohmann::ordered_json detectionsJson(const std::string& source, int frame,
                                      const std::vector<perception::TagDetection>& dets) {
  nlohmann::ordered_json j{{"source", source}, {"frame", frame}, {"detections", nlohmann::ordered_json::array()}};
  for (const auto& d : dets) {
    nlohmann::ordered_json corners = nlohmann::ordered_json::array();
    for (const auto& c : d.corners) corners.push_back({c.x(), c.y()});
    j["detections"].push_back({{"id", d.id},
                               {"family", d.family},
                               {"hamming", d.hamming},
                               {"decision_margin", d.decision_margin},
                               {"center", {d.center.x(), d.center.y()}},
                               {"corners", corners}});
  }
  return j;
}

void printDetections(const std::string& source, int frame, const std::vector<perception::TagDetection>& dets) {
  std::cout << source << " frame " << frame << ": " << dets.size() << (dets.size() == 1 ? " tag" : " tags") << "\n";
  for (const auto& d : dets) {
    std::cout << "  id " << d.id << " (" << d.family << ") centre (" << d.center.x() << ", " << d.center.y()
              << ") margin " << d.decision_margin << " hamming " << d.hamming << "\n";
  }
}

}  // namespace cp::app
