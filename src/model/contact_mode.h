#pragma once
// The discrete state of the surface-with-hole contact (docs/contact-model.md): which face the
// tool tip is in contact with and the friction state on it. Changed only by events.
#include <string_view>

namespace hic::model {

enum class Face {
  free_above,          // no contact, tip on the free side of the surface plane (x1 <= surface_x1)
  free_in_hole,        // no contact, tip inside the hole
  top,                 // the surface x1 = surface_x1 beside the hole
  bottom,              // the hole bottom x1 = surface_x1 + depth
  near_wall,           // the hole wall x2 = hole_x2_low (material at x2 < low)
  far_wall,            // the hole wall x2 = hole_x2_high (material at x2 > high)
  bottom_near_corner,  // bottom and near wall together (frictionless)
  bottom_far_corner,   // bottom and far wall together (frictionless)
};

enum class Friction {
  none,           // free, or a corner
  separating,     // single face, tip still inside the wall but the normal force is clamped to 0
  slip_positive,  // sliding along +t (the face's tangent), kinetic friction -mu fn
  slip_negative,  // sliding along -t, kinetic friction +mu fn
  stick,          // tangential spring to `anchor`
};

struct ContactMode {
  Face face = Face::free_above;
  Friction friction = Friction::none;
  double anchor = 0.0;  // m, tangential coordinate (p . t) of the stick spring's rest point
};

inline bool operator==(const ContactMode& a, const ContactMode& b) {
  return a.face == b.face && a.friction == b.friction &&
         (a.friction != Friction::stick || a.anchor == b.anchor);
}

constexpr bool is_free(Face f) {
  return f == Face::free_above || f == Face::free_in_hole;
}
constexpr bool is_corner(Face f) {
  return f == Face::bottom_near_corner || f == Face::bottom_far_corner;
}

constexpr std::string_view to_string(Face f) {
  switch (f) {
    case Face::free_above:
      return "free_above";
    case Face::free_in_hole:
      return "free_in_hole";
    case Face::top:
      return "top";
    case Face::bottom:
      return "bottom";
    case Face::near_wall:
      return "near_wall";
    case Face::far_wall:
      return "far_wall";
    case Face::bottom_near_corner:
      return "bottom_near_corner";
    case Face::bottom_far_corner:
      return "bottom_far_corner";
  }
  return "?";
}

constexpr std::string_view to_string(Friction f) {
  switch (f) {
    case Friction::none:
      return "none";
    case Friction::separating:
      return "separating";
    case Friction::slip_positive:
      return "slip_positive";
    case Friction::slip_negative:
      return "slip_negative";
    case Friction::stick:
      return "stick";
  }
  return "?";
}

}  // namespace hic::model
