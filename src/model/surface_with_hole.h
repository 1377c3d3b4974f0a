#pragma once
// The environment of the peg-in-the-hole task (HIC paper section IV-B, Fig. 11): a surface
// with a rectangular hole in the task plane, touched by a point tool tip through penalty
// spring-dampers with Coulomb + viscous friction. Pure functions; nothing allocates.
//
// Geometry: material at x1 > surface_x1, except the hole
//   hole_x2_low < x2 < hole_x2_high,  surface_x1 < x1 < surface_x1 + depth.
// The tip is a point; a peg of width w in a slot of width W is the slot narrowed by w/2 on each
// side (hole_x2_low/high bound the peg's centre line).
//
// Event protocol (CVODE): every root function of a mode is positive while the mode holds; a
// falling crossing (CVodeGetRootInfo direction -1) ends the mode. Callers should set
// CVodeSetRootDirection to -1 for all components; if they do not, next_mode() returns the mode
// unchanged for rising crossings. Just after a switch the new mode's functions are positive or
// zero-and-moving-away (CVODE masks a component that is zero at t0), so no root re-triggers.
// The number of roots depends on the mode: call CVodeRootInit(root_count(mode)) on each switch.
// Details, forces and the transition table: docs/contact-model.md.
#include <Eigen/Core>
#include <array>
#include <string_view>

#include "model/contact_mode.h"

namespace hic::model {

struct SurfaceParameters {
  double surface_x1 = 0.0;       // m, the surface plane x1 = surface_x1 (material beyond it)
  double hole_x2_low = 0.0;      // m, the hole's near wall (tip centre line, clearance folded in)
  double hole_x2_high = 0.0;     // m, the hole's far wall
  double depth = 0.0;            // m, hole bottom at x1 = surface_x1 + depth
  double stiffness = 0.0;        // N/m, normal penalty spring of every face
  double damping = 0.0;          // N s/m, normal penalty damper (Kelvin-Voigt, clamped at 0)
  double mu = 0.0;               // 1, Coulomb coefficient (static = kinetic)
  double viscous = 0.0;          // N s/m, viscous friction while slipping
  double stick_stiffness = 0.0;  // N/m, tangential spring while sticking
  double stick_damping = 0.0;    // N s/m, tangential damper while sticking
};

// Throws hic::InputError naming the field, its value and the rule broken.
void validate(const SurfaceParameters& surface);

// What each root function watches. Each is positive while the mode holds.
enum class RootKind {
  surface_plane,         // free_above: surface_x1 - p1 (tip reaches the surface plane)
  opening,               // in the hole: p1 - surface_x1 (tip leaves through the opening)
  bottom_plane,          // in the hole / on a wall: surface_x1 + depth - p1
  near_wall_plane,       // in the hole / on the bottom: p2 - hole_x2_low
  far_wall_plane,        // in the hole / on the bottom: hole_x2_high - p2
  hole_span,             // on top: max(low - p2, p2 - high) (tip slides over the hole edge)
  normal_force,          // loaded single face: k delta + c delta_dot (normal force reaches 0)
  reload,                // separating: -(k delta + c delta_dot) (normal force turns positive)
  penetration,           // separating: delta (tip leaves the wall)
  bottom_penetration,    // corner: delta of the bottom
  wall_penetration,      // corner: delta of the wall
  slip_velocity,         // slipping: +-v_t (slip velocity reaches 0)
  stick_limit_positive,  // stick: mu fn + f_t (friction reaches -mu fn: breaks away along +t)
  stick_limit_negative,  // stick: mu fn - f_t (friction reaches +mu fn: breaks away along -t)
};

std::string_view to_string(RootKind kind);

inline constexpr int kMaxRootCount = 5;

struct RootSet {
  int count = 0;
  std::array<RootKind, kMaxRootCount> kind{};
};

// The roots of a mode, in the order root_functions() fills them.
RootSet root_kinds(const ContactMode& mode);
int root_count(const ContactMode& mode);

// g[0 .. root_count(mode)) at tip position p [m], velocity pd [m/s].
void root_functions(const SurfaceParameters& surface, const ContactMode& mode,
                    const Eigen::Vector2d& p, const Eigen::Vector2d& pd, double* g);

// The force [N] the environment exerts on the tool tip. The normal force is clamped at 0 and the
// stick force at mu fn: both clamps are inactive while the mode holds and only guard the
// evaluations the integrator makes while it locates a root.
Eigen::Vector2d contact_force(const SurfaceParameters& surface, const ContactMode& mode,
                              const Eigen::Vector2d& p, const Eigen::Vector2d& pd);

// What else acts on the tip, for the stick-or-slip test: force [N] on the tip from everything
// but this contact, and the tip's inverse inertia W [1/kg] (xdd = W * total force). For the arm
// tip W = D^-1 and force = J^-T u - h; for a tool of mass m, W = I/m. Only the direction of
// W matters when W is isotropic.
struct TipLoad {
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  Eigen::Matrix2d inverse_inertia = Eigen::Matrix2d::Identity();
};

// The mode after the roots flagged in root_directions (CVodeGetRootInfo: -1 falling, +1 rising,
// 0 none; root_count(mode) entries) at the state where the integrator stopped. Only falling
// crossings change the mode. Entering stick puts the anchor where the stick spring balances the
// load, so the stick-limit roots start strictly positive.
ContactMode next_mode(const SurfaceParameters& surface, const ContactMode& mode,
                      const Eigen::Vector2d& p, const Eigen::Vector2d& pd,
                      const int* root_directions, const TipLoad& load = {});

// The mode for a tip starting at p, pd: free above or in the hole, or, inside the material, the
// face of least penetration (the bottom below the hole).
ContactMode initial_mode(const SurfaceParameters& surface, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& pd, const TipLoad& load = {});

}  // namespace hic::model
