#pragma once
// A rigid round peg against the solids (docs/peg-in-hole-3d.md, "Contact points of a rigid
// peg"; issue 22, item 2): where a tilted peg touches a box with a round hole, and the force and
// moment those contacts exert about the peg's tip. Two kinds of contact:
//   - tip rim: a point of the tip face's rim circle inside the material (a hole wall, the hole's
//     bottom, the top face): its face's depth and normal, as for the tool point (solid.h);
//   - hole rim: the hole's mouth edge (a convex edge) inside the peg's side: the rim point
//     deepest in the cylinder, depth r - (its distance from the peg's axis), pushing the peg
//     away from it, perpendicular to the axis.
// A tilted peg in two-point contact has one of each (Whitney 1982). Penalty forces per contact,
// as the tool point's: fn = max(0, k depth + c d(depth)/dt) along the normal, and kinetic
// Coulomb friction mu fn against the peg's sliding velocity at the contact, regularised as
// vt / sqrt(|vt|^2 + v_s^2), v_s = 1 mm/s, plus viscous -b vt. No stick modes: this is the
// geometry and force layer a rigid-tool plant builds on. Pure functions, no allocation.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "model/contact_geometry/point_contact.h"
#include "model/rigid_body_state.h"
#include "model/wrench.h"

namespace hic::model {

struct PegShape {
  double radius = 0.0;  // m
  double length = 0.0;  // m, from the tip face along the axis
  int rim_points = 32;  // on the tip's rim circle, the first on the tool frame's +x axis
};

// Throws std::invalid_argument naming the field when the shape is not well formed.
void validate(const PegShape& shape);

enum class PegFeature { tip_rim, hole_rim };

struct PegContact {
  PegFeature feature = PegFeature::tip_rim;
  int solid = -1;
  int face = -1;                          // tip rim: the face entered; hole rim: -1
  int rim_index = -1;                     // tip rim: the rim point's number
  Eigen::Vector3d point{0.0, 0.0, 0.0};   // m, base frame: where the force acts
  Eigen::Vector3d normal{0.0, 0.0, 1.0};  // unit, the normal force's direction on the peg
  double depth = 0.0;                     // m, > 0
};

constexpr int kMaxRimPoints = 256;
constexpr int kMaxPegContacts = kMaxRimPoints + 8;

struct PegContacts {
  std::array<PegContact, kMaxPegContacts> contact{};
  int count = 0;
};

// Below, the peg's state has p at the tip face's centre (the tool point) and R the tool frame,
// its z column the axis, from the tip into the peg.

// Rim point i of the tip face, base frame.
Eigen::Vector3d rim_point(const PegShape& shape, const RigidBodyState& peg, int i);

// Every contact of the peg with the solids; a solid gives at most one hole-rim contact.
PegContacts peg_contacts(const std::vector<ContactSolid>& solids, const PegShape& shape,
                         const RigidBodyState& peg);

// The force of one contact on the peg, N (normal push and friction; 0 when the push is not).
Eigen::Vector3d peg_contact_force(const ContactMaterial& material, const PegContact& contact,
                                  const RigidBodyState& peg);

// The sum of the contacts' forces on the peg and of their moments about p, the tip face's centre.
Wrench peg_contact_wrench(const std::vector<ContactSolid>& solids, const PegContacts& contacts,
                          const RigidBodyState& peg);

}  // namespace hic::model
