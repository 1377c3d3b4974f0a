#include "model/contact_geometry/peg_contact.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace hic::model {
namespace {

// The hole's rim is sampled at this many azimuths, then the deepest sample's neighbourhood is
// refined by bisection: 2^-60 of the bracket's 11 degrees is below 1e-17 rad.
constexpr int kRimSamples = 64;
constexpr int kRefineSteps = 60;

// The hole's rim point at azimuth phi against the peg's side.
struct RimPoint {
  double depth = 0.0;  // m, radius - distance from the axis
  double axial = 0.0;  // m, along the axis from the tip face
  Eigen::Vector3d point{0.0, 0.0, 0.0};
  Eigen::Vector3d normal{0.0, 0.0,
                         1.0};  // on the peg: from the rim point away from the axis's side
};

RimPoint rim_against_side(const Solid& s, const PegShape& shape, const RigidBodyState& peg,
                          double phi) {
  RimPoint out;
  out.point = {s.hole_center.x() + s.hole_radius * std::cos(phi),
               s.hole_center.y() + s.hole_radius * std::sin(phi), s.max.z()};
  const Eigen::Vector3d axis = peg.R.col(2);
  const Eigen::Vector3d rel = out.point - peg.p;
  out.axial = rel.dot(axis);
  const Eigen::Vector3d radial = rel - out.axial * axis;  // from the axis to the rim point
  const double distance = radial.norm();
  out.depth = shape.radius - distance;
  if (distance > 0.0) out.normal = -radial / distance;
  return out;
}

// The rate of the squared distance from the axis along the rim, halved: radial . dc/dphi / R
// (radial is perpendicular to the axis); it rises through 0 at the deepest point.
double distance_slope(const Solid& s, const PegShape& shape, const RigidBodyState& peg,
                      double phi) {
  const RimPoint r = rim_against_side(s, shape, peg, phi);
  const double distance = shape.radius - r.depth;
  return -distance * r.normal.dot(Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0));
}

// The deepest rim point: the best of kRimSamples azimuths, then bisection on the slope of the
// distance in the samples' neighbourhood. (Searching on the depth itself stalls at 1e-7 rad:
// near its maximum the depth is flat to round-off.)
RimPoint deepest_rim_point(const Solid& s, const PegShape& shape, const RigidBodyState& peg) {
  const double step = 2.0 * std::numbers::pi / kRimSamples;
  double best_phi = 0.0, best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kRimSamples; ++k) {
    const double d = rim_against_side(s, shape, peg, k * step).depth;
    if (d > best) {
      best = d;
      best_phi = k * step;
    }
  }
  double lo = best_phi - step, hi = best_phi + step;
  if (!(distance_slope(s, shape, peg, lo) < 0.0 && distance_slope(s, shape, peg, hi) > 0.0)) {
    return rim_against_side(s, shape, peg, best_phi);  // no single minimum in the bracket
  }
  for (int k = 0; k < kRefineSteps; ++k) {
    const double mid = 0.5 * (lo + hi);
    (distance_slope(s, shape, peg, mid) < 0.0 ? lo : hi) = mid;
  }
  return rim_against_side(s, shape, peg, 0.5 * (lo + hi));
}

void add(PegContacts& out, const PegContact& c) {
  if (out.count == kMaxPegContacts) {
    throw std::length_error("more than " + std::to_string(kMaxPegContacts) + " peg contacts");
  }
  out.contact[static_cast<std::size_t>(out.count++)] = c;
}

void add_tip_rim(PegContacts& out, const std::vector<ContactSolid>& solids, const PegShape& shape,
                 const RigidBodyState& peg) {
  for (int i = 0; i < shape.rim_points; ++i) {
    const Eigen::Vector3d x = rim_point(shape, peg, i);
    for (std::size_t k = 0; k < solids.size(); ++k) {  // a point is in one solid at most
      const Solid& s = solids[k].solid;
      if (!(solid_gap(s, x) < 0.0)) continue;
      const int f = least_penetration_face(s, x);
      const FacePoint fp = face_point(s, f, x);
      if (!(fp.depth > 0.0)) continue;
      add(out, {PegFeature::tip_rim, static_cast<int>(k), f, i, x, fp.normal, fp.depth});
      break;
    }
  }
}

void add_hole_rims(PegContacts& out, const std::vector<ContactSolid>& solids, const PegShape& shape,
                   const RigidBodyState& peg) {
  for (std::size_t k = 0; k < solids.size(); ++k) {
    const Solid& s = solids[k].solid;
    if (!round_hole(s)) continue;  // a rectangular mouth's edges are not modelled
    const RimPoint r = deepest_rim_point(s, shape, peg);
    if (!(r.depth > 0.0) || r.axial < 0.0 || r.axial > shape.length) continue;
    add(out, {PegFeature::hole_rim, static_cast<int>(k), -1, -1, r.point, r.normal, r.depth});
  }
}

}  // namespace

void validate(const PegShape& shape) {
  if (!(shape.radius > 0.0) || !std::isfinite(shape.radius)) {
    throw std::invalid_argument("peg radius must be positive and finite");
  }
  if (!(shape.length > 0.0) || !std::isfinite(shape.length)) {
    throw std::invalid_argument("peg length must be positive and finite");
  }
  if (shape.rim_points < 3 || shape.rim_points > kMaxRimPoints) {
    throw std::invalid_argument("peg rim_points must be 3 to " + std::to_string(kMaxRimPoints));
  }
}

Eigen::Vector3d rim_point(const PegShape& shape, const RigidBodyState& peg, int i) {
  const double phi = 2.0 * std::numbers::pi * i / shape.rim_points;
  return peg.p + shape.radius * (std::cos(phi) * peg.R.col(0) + std::sin(phi) * peg.R.col(1));
}

PegContacts peg_contacts(const std::vector<ContactSolid>& solids, const PegShape& shape,
                         const RigidBodyState& peg) {
  PegContacts out;
  add_tip_rim(out, solids, shape, peg);
  add_hole_rims(out, solids, shape, peg);
  return out;
}

Eigen::Vector3d peg_contact_force(const ContactMaterial& material, const PegContact& contact,
                                  const RigidBodyState& peg) {
  // The velocity of the peg's material point at the contact.
  const Eigen::Vector3d velocity = peg.v + peg.w.cross(contact.point - peg.p);
  const double normal_speed = velocity.dot(contact.normal);
  const double fn = material.stiffness * contact.depth - material.damping * normal_speed;
  if (!(fn > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d vt = velocity - normal_speed * contact.normal;
  const double scale = std::sqrt(vt.squaredNorm() + kSlipLeanSpeed * kSlipLeanSpeed);
  return fn * contact.normal - (material.mu * fn / scale) * vt - material.viscous * vt;
}

Wrench peg_contact_wrench(const std::vector<ContactSolid>& solids, const PegContacts& contacts,
                          const RigidBodyState& peg) {
  Wrench w;
  for (int i = 0; i < contacts.count; ++i) {
    const PegContact& c = contacts.contact[static_cast<std::size_t>(i)];
    const Eigen::Vector3d f =
        peg_contact_force(solids[static_cast<std::size_t>(c.solid)].material, c, peg);
    w.force += f;
    w.moment += (c.point - peg.p).cross(f);
  }
  return w;
}

}  // namespace hic::model
