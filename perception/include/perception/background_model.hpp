#pragma once
// A model of the empty scene, to segment the object against. Learn it before
// the push (frames without robot and object, e.g. the simulator's
// renderBackground(), or a running median over frames where the object sits
// still, which forgets what moves).
#include <opencv2/core.hpp>

namespace cp::perception {

struct BackgroundParams {
  /// A pixel is foreground when any colour channel differs from the
  /// background by more than this (0..255). Above sensor noise (a few grey
  /// levels) and below the contrast of the object against the floor.
  int threshold = 28;
};

class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundParams& params = {});

  /// Replaces the model by this frame (the scene without robot and object).
  void setBackground(const cv::Mat& frame);
  /// Running-median update: every pixel moves one grey level towards the
  /// frame, so a still scene converges to its median and passing objects
  /// fade out. The first frame initialises the model.
  void learn(const cv::Mat& frame);
  bool ready() const { return !background_.empty(); }
  const cv::Mat& background() const { return background_; }

  /// CV_8UC1 mask, 255 where `frame` differs from the background. Throws
  /// cp::InputError when the model is empty or the frame does not match it
  /// in size or channels.
  cv::Mat foreground(const cv::Mat& frame) const;
  /// CV_8UC1, the largest colour channel's absolute difference from the
  /// background (what `foreground` thresholds). Throws as `foreground` does.
  cv::Mat difference(const cv::Mat& frame) const;
  /// The grey-level difference above which a pixel is foreground.
  int threshold() const { return params_.threshold; }

 private:
  BackgroundParams params_;
  cv::Mat background_;  // CV_8UC3 or CV_8UC1
};

}  // namespace cp::perception
