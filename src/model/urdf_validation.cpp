#include "model/urdf_validation.h"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Eigenvalues>
#include <urdf_model/model.h>

#include "common/error.h"

namespace hic::model {
namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& message) {
  throw InputError(message, Location{source, "", std::nullopt});
}

std::string line_of(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// "&amp;" ... "&#65;" "&#x41;": the references TinyXML resolves; `at` is the '&'.
bool known_reference(std::string_view ref) {
  if (ref == "amp" || ref == "lt" || ref == "gt" || ref == "quot" || ref == "apos") return true;
  if (ref.size() < 2 || ref[0] != '#') return false;
  const bool hex = ref[1] == 'x';
  const std::string_view digits = ref.substr(hex ? 2 : 1);
  if (digits.empty()) return false;
  for (const char c : digits) {
    const bool ok = (c >= '0' && c <= '9') ||
                    (hex && ((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F')));
    if (!ok) return false;
  }
  return true;
}

void check_reference(const std::string& text, std::size_t at, const std::string& source) {
  const std::size_t end = text.find(';', at);
  const std::string_view ref = end == std::string::npos || end - at > 12
                                   ? std::string_view()
                                   : std::string_view(text).substr(at + 1, end - at - 1);
  if (!known_reference(ref)) {
    refuse(source, line_of(text, at) + ": the entity reference '" +
                       text.substr(at, std::min<std::size_t>(16, text.size() - at)) +
                       "' is not one of XML's five (&amp; &lt; &gt; &quot; &apos;) or a "
                       "character reference; a URDF's entities are not expanded");
  }
}

// Skips past `close` from `from`; npos when it never comes (the parser reports that).
std::size_t past(const std::string& text, std::size_t from, std::string_view close) {
  const std::size_t end = text.find(close, from);
  return end == std::string::npos ? std::string::npos : end + close.size();
}

// Parses "1.5", "+2", "-3e-4" exactly (after trimming white space); nullopt otherwise.
std::optional<double> number(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::string shown(const char* value) {
  std::string out(value);
  if (out.size() > 40) out = out.substr(0, 40) + "...";
  return out;
}

// One number attribute: absent is fine (urdfdom's default); present must be finite.
std::optional<double> finite_attribute(const TiXmlElement& e, const char* name,
                                       const std::string& where, const std::string& source) {
  const char* value = e.Attribute(name);
  if (value == nullptr) return std::nullopt;
  const auto x = number(value);
  if (!x || !std::isfinite(*x)) {
    refuse(source, where + "<" + std::string(e.Value()) + " " + name + "=\"" + shown(value) +
                       "\">: expected a finite number");
  }
  return x;
}

// "x y z": three finite numbers.
std::optional<Eigen::Vector3d> triple_attribute(const TiXmlElement& e, const char* name,
                                                const std::string& where,
                                                const std::string& source) {
  const char* value = e.Attribute(name);
  if (value == nullptr) return std::nullopt;
  std::vector<double> parts;
  std::string_view rest(value);
  bool ok = true;
  while (true) {
    while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.remove_prefix(1);
    if (rest.empty()) break;
    std::size_t n = 0;
    while (n < rest.size() && !std::isspace(static_cast<unsigned char>(rest[n]))) ++n;
    const auto x = number(rest.substr(0, n));
    ok = ok && x && std::isfinite(*x);
    if (x) parts.push_back(*x);
    rest.remove_prefix(n);
  }
  if (!ok || parts.size() != 3) {
    refuse(source, where + "<" + std::string(e.Value()) + " " + name + "=\"" + shown(value) +
                       "\">: expected three finite numbers");
  }
  return Eigen::Vector3d(parts[0], parts[1], parts[2]);
}

void check_origin(const TiXmlElement& parent, const std::string& where, const std::string& source) {
  for (const TiXmlElement* o = parent.FirstChildElement("origin"); o != nullptr;
       o = o->NextSiblingElement("origin")) {
    triple_attribute(*o, "xyz", where, source);
    triple_attribute(*o, "rpy", where, source);
  }
}

void check_inertial(const TiXmlElement& inertial, const std::string& link, const std::string& source) {
  const std::string where = link + "<inertial>";
  check_origin(inertial, where, source);
  const TiXmlElement* mass = inertial.FirstChildElement("mass");
  if (mass == nullptr) refuse(source, where + ": has no <mass value=\"...\">");
  const auto m = finite_attribute(*mass, "value", where, source);
  if (!m) refuse(source, where + "<mass>: has no value attribute");
  if (*m < 0.0) refuse(source, where + "<mass value>: must be >= 0");
  const TiXmlElement* inertia = inertial.FirstChildElement("inertia");
  if (inertia == nullptr) refuse(source, where + ": has no <inertia ixx ixy ixz iyy iyz izz>");
  double v[6] = {};
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  for (int k = 0; k < 6; ++k) {
    const auto x = finite_attribute(*inertia, names[k], where, source);
    if (!x) refuse(source, where + "<inertia>: has no " + names[k] + " attribute");
    v[k] = *x;
  }
  Eigen::Matrix3d I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-9 * (std::abs(v[0]) + std::abs(v[3]) + std::abs(v[5]));
  // Positive semidefinite: the kinetic energy w^T I w / 2 is never negative. (Not the triangle
  // inequality of a rigid body's principal moments: reduced models of the literature break it,
  // e.g. the PUMA 560's link 1 of Armstrong, Khatib and Burdick, only izz, in models/.)
  if (e[0] < -tol) {
    refuse(source, where + "<inertia>: not positive semidefinite: principal moments " +
                       std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " +
                       std::to_string(e[2]) + " (a negative one gives negative kinetic energy)");
  }
}

void check_joint(const TiXmlElement& joint, const std::string& source) {
  const char* name = joint.Attribute("name");
  const char* type = joint.Attribute("type");
  const std::string t = type == nullptr ? "" : type;
  const std::string where = "<joint name=\"" + std::string(name == nullptr ? "" : name) +
                            "\" type=\"" + t + "\">";
  check_origin(joint, where, source);
  const bool moving = t == "revolute" || t == "continuous" || t == "prismatic";
  for (const TiXmlElement* a = joint.FirstChildElement("axis"); a != nullptr;
       a = a->NextSiblingElement("axis")) {
    const auto axis = triple_attribute(*a, "xyz", where, source);
    if (moving && axis && !(axis->norm() > 0.0))
      refuse(source, where + "<axis xyz>: the axis of a moving joint must not be zero");
  }
  for (const TiXmlElement* l = joint.FirstChildElement("limit"); l != nullptr;
       l = l->NextSiblingElement("limit")) {
    for (const char* attribute : {"lower", "upper"}) finite_attribute(*l, attribute, where, source);
    for (const char* attribute : {"effort", "velocity"}) {
      const auto x = finite_attribute(*l, attribute, where, source);
      if (x && *x < 0.0) refuse(source, where + "<limit " + attribute + ">: must be >= 0");
    }
  }
  for (const TiXmlElement* d = joint.FirstChildElement("dynamics"); d != nullptr;
       d = d->NextSiblingElement("dynamics")) {
    for (const char* attribute : {"damping", "friction"}) finite_attribute(*d, attribute, where, source);
  }
}

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629), 0 when there is none:
// TinyXML's reader skips as many bytes as a lead byte announces, so a sequence cut short by the
// end of the text reads past it (a heap overread found by the urdf harness).
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return c == 0 ? 0 : 1;
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) low = 0xA0;
    if (c == 0xED) high = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) low = 0x90;
    if (c == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

// A URDF is XML in UTF-8 (the only encoding urdfdom's files use): no NUL byte, no malformed or
// truncated sequence.
void check_utf8(const std::string& text, const std::string& source) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[i]));
      refuse(source, line_of(text, i) + ": not UTF-8 text (byte " + byte +
                         "): a URDF is XML in UTF-8");
    }
    i += n;
  }
}

}  // namespace

