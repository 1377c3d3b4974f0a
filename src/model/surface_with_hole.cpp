#include "model/surface_with_hole.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace hic::model {
namespace {

// A single face: penetration delta = sign (p(axis) - plane), outward normal n (direction of the
// normal force on the tip), tangent t (the other axis).
struct FaceFrame {
  int axis;
  double sign;
  double plane;  // m
  Eigen::Vector2d n() const {
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    v(axis) = -sign;
    return v;
  }
  Eigen::Vector2d t() const {
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    v(1 - axis) = 1.0;
    return v;
  }
  double penetration(const Eigen::Vector2d& p) const { return sign * (p(axis) - plane); }
  double penetration_rate(const Eigen::Vector2d& pd) const { return sign * pd(axis); }
};

FaceFrame frame(const SurfaceParameters& s, Face face) {
  switch (face) {
    case Face::top:
      return {0, 1.0, s.surface_x1};
    case Face::bottom:
      return {0, 1.0, s.surface_x1 + s.depth};
    case Face::near_wall:
      return {1, -1.0, s.hole_x2_low};
    case Face::far_wall:
      return {1, 1.0, s.hole_x2_high};
    default:
      return {0, 1.0, s.surface_x1};  // not a single face; never used for one
  }
}

Face corner_wall(Face corner) {
  return corner == Face::bottom_near_corner ? Face::near_wall : Face::far_wall;
}

Face free_side(Face face) {
  return face == Face::top ? Face::free_above : Face::free_in_hole;
}

bool in_span(const SurfaceParameters& s, double x2) {
  return s.hole_x2_low < x2 && x2 < s.hole_x2_high;
}

// fn_raw = k delta + c delta_dot (Kelvin-Voigt; may be negative: the mode ends at 0)
double raw_normal(const SurfaceParameters& s, Face face, const Eigen::Vector2d& p,
                  const Eigen::Vector2d& pd) {
  const FaceFrame f = frame(s, face);
  return s.stiffness * f.penetration(p) + s.damping * f.penetration_rate(pd);
}

// Tangential friction force on the tip along t, unclamped (stick) or kinetic (slip).
double friction_force(const SurfaceParameters& s, const ContactMode& mode, double fn,
                      const Eigen::Vector2d& p, const Eigen::Vector2d& pd) {
  const FaceFrame f = frame(s, mode.face);
  const double vt = f.t().dot(pd);
  switch (mode.friction) {
    case Friction::slip_positive:
      return -s.mu * fn - s.viscous * vt;
    case Friction::slip_negative:
      return s.mu * fn - s.viscous * vt;
    case Friction::stick:
      return -s.stick_stiffness * (f.t().dot(p) - mode.anchor) - s.stick_damping * vt;
    default:
      return 0.0;
  }
}

// Stick or slip at zero slip velocity: the friction f_req that keeps t . xdd = 0 is
// -(t^T W f) / (t^T W t), with f every other force on the tip (load and normal force).
ContactMode stick_or_slip(const SurfaceParameters& s, Face face, double fn,
                          const Eigen::Vector2d& p, const TipLoad& load) {
  const FaceFrame f = frame(s, face);
  const Eigen::Vector2d t = f.t();
  const Eigen::Vector2d other = load.force + fn * f.n();
  const double required = -t.dot(load.inverse_inertia * other) / t.dot(load.inverse_inertia * t);
  const double limit = s.mu * fn;
  if (std::abs(required) < limit) {
    // anchor where the stick spring gives exactly f_req: -k_st (p_t - anchor) = f_req
    return {face, Friction::stick, t.dot(p) + required / s.stick_stiffness};
  }
  return {face, required > 0.0 ? Friction::slip_negative : Friction::slip_positive, 0.0};
}

// Entering (or reloading) a single face: loaded when the raw normal force is positive.
ContactMode enter_face(const SurfaceParameters& s, Face face, const Eigen::Vector2d& p,
                       const Eigen::Vector2d& pd, const TipLoad& load) {
  const double fn = raw_normal(s, face, p, pd);
  if (fn <= 0.0) {
    if (frame(s, face).penetration(p) > 0.0) return {face, Friction::separating, 0.0};
    return {free_side(face), Friction::none, 0.0};
  }
  const double vt = frame(s, face).t().dot(pd);
  if (vt > 0.0) return {face, Friction::slip_positive, 0.0};
  if (vt < 0.0) return {face, Friction::slip_negative, 0.0};
  return stick_or_slip(s, face, fn, p, load);
}

double root_value(const SurfaceParameters& s, const ContactMode& mode, RootKind kind,
                  const Eigen::Vector2d& p, const Eigen::Vector2d& pd) {
  switch (kind) {
    case RootKind::surface_plane:
      return s.surface_x1 - p(0);
    case RootKind::opening:
      return p(0) - s.surface_x1;
    case RootKind::bottom_plane:
      return s.surface_x1 + s.depth - p(0);
    case RootKind::near_wall_plane:
      return p(1) - s.hole_x2_low;
    case RootKind::far_wall_plane:
      return s.hole_x2_high - p(1);
    case RootKind::hole_span:
      return std::max(s.hole_x2_low - p(1), p(1) - s.hole_x2_high);
    case RootKind::normal_force:
      return raw_normal(s, mode.face, p, pd);
    case RootKind::reload:
      return -raw_normal(s, mode.face, p, pd);
    case RootKind::penetration:
      return frame(s, mode.face).penetration(p);
    case RootKind::bottom_penetration:
      return frame(s, Face::bottom).penetration(p);
    case RootKind::wall_penetration:
      return frame(s, corner_wall(mode.face)).penetration(p);
    case RootKind::slip_velocity: {
      const double vt = frame(s, mode.face).t().dot(pd);
      return mode.friction == Friction::slip_positive ? vt : -vt;
    }
    case RootKind::stick_limit_positive:
    case RootKind::stick_limit_negative: {
      const double fn = std::max(0.0, raw_normal(s, mode.face, p, pd));
      const double ft = friction_force(s, mode, fn, p, pd);
      return kind == RootKind::stick_limit_positive ? s.mu * fn + ft : s.mu * fn - ft;
    }
  }
  return 1.0;
}

using RootMask = unsigned;
constexpr RootMask bit(RootKind k) {
  return 1u << static_cast<unsigned>(k);
}

ContactMode next_single_face(const SurfaceParameters& s, const ContactMode& mode,
                             const Eigen::Vector2d& p, const Eigen::Vector2d& pd, RootMask fell,
                             const TipLoad& load) {
  const Face face = mode.face;
  // Region changes first: the face ends under the tip.
  if (face == Face::top && (fell & bit(RootKind::hole_span)))
    return {p(0) > s.surface_x1 ? Face::free_in_hole : Face::free_above, Friction::none, 0.0};
  if (face == Face::bottom && (fell & bit(RootKind::near_wall_plane)))
    return {Face::bottom_near_corner, Friction::none, 0.0};
  if (face == Face::bottom && (fell & bit(RootKind::far_wall_plane)))
    return {Face::bottom_far_corner, Friction::none, 0.0};
  if ((face == Face::near_wall || face == Face::far_wall)) {
    if (fell & bit(RootKind::opening)) return {Face::free_above, Friction::none, 0.0};
    if (fell & bit(RootKind::bottom_plane))
      return {face == Face::near_wall ? Face::bottom_near_corner : Face::bottom_far_corner,
              Friction::none, 0.0};
  }
  // Then the normal force.
  if (mode.friction == Friction::separating) {
    if (fell & bit(RootKind::penetration)) return {free_side(face), Friction::none, 0.0};
    if (fell & bit(RootKind::reload)) return enter_face(s, face, p, pd, load);
    return mode;
  }
  if (fell & bit(RootKind::normal_force)) {
    if (frame(s, face).penetration(p) > 0.0) return {face, Friction::separating, 0.0};
    return {free_side(face), Friction::none, 0.0};
  }
  // Then friction.
  if (fell & bit(RootKind::slip_velocity))
    return stick_or_slip(s, face, std::max(0.0, raw_normal(s, face, p, pd)), p, load);
  if (fell & bit(RootKind::stick_limit_positive)) return {face, Friction::slip_positive, 0.0};
  if (fell & bit(RootKind::stick_limit_negative)) return {face, Friction::slip_negative, 0.0};
  return mode;
}

ContactMode next_free(const SurfaceParameters& s, const ContactMode& mode, const Eigen::Vector2d& p,
                      const Eigen::Vector2d& pd, RootMask fell, const TipLoad& load) {
  if (mode.face == Face::free_above) {
    if (!(fell & bit(RootKind::surface_plane))) return mode;
    if (in_span(s, p(1))) return {Face::free_in_hole, Friction::none, 0.0};
    return enter_face(s, Face::top, p, pd, load);
  }
  if (fell & bit(RootKind::opening)) return {Face::free_above, Friction::none, 0.0};
  const bool bottom = fell & bit(RootKind::bottom_plane);
  const bool near = fell & bit(RootKind::near_wall_plane);
  const bool far = fell & bit(RootKind::far_wall_plane);
  if (bottom && near) return {Face::bottom_near_corner, Friction::none, 0.0};
  if (bottom && far) return {Face::bottom_far_corner, Friction::none, 0.0};
  if (bottom) return enter_face(s, Face::bottom, p, pd, load);
  if (near) return enter_face(s, Face::near_wall, p, pd, load);
  if (far) return enter_face(s, Face::far_wall, p, pd, load);
  return mode;
}

ContactMode next_corner(const SurfaceParameters& s, const ContactMode& mode,
                        const Eigen::Vector2d& p, const Eigen::Vector2d& pd, RootMask fell,
                        const TipLoad& load) {
  const bool left_bottom = fell & bit(RootKind::bottom_penetration);
  const bool left_wall = fell & bit(RootKind::wall_penetration);
  if (left_bottom && left_wall) return {Face::free_in_hole, Friction::none, 0.0};
  if (left_bottom) return enter_face(s, corner_wall(mode.face), p, pd, load);
  if (left_wall) return enter_face(s, Face::bottom, p, pd, load);
  return mode;
}

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream out;
  out << "surface parameter " << field << " = " << value << " " << rule;
  throw InputError(out.str());
}

}  // namespace

