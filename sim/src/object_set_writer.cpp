#include "sim/object_set_writer.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "core/atomic_file.hpp"

namespace cp::sim {

namespace {

// Shortest decimal that parses back to exactly `v` (std::to_chars' guarantee).
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec(const Vec2& v) {
  std::string out(1, '[');
  out += num(v.x());
  out += ", ";
  out += num(v.y());
  out += ']';
  return out;
}

// YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

struct BoxForm {
  Vec2 size;
  Vec2 centre;
};

// v rounded to `digits` significant digits.
double rounded(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

// The box (size, centre, yaw 0) whose makeBoxPart has exactly these
// vertices, with the fewest significant digits that still rebuild them
// (a centre of 0.01 rather than the 0.009999999999999995 that the corners'
// midpoint may come out as).
std::optional<BoxForm> asAxisAlignedBox(const ObjectPart& p) {
  if (p.kind != ObjectPart::Kind::Polygon || p.vertices.size() != 4) return std::nullopt;
  const Vec2 lo = p.vertices[0], hi = p.vertices[2];
  const Vec2 size = hi - lo, centre = 0.5 * (lo + hi);
  if (!(size.x() > 0.0) || !(size.y() > 0.0)) return std::nullopt;
  for (int digits = 1; digits <= 17; ++digits) {
    const BoxForm box{{rounded(size.x(), digits), rounded(size.y(), digits)},
                      {rounded(centre.x(), digits), rounded(centre.y(), digits)}};
    if (makeBoxPart(box.size.x(), box.size.y(), box.centre).vertices == p.vertices) return box;
  }
  return std::nullopt;
}

void writePart(std::ostringstream& o, const ObjectPart& p) {
  if (p.kind == ObjectPart::Kind::Circle) {
    o << "      - circle: {radius: " << num(p.radius) << ", centre: " << vec(p.centre) << "}\n";
    return;
  }
  if (const auto box = asAxisAlignedBox(p)) {
    o << "      - box: {size: " << vec(box->size) << ", centre: " << vec(box->centre) << "}\n";
    return;
  }
  o << "      - polygon: [";
  for (std::size_t i = 0; i < p.vertices.size(); ++i) o << (i ? ", " : "") << vec(p.vertices[i]);
  o << "]\n";
}

}  // namespace

std::string objectSetYaml(const std::vector<ObjectSpec>& objects, const std::string& header) {
  std::ostringstream o;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  o << "objects:\n";
  for (const ObjectSpec& s : objects) {
    o << "  - name: " << quoted(s.name) << "\n";
    if (!s.description.empty()) o << "    description: " << quoted(s.description) << "\n";
    o << "    mass: " << num(s.mass) << "\n";
    o << "    height: " << num(s.height) << "\n";
    o << "    colour: [" << int(s.colour_rgb[0]) << ", " << int(s.colour_rgb[1]) << ", " << int(s.colour_rgb[2])
      << "]\n";
    o << "    com_offset: " << vec(s.com_offset) << "\n";
    o << "    contact_friction: " << num(s.contact_friction) << "\n";
    o << "    shape:\n";
    for (const ObjectPart& p : s.parts) writePart(o, p);
    const FrictionModel& f = s.friction;
    o << "    friction:\n";
    o << "      coefficient: " << num(f.coefficient) << "\n";
    o << "      easy_axis_ratio: " << num(f.easy_axis_ratio) << "\n";
    o << "      easy_axis_yaw: " << num(f.easy_axis_yaw) << "\n";
    o << "      support_spacing: " << num(f.support_spacing) << "\n";
    if (!f.patches.empty()) {
      o << "      patches:\n";
      for (const FrictionPatch& p : f.patches)
        o << "        - {centre: " << vec(p.centre) << ", radius: " << num(p.radius) << ", scale: " << num(p.scale)
          << "}\n";
    }
  }
  return o.str();
}

void writeObjectSet(const std::vector<ObjectSpec>& objects, const std::filesystem::path& file,
                    const std::string& header) {
  writeFileAtomically(file, objectSetYaml(objects, header));
}

}  // namespace cp::sim
