#include "perception/background_model.hpp"

#include <opencv2/imgproc.hpp>

#include "core/errors.hpp"

namespace cp::perception {

BackgroundModel::BackgroundModel(const BackgroundParams& params) : params_(params) {
  if (params.threshold < 1 || params.threshold > 254)
    throw InputError("background: threshold must be 1..254 (got " + std::to_string(params.threshold) + ")");
}

void BackgroundModel::setBackground(const cv::Mat& frame) {
  if (frame.empty() || frame.depth() != CV_8U) throw InputError("background: frame must be a non-empty 8-bit image");
  background_ = frame.clone();
}

void BackgroundModel::learn(const cv::Mat& frame) {
  if (background_.empty() || background_.size() != frame.size() || background_.type() != frame.type()) {
    setBackground(frame);
    return;
  }
  cv::Mat up, down;
  cv::compare(frame, background_, up, cv::CMP_GT);    // 255 where the frame is brighter
  cv::compare(frame, background_, down, cv::CMP_LT);
  // compare() gives 255 per element; as 0/1 steps they move the median estimate.
  cv::subtract(background_, down / 255, background_);
  cv::add(background_, up / 255, background_);
}

cv::Mat BackgroundModel::difference(const cv::Mat& frame) const {
  if (background_.empty()) throw InputError("background: no background learned yet");
  if (frame.size() != background_.size() || frame.type() != background_.type())
    throw InputError("background: frame size/type differs from the background's");
  cv::Mat diff;
  cv::absdiff(frame, background_, diff);
  if (diff.channels() == 1) return diff;
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  cv::Mat maxdiff = ch[0];
  for (std::size_t i = 1; i < ch.size(); ++i) cv::max(maxdiff, ch[i], maxdiff);
  return maxdiff;
}

cv::Mat BackgroundModel::foreground(const cv::Mat& frame) const {
  cv::Mat mask;
  cv::threshold(difference(frame), mask, params_.threshold, 255, cv::THRESH_BINARY);
  return mask;
}

}  // namespace cp::perception