void validate(const SurfaceParameters& s) {
  require(std::isfinite(s.surface_x1), "surface_x1", s.surface_x1, "m must be finite");
  require(std::isfinite(s.hole_x2_low), "hole_x2_low", s.hole_x2_low, "m must be finite");
  require(std::isfinite(s.hole_x2_high) && s.hole_x2_high > s.hole_x2_low, "hole_x2_high",
          s.hole_x2_high, "m must be finite and greater than hole_x2_low");
  require(std::isfinite(s.depth) && s.depth > 0.0, "depth", s.depth, "m must be finite and > 0");
  require(std::isfinite(s.stiffness) && s.stiffness > 0.0, "stiffness", s.stiffness,
          "N/m must be finite and > 0");
  require(std::isfinite(s.damping) && s.damping >= 0.0, "damping", s.damping,
          "N s/m must be finite and >= 0");
  require(std::isfinite(s.mu) && s.mu >= 0.0, "mu", s.mu, "must be finite and >= 0");
  require(std::isfinite(s.viscous) && s.viscous >= 0.0, "viscous", s.viscous,
          "N s/m must be finite and >= 0");
  require(std::isfinite(s.stick_stiffness) && s.stick_stiffness > 0.0, "stick_stiffness",
          s.stick_stiffness, "N/m must be finite and > 0");
  require(std::isfinite(s.stick_damping) && s.stick_damping >= 0.0, "stick_damping",
          s.stick_damping, "N s/m must be finite and >= 0");
}