void check_urdf_text(const std::string& text, const std::string& source) {
  check_utf8(text, source);
  std::size_t depth = 0, elements = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '&') {
      check_reference(text, i, source);
      ++i;
      continue;
    }
    if (c != '<') {
      ++i;
      continue;
    }
    const std::string_view rest = std::string_view(text).substr(i);
    if (rest.starts_with("<!--")) {
      i = past(text, i + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = past(text, i + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      i = past(text, i + 2, "?>");
    } else if (rest.starts_with("<!")) {
      refuse(source, line_of(text, i) + ": a URDF has no document type declaration (<!DOCTYPE, "
                                        "<!ENTITY): entities are not expanded and no external "
                                        "file is read");
    } else if (rest.starts_with("</")) {
      if (depth > 0) --depth;
      i = past(text, i + 2, ">");
    } else {
      // A start tag: to its '>' outside quoted attribute values; "/>" closes it at once.
      const std::size_t start = i;
      char quote = 0;
      ++i;
      while (i < text.size() && (quote != 0 || text[i] != '>')) {
        if (quote == 0 && (text[i] == '"' || text[i] == '\'')) {
          quote = text[i];
        } else if (quote != 0 && text[i] == quote) {
          quote = 0;
        } else if (text[i] == '&') {
          check_reference(text, i, source);
        }
        ++i;
      }
      if (i >= text.size()) return;  // an unterminated tag: the parser reports it
      if (++elements > kMaxUrdfElements)
        refuse(source, line_of(text, start) + ": more than " + std::to_string(kMaxUrdfElements) +
                           " elements (the limit for a URDF)");
      if (text[i - 1] != '/' && ++depth > kMaxUrdfNesting)
        refuse(source, line_of(text, start) + ": elements nested more than " +
                           std::to_string(kMaxUrdfNesting) + " deep (the limit for a URDF)");
      ++i;
    }
    if (i == std::string::npos) return;
  }
}

