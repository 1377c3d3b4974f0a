#include "model/contact_geometry/solid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hic::model {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool has_hole(const Solid& s) { return s.kind == SolidKind::box_with_hole; }

// The planar faces: the plane offset o and outward normal n, depth = o - n . p.
struct Plane {
  Eigen::Vector3d n;
  double offset;
};

Plane box_plane(const Solid& s, int f) {
  const int axis = f / 2;  // 0 x, 1 y, 2 z
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (f % 2 == 0) {
    n(axis) = 1.0;
    return {n, s.max(axis)};
  }
  n(axis) = -1.0;
  return {n, -s.min(axis)};
}

Plane hole_plane(const Solid& s, int f) {
  const Eigen::Vector2d c = s.hole_center, h = s.hole_half;
  switch (f) {
    case face::hole_bottom:
      return {Eigen::Vector3d::UnitZ(), s.hole_bottom()};
    case face::wall_x_low:  // material at x < cx - hx
      return {Eigen::Vector3d::UnitX(), c.x() - h.x()};
    case face::wall_x_high:
      return {-Eigen::Vector3d::UnitX(), -(c.x() + h.x())};
    case face::wall_y_low:
      return {Eigen::Vector3d::UnitY(), c.y() - h.y()};
    default:
      return {-Eigen::Vector3d::UnitY(), -(c.y() + h.y())};
  }
}

// Positive inside the box's extent along the two axes other than `axis`.
double across(const Solid& s, int axis, const Eigen::Vector3d& p) {
  double g = kInf;
  for (int a = 0; a < 3; ++a) {
    if (a == axis) continue;
    g = std::min({g, p(a) - s.min(a), s.max(a) - p(a)});
  }
  return g;
}

// Positive while (x, y) is inside the hole's cross-section.
double inside_hole_xy(const Solid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector2d d = p.head<2>() - s.hole_center;
  if (round_hole(s)) return s.hole_radius - d.norm();
  return std::min(s.hole_half.x() - std::abs(d.x()), s.hole_half.y() - std::abs(d.y()));
}

double box_gap(const Solid& s, const Eigen::Vector3d& p) {
  double g = -kInf;
  for (int a = 0; a < 3; ++a) g = std::max({g, p(a) - s.max(a), s.min(a) - p(a)});
  return g;
}

}  // namespace

bool round_hole(const Solid& s) { return has_hole(s) && s.hole_shape == HoleShape::round; }

int face_count(const Solid& s) {
  switch (s.kind) {
    case SolidKind::half_space:
      return 1;
    case SolidKind::box:
      return 6;
    case SolidKind::box_with_hole:
      return s.hole_shape == HoleShape::round ? 8 : 11;
  }
  return 0;
}

const char* face_name(const Solid& s, int f) {
  if (s.kind == SolidKind::half_space) return "plane";
  static const char* const names[] = {"x_max",     "x_min",      "y_max",      "y_min",
                                      "top",       "bottom",     "hole_bottom", "wall_x_low",
                                      "wall_x_high", "wall_y_low", "wall_y_high"};
  if (round_hole(s) && f == face::round_wall) return "hole_wall";
  return (f >= 0 && f < 11) ? names[f] : "?";
}

FacePoint face_point(const Solid& s, int f, const Eigen::Vector3d& p) {
  if (s.kind == SolidKind::half_space) return {(s.point - p).dot(s.normal), s.normal};
  if (round_hole(s) && f == face::round_wall) {
    // depth = |rho| - r, rho the radial offset from the axis; normal -rho / |rho|.
    const Eigen::Vector2d rho = p.head<2>() - s.hole_center;
    const double r = rho.norm();
    const Eigen::Vector3d n = r > 0.0 ? Eigen::Vector3d(-rho.x() / r, -rho.y() / r, 0.0)
                                      : Eigen::Vector3d::UnitX();
    return {r - s.hole_radius, n};
  }
  const Plane pl = f < face::hole_bottom ? box_plane(s, f) : hole_plane(s, f);
  return {pl.offset - pl.n.dot(p), pl.n};
}