std::string_view to_string(RootKind kind) {
  switch (kind) {
    case RootKind::surface_plane:
      return "surface_plane";
    case RootKind::opening:
      return "opening";
    case RootKind::bottom_plane:
      return "bottom_plane";
    case RootKind::near_wall_plane:
      return "near_wall_plane";
    case RootKind::far_wall_plane:
      return "far_wall_plane";
    case RootKind::hole_span:
      return "hole_span";
    case RootKind::normal_force:
      return "normal_force";
    case RootKind::reload:
      return "reload";
    case RootKind::penetration:
      return "penetration";
    case RootKind::bottom_penetration:
      return "bottom_penetration";
    case RootKind::wall_penetration:
      return "wall_penetration";
    case RootKind::slip_velocity:
      return "slip_velocity";
    case RootKind::stick_limit_positive:
      return "stick_limit_positive";
    case RootKind::stick_limit_negative:
      return "stick_limit_negative";
  }
  return "?";
}

RootSet root_kinds(const ContactMode& mode) {
  RootSet set;
  auto add = [&set](RootKind k) { set.kind[static_cast<std::size_t>(set.count++)] = k; };
  switch (mode.face) {
    case Face::free_above:
      add(RootKind::surface_plane);
      return set;
    case Face::free_in_hole:
      add(RootKind::opening);
      add(RootKind::bottom_plane);
      add(RootKind::near_wall_plane);
      add(RootKind::far_wall_plane);
      return set;
    case Face::bottom_near_corner:
    case Face::bottom_far_corner:
      add(RootKind::bottom_penetration);
      add(RootKind::wall_penetration);
      return set;
    case Face::top:
      add(RootKind::hole_span);
      break;
    case Face::bottom:
      add(RootKind::near_wall_plane);
      add(RootKind::far_wall_plane);
      break;
    case Face::near_wall:
    case Face::far_wall:
      add(RootKind::opening);
      add(RootKind::bottom_plane);
      break;
  }
  switch (mode.friction) {
    case Friction::separating:
      add(RootKind::penetration);
      add(RootKind::reload);
      break;
    case Friction::slip_positive:
    case Friction::slip_negative:
      add(RootKind::normal_force);
      add(RootKind::slip_velocity);
      break;
    case Friction::stick:
      add(RootKind::normal_force);
      add(RootKind::stick_limit_positive);
      add(RootKind::stick_limit_negative);
      break;
    case Friction::none:
      add(RootKind::normal_force);
      break;
  }
  return set;
}