void check_urdf_values(const std::string& text, const std::string& source) {
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error()) return;  // urdfdom reports a malformed document with its own words
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) return;
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const std::string where = "<link name=\"" + std::string(name == nullptr ? "" : name) + "\">";
    for (const TiXmlElement* inertial = link->FirstChildElement("inertial"); inertial != nullptr;
         inertial = inertial->NextSiblingElement("inertial"))
      check_inertial(*inertial, where, source);
  }
  // child link -> parent link of every joint, as written: a loop found here never reaches
  // urdfdom, whose model leaks its shared_ptr cycle when it refuses the file itself.
  std::unordered_map<std::string, std::string> parent_of;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    check_joint(*joint, source);
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* p = parent == nullptr ? nullptr : parent->Attribute("link");
    const char* c = child == nullptr ? nullptr : child->Attribute("link");
    if (p == nullptr || c == nullptr) continue;
    // A second parent joint makes a loop urdfdom cannot hold either (a link its own child
    // after another joint named it: the cycle would be missed by the walk below).
    if (!parent_of.emplace(c, p).second) {
      const char* name = joint->Attribute("name");
      refuse(source, "link '" + std::string(c) + "' is the child of more than one joint (joint '" +
                         std::string(name == nullptr ? "" : name) +
                         "' again): a URDF describes a tree, each link has at most one parent "
                         "joint");
    }
  }
  enum class State { OnPath, Done };
  std::unordered_map<std::string, State> state;
  for (const auto& [start, unused] : parent_of) {
    std::vector<std::string> path;
    for (std::string name = start;;) {
      const auto it = state.find(name);
      if (it != state.end()) {
        if (it->second == State::OnPath)
          refuse(source, "kinematic loop: link '" + name + "' is its own ancestor (a URDF "
                         "describes a tree: each link has at most one parent joint)");
        break;
      }
      state[name] = State::OnPath;
      path.push_back(name);
      const auto up = parent_of.find(name);
      if (up == parent_of.end()) break;
      name = up->second;
    }
    for (const auto& n : path) state[n] = State::Done;
  }
}

void check_urdf_tree(urdf::ModelInterface& robot, const std::string& source) {
  // Walk up from every link, marking the path; meeting the path again is a loop. Each link is
  // walked once (Done), so this is linear in the links.
  enum class State { OnPath, Done };
  std::unordered_map<std::string, State> state;
  for (const auto& [start, unused] : robot.links_) {
    std::vector<std::string> path;
    std::string name = start;
    while (true) {
      const auto it = state.find(name);
      if (it != state.end()) {
        if (it->second == State::OnPath) {
          // urdfdom's links own their children (shared_ptr): a loop is a reference cycle that
          // would leak the whole model; cut it before the model is dropped.
          for (auto& [unused_name, l] : robot.links_) {
            l->child_links.clear();
            l->child_joints.clear();
          }
          refuse(source, "kinematic loop: link '" + name + "' is its own ancestor (a URDF "
                         "describes a tree: each link has at most one parent joint)");
        }
        break;
      }
      state[name] = State::OnPath;
      path.push_back(name);
      const auto link = robot.getLink(name);
      if (!link || !link->parent_joint) break;
      name = link->parent_joint->parent_link_name;
    }
    for (const auto& n : path) state[n] = State::Done;
  }
}

}  // namespace hic::model