double face_extent(const Solid& s, int f, const Eigen::Vector3d& p) {
  if (s.kind == SolidKind::half_space || f == face::hole_bottom) return kInf;
  if (f < face::hole_bottom) {
    const double e = across(s, f / 2, p);
    if (f == face::top && has_hole(s)) return std::min(e, -inside_hole_xy(s, p));
    return e;
  }
  return s.max.z() - p.z();  // a hole wall: up to the rim (its other edges are concave)
}

Neighbours concave_neighbours(const Solid& s, int f) {
  Neighbours out;
  if (!has_hole(s) || f < face::hole_bottom) return out;
  auto add = [&out](int g) { out.face[static_cast<std::size_t>(out.count++)] = g; };
  if (f == face::hole_bottom) {
    if (round_hole(s)) {
      add(face::round_wall);
    } else {
      for (int g = face::wall_x_low; g <= face::wall_y_high; ++g) add(g);
    }
    return out;
  }
  add(face::hole_bottom);
  if (!round_hole(s)) {
    const bool x_wall = f == face::wall_x_low || f == face::wall_x_high;
    add(x_wall ? face::wall_y_low : face::wall_x_low);
    add(x_wall ? face::wall_y_high : face::wall_x_high);
  }
  return out;
}

double solid_gap(const Solid& s, const Eigen::Vector3d& p) {
  if (s.kind == SolidKind::half_space) return (p - s.point).dot(s.normal);
  const double outside = box_gap(s, p);
  if (!has_hole(s)) return outside;
  // Inside the hole's volume (above its bottom) is free space too.
  return std::max(outside, std::min(inside_hole_xy(s, p), p.z() - s.hole_bottom()));
}

int least_penetration_face(const Solid& s, const Eigen::Vector3d& p) {
  if (solid_gap(s, p) > 0.0) return -1;
  if (s.kind == SolidKind::half_space) return face::plane;
  int best = -1;
  double best_depth = kInf;
  const Eigen::Vector2d d = p.head<2>() - s.hole_center;
  for (int f = 0; f < face_count(s); ++f) {
    if (face_extent(s, f, p) < 0.0) continue;
    const double depth = face_point(s, f, p).depth;
    // The hole's faces only near the hole's own cross-section (their planes extend past it):
    // not further outside it than the point is deep in the face (a corner entry stays in).
    if (f == face::hole_bottom && -inside_hole_xy(s, p) > depth) continue;
    if ((f == face::wall_x_low || f == face::wall_x_high) && !round_hole(s) &&
        std::abs(d.y()) - s.hole_half.y() > depth) continue;
    if ((f == face::wall_y_low || f == face::wall_y_high) &&
        std::abs(d.x()) - s.hole_half.x() > depth) continue;
    if (depth >= 0.0 && depth < best_depth) {
      best = f;
      best_depth = depth;
    }
  }
  return best;
}

void validate(const Solid& s) {
  auto fail = [](const char* what) { throw std::invalid_argument(what); };
  if (s.kind == SolidKind::half_space) {
    if (std::abs(s.normal.norm() - 1.0) > 1e-12) fail("normal: must be a unit vector");
    return;
  }
  for (int a = 0; a < 3; ++a) {
    if (!(s.min(a) < s.max(a))) fail("max: every coordinate must exceed min's");
  }
  if (!has_hole(s)) return;
  if (!(s.hole_depth > 0.0 && s.hole_depth < s.max.z() - s.min.z())) {
    fail("hole.depth: must be > 0 and less than the box's height (a blind hole)");
  }
  Eigen::Vector2d half = s.hole_half;
  if (round_hole(s)) {
    if (!(s.hole_radius > 0.0)) fail("hole.radius: must be > 0");
    half = {s.hole_radius, s.hole_radius};
  } else if (!(half.x() > 0.0 && half.y() > 0.0)) {
    fail("hole.size: both widths must be > 0");
  }
  for (int a = 0; a < 2; ++a) {
    if (!(s.hole_center(a) - half(a) > s.min(a) && s.hole_center(a) + half(a) < s.max(a))) {
      fail("hole.center: the hole must lie inside the box's top face");
    }
  }
}

}  // namespace hic::model
