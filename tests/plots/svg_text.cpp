#include "svg_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace plots_test {

namespace {
std::string utf8(unsigned long cp) {
  std::string s;
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return s;
}

// Text content between tags, with character references decoded.
std::string decode(const std::string& inner) {
  std::string out;
  bool in_tag = false;
  for (std::size_t i = 0; i < inner.size(); ++i) {
    const char c = inner[i];
    if (c == '<') in_tag = true;
    if (in_tag) {
      if (c == '>') in_tag = false;
      continue;
    }
    if (c == '&') {
      const std::size_t semi = inner.find(';', i);
      const std::string ent = inner.substr(i + 1, semi - i - 1);
      if (ent.size() > 2 && ent[0] == '#' && (ent[1] == 'x' || ent[1] == 'X'))
        out += utf8(std::strtoul(ent.c_str() + 2, nullptr, 16));
      else if (ent.size() > 1 && ent[0] == '#')
        out += utf8(std::strtoul(ent.c_str() + 1, nullptr, 10));
      else if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      i = semi;
      continue;
    }
    out += c;
  }
  return out;
}

bool parseNumber(const std::string& text, double& v) {
  // PLplot may write a minus as U+2212.
  std::string s;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 3, "\xE2\x88\x92") == 0) {
      s += '-';
      i += 2;
    } else {
      s += text[i];
    }
  }
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}
}  // namespace

std::vector<SvgText> svgTexts(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  std::vector<SvgText> out;
  static const std::regex transform(R"(matrix\(([-0-9.e ]+)\))");
  static const std::regex anchor(R"re(text-anchor="(\w+)")re");
  for (std::size_t pos = 0; (pos = svg.find("<text", pos)) != std::string::npos;) {
    const std::size_t open_end = svg.find('>', pos);
    const std::size_t close = svg.find("</text>", open_end);
    if (open_end == std::string::npos || close == std::string::npos) break;
    const std::string attrs = svg.substr(pos, open_end - pos);
    SvgText t;
    std::smatch m;
    if (std::regex_search(attrs, m, anchor)) t.anchor = m[1];
    if (std::regex_search(attrs, m, transform)) {
      std::istringstream nums(m[1].str());
      double a[6] = {0, 0, 0, 0, 0, 0};
      for (double& v : a) nums >> v;
      t.x = a[4];
      t.y = a[5];
      t.rotated = std::abs(a[0]) < 0.5;
    }
    t.text = decode(svg.substr(open_end + 1, close - open_end - 1));
    out.push_back(t);
    pos = close;
  }
  return out;
}

std::string svgAllText(const std::string& file) {
  std::string all;
  for (const SvgText& t : svgTexts(file)) all += t.text + "\n";
  return all;
}

bool isNiceStep(double step) {
  if (!(step > 0)) return false;
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (std::abs(mantissa - m) < 1e-6) return true;
  return false;
}

namespace {
struct Label {
  double pos, value;
};

// One axis's labels, in order along it: evenly spaced nice values.
std::string axisProblems(const std::string& key, std::vector<Label> labels) {
  std::sort(labels.begin(), labels.end(), [](const Label& a, const Label& b) { return a.value < b.value; });
  if (labels.size() < 2) return "";
  const double step = labels[1].value - labels[0].value;
  std::ostringstream all;
  for (const Label& l : labels) all << l.value << ' ';
  std::string problems;
  if (!isNiceStep(step)) problems += key + ": step " + std::to_string(step) + " in " + all.str() + "\n";
  for (std::size_t i = 1; i < labels.size(); ++i)
    if (std::abs(labels[i].value - labels[i - 1].value - step) > 1e-6 * std::max(1.0, std::abs(step)))
      problems += key + ": uneven labels " + all.str() + "\n";
  for (const Label& l : labels)
    if (std::abs(l.value / step - std::round(l.value / step)) > 1e-6)
      problems += key + ": " + std::to_string(l.value) + " is not a multiple of the step\n";
  return problems;
}
}  // namespace

std::string tickProblems(const std::vector<SvgText>& texts) {
  // Labels in one line (same y for x axes, same x for y axes), in order of
  // position; stacked panels share that line, so a line is cut into axes
  // where position stops being a linear function of value.
  std::map<std::string, std::vector<Label>> lines;
  for (const SvgText& t : texts) {
    double v = 0;
    if (!parseNumber(t.text, v)) continue;
    const bool horizontal_axis = t.anchor == "middle" && !t.rotated;
    const std::string key = t.anchor + (horizontal_axis ? " y=" + std::to_string(std::lround(t.y))
                                                        : " x=" + std::to_string(std::lround(t.x)));
    lines[key].push_back({horizontal_axis ? t.x : t.y, v});
  }
  std::string problems;
  for (auto& [key, labels] : lines) {
    std::sort(labels.begin(), labels.end(), [](const Label& a, const Label& b) { return a.pos < b.pos; });
    std::vector<Label> axis;
    for (const Label& l : labels) {
      if (axis.size() >= 2) {
        const Label &a = axis.front(), &b = axis.back();
        const double slope = (b.value - a.value) / (b.pos - a.pos);
        const double predicted = b.value + slope * (l.pos - b.pos);
        if (std::abs(predicted - l.value) > 0.02 * std::abs(b.value - a.value)) {
          problems += axisProblems(key, axis);
          axis.clear();
        }
      } else if (axis.size() == 1 && axis.front().value == l.value) {
        problems += axisProblems(key, axis);
        axis.clear();
      }
      axis.push_back(l);
    }
    problems += axisProblems(key, axis);
  }
  return problems;
}

}  // namespace plots_test
