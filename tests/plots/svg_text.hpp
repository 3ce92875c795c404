#pragma once
// Reading back what PLplot's svg device wrote: every <text> element with its
// anchor, position and decoded content, to check labels, legends and ticks.
#include <string>
#include <vector>

namespace plots_test {

struct SvgText {
  std::string anchor;  ///< start | middle | end
  double x = 0, y = 0; ///< translation of the text's transform
  bool rotated = false; ///< written along a vertical axis
  std::string text;    ///< decoded UTF-8, all tspans joined
};

std::vector<SvgText> svgTexts(const std::string& file);
/// Every text of the file, one per line.
std::string svgAllText(const std::string& file);

/// Numeric labels that share an axis (the same y for horizontal centred x
/// labels, the same x for y labels, rotated or aligned right/left) must be
/// evenly spaced with a step of 1, 2 or 5 times a power of ten, and each
/// label a whole multiple of the step. Returns "" or what is wrong.
std::string tickProblems(const std::vector<SvgText>& texts);

/// Steps of 1, 2, 2.5 or 5 times a power of ten.
bool isNiceStep(double step);

}  // namespace plots_test