int root_count(const ContactMode& mode) {
  return root_kinds(mode).count;
}

void root_functions(const SurfaceParameters& surface, const ContactMode& mode,
                    const Eigen::Vector2d& p, const Eigen::Vector2d& pd, double* g) {
  const RootSet set = root_kinds(mode);
  for (int i = 0; i < set.count; ++i)
    g[i] = root_value(surface, mode, set.kind[static_cast<std::size_t>(i)], p, pd);
}

Eigen::Vector2d contact_force(const SurfaceParameters& s, const ContactMode& mode,
                              const Eigen::Vector2d& p, const Eigen::Vector2d& pd) {
  if (is_free(mode.face) || mode.friction == Friction::separating) return Eigen::Vector2d::Zero();
  if (is_corner(mode.face)) {
    // Both normal springs, each clamped at 0; no friction in a corner.
    const Face wall = corner_wall(mode.face);
    return std::max(0.0, raw_normal(s, Face::bottom, p, pd)) * frame(s, Face::bottom).n() +
           std::max(0.0, raw_normal(s, wall, p, pd)) * frame(s, wall).n();
  }
  const FaceFrame f = frame(s, mode.face);
  const double fn = std::max(0.0, raw_normal(s, mode.face, p, pd));
  const double limit = s.mu * fn;
  double ft = friction_force(s, mode, fn, p, pd);
  if (mode.friction == Friction::stick) ft = std::clamp(ft, -limit, limit);
  return fn * f.n() + ft * f.t();
}

ContactMode next_mode(const SurfaceParameters& surface, const ContactMode& mode,
                      const Eigen::Vector2d& p, const Eigen::Vector2d& pd,
                      const int* root_directions, const TipLoad& load) {
  const RootSet set = root_kinds(mode);
  RootMask fell = 0;
  for (int i = 0; i < set.count; ++i)
    if (root_directions[i] < 0) fell |= bit(set.kind[static_cast<std::size_t>(i)]);
  if (fell == 0) return mode;
  if (is_free(mode.face)) return next_free(surface, mode, p, pd, fell, load);
  if (is_corner(mode.face)) return next_corner(surface, mode, p, pd, fell, load);
  return next_single_face(surface, mode, p, pd, fell, load);
}

ContactMode initial_mode(const SurfaceParameters& s, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& pd, const TipLoad& load) {
  const double bottom_x1 = s.surface_x1 + s.depth;
  if (p(0) <= s.surface_x1) return {Face::free_above, Friction::none, 0.0};
  if (in_span(s, p(1))) {
    if (p(0) < bottom_x1) return {Face::free_in_hole, Friction::none, 0.0};
    return enter_face(s, Face::bottom, p, pd, load);
  }
  const Face wall = p(1) <= s.hole_x2_low ? Face::near_wall : Face::far_wall;
  const double top_depth = frame(s, Face::top).penetration(p);
  const double wall_depth = frame(s, wall).penetration(p);
  if (wall_depth >= top_depth) return enter_face(s, Face::top, p, pd, load);
  if (p(0) < bottom_x1) return enter_face(s, wall, p, pd, load);
  return {wall == Face::near_wall ? Face::bottom_near_corner : Face::bottom_far_corner,
          Friction::none, 0.0};
}

}  // namespace hic::model
