// A rigid round peg against a box with a round hole (model/contact_geometry/peg_contact.h):
// contact points, depths, normals, forces and the moment about the tip, each against a hand
// computation in the plane of tilt (docs/peg-in-hole-3d.md, "Contact points of a rigid peg").
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "model/contact_geometry/peg_contact.h"

namespace hic::model {
namespace {

constexpr double kHole = 0.01025;  // m, hole radius (a 20.5 mm hole)
constexpr double kPeg = 0.01;      // m, peg radius (a 20 mm peg)
constexpr double kK = 1e6;         // N/m, contact stiffness
constexpr double kLength = 1e-12;  // m, tolerance on positions and depths (round-off is 1e-18)

std::vector<ContactSolid> hole_box(double mu = 0.0, double hole = kHole) {
  ContactSolid c;
  c.solid.kind = SolidKind::box_with_hole;
  c.solid.min = {-0.1, -0.1, -0.1};
  c.solid.max = {0.1, 0.1, 0.0};
  c.solid.hole_shape = HoleShape::round;
  c.solid.hole_radius = hole;
  c.solid.hole_depth = 0.05;
  c.material.stiffness = kK;
  c.material.mu = mu;
  c.material.stick_stiffness = kK;
  return {c};
}

PegShape peg_shape() {
  return {kPeg, 0.06, 32};
}

// Whitney's two-point contact in the x-z plane: the peg's top leans towards +x by theta, its
// tip's -x edge (rim point 16 of 32) is depth_a into the -x wall, and the mouth's +x edge is
// depth_b into the peg's +x side.
struct TwoPoint {
  double theta, depth_a, depth_b;
  RigidBodyState peg;
  double lever_b;  // m, the mouth contact's distance along the axis from the tip face
};

TwoPoint two_point(double theta, double depth_a, double depth_b, double hole = kHole) {
  TwoPoint t{theta, depth_a, depth_b, {}, 0.0};
  t.peg.R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double c = std::cos(theta), s = std::sin(theta);
  // Tip edge at x = p_x - r cos(theta) = -(R + depth_a); the mouth edge (R, 0, 0) at the
  // distance (R - p_x) cos(theta) + p_z sin(theta) = r - depth_b from the axis.
  const double px = kPeg * c - hole - depth_a;
  const double pz = (kPeg - depth_b - (hole - px) * c) / s;
  t.peg.p = {px, 0.0, pz};
  t.lever_b = (hole - px) * s - pz * c;
  return t;
}

TEST(PegContact, FreeInsideAndAboveTheHole) {
  RigidBodyState peg;
  peg.p = {0.0, 0.0, -0.02};
  EXPECT_EQ(peg_contacts(hole_box(), peg_shape(), peg).count, 0);
  peg.p = {0.0, 0.0, 0.01};
  EXPECT_EQ(peg_contacts(hole_box(), peg_shape(), peg).count, 0);
}

TEST(PegContact, FlatLandingOnTheTopFacePushesEvenlyWithNoMoment) {
  RigidBodyState peg;
  peg.p = {0.05, 0.0, -2e-6};
  const auto solids = hole_box();
  const PegContacts c = peg_contacts(solids, peg_shape(), peg);
  ASSERT_EQ(c.count, 32);
  for (int i = 0; i < c.count; ++i) {
    EXPECT_EQ(c.contact[i].face, face::top);
    EXPECT_NEAR(c.contact[i].depth, 2e-6, kLength);
  }
  const Wrench w = peg_contact_wrench(solids, c, peg);
  EXPECT_NEAR((w.force - Eigen::Vector3d(0.0, 0.0, 32 * kK * 2e-6)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(w.moment.norm(), 0.0, 1e-12);
}

TEST(PegContact, TiltedPegInTwoPointContactMatchesTheHandComputation) {
  const double theta = 2.0 * std::numbers::pi / 180.0;
  const TwoPoint t = two_point(theta, 1e-6, 2e-6);
  const auto solids = hole_box();
  const PegContacts c = peg_contacts(solids, peg_shape(), t.peg);
  ASSERT_EQ(c.count, 2);
  const double cs = std::cos(theta), sn = std::sin(theta);

  const PegContact& a = c.contact[0];  // the tip's edge on the -x wall
  EXPECT_EQ(a.feature, PegFeature::tip_rim);
  EXPECT_EQ(a.rim_index, 16);
  EXPECT_EQ(a.face, face::round_wall);
  EXPECT_NEAR(a.depth, 1e-6, kLength);
  const Eigen::Vector3d xa(t.peg.p.x() - kPeg * cs, 0.0, t.peg.p.z() + kPeg * sn);
  EXPECT_NEAR((a.point - xa).norm(), 0.0, kLength);
  EXPECT_NEAR((a.normal - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);

  const PegContact& b = c.contact[1];  // the mouth's edge on the peg's side
  EXPECT_EQ(b.feature, PegFeature::hole_rim);
  EXPECT_NEAR(b.depth, 2e-6, kLength);
  EXPECT_NEAR((b.point - Eigen::Vector3d(kHole, 0.0, 0.0)).norm(), 0.0, kLength);
  EXPECT_NEAR((b.normal - Eigen::Vector3d(-cs, 0.0, sn)).norm(), 0.0, 1e-12);
  EXPECT_GT(t.lever_b, 0.0);
  EXPECT_LT(t.lever_b, peg_shape().length);

  // Forces f1 = k depth_a along +x, f2 = k depth_b perpendicular to the axis; the moment about
  // the tip in the plane of tilt: f1 at the lever r sin(theta) above p, f2 at the lever l
  // along the axis (it is perpendicular to the axis): M_y = f1 r sin(theta) - f2 l.
  const double f1 = kK * 1e-6, f2 = kK * 2e-6;
  const Wrench w = peg_contact_wrench(solids, c, t.peg);
  EXPECT_NEAR(w.force.x(), f1 - f2 * cs, 1e-9);
  EXPECT_NEAR(w.force.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.force.z(), f2 * sn, 1e-9);
  EXPECT_NEAR(w.moment.y(), f1 * kPeg * sn - f2 * t.lever_b, 1e-9 * f2 * t.lever_b);
  EXPECT_NEAR(w.moment.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.moment.z(), 0.0, 1e-12);
}

// Whitney's two-point depth l2 = (D - d cos(theta)) / sin(theta) (docs/peg-in-hole-3d.md): at
// the onset of two-point contact the mouth touches the peg's side l2 along the axis from the tip
// face. The table's holes (20.1 and 20.5 mm) and tilts (1-3 degrees), at depths of 1 nm.
TEST(PegContact, TheMouthTouchesTheSideAtWhitneysTwoPointDepth) {
  for (const double hole : {0.01005, 0.01025}) {
    for (const double degrees : {1.0, 2.0, 3.0}) {
      const double theta = degrees * std::numbers::pi / 180.0;
      const TwoPoint t = two_point(theta, 1e-9, 1e-9, hole);
      const PegContacts c = peg_contacts(hole_box(0.0, hole), peg_shape(), t.peg);
      ASSERT_EQ(c.count, 2) << hole << " " << degrees;
      const PegContact& b = c.contact[1];
      ASSERT_EQ(b.feature, PegFeature::hole_rim);
      const double l2 = (2.0 * hole - 2.0 * kPeg * std::cos(theta)) / std::sin(theta);
      // The two 1 nm depths widen the span by 2 nm: l2 grows by 2e-9 / sin(theta) (1.1e-7 m at
      // 1 degree); the tolerance is 1.5 times that.
      EXPECT_NEAR((b.point - t.peg.p).dot(t.peg.R.col(2)), l2, 3e-9 / std::sin(theta))
          << hole << " " << degrees;
    }
  }
}

// Whitney's two-point sliding line (docs/peg-in-hole-3d.md, "Statics of two-point contact"):
// the applied ratios X = Fx/Fz, Y = M/(r Fz) of a peg sliding in at two points satisfy
// Y = lambda - mu (1 + lambda) X, lambda = l/(mu d), in the small-angle statics. Our frame is
// that section's turned by 180 degrees about y (tip contact on the -x wall, z out of the hole),
// so its Fx, Fz are our contact force's x and z and its M (positive turning the top away from the
// tip's wall) is minus the contact moment's y. The exact geometry departs from the line at first
// order in theta (measured: 1.27, 1.38, 1.45 theta relative at 0.4, 0.2, 0.1 degrees); the bound
// is 2 theta.
TEST(PegContact, TwoPointSlidingLiesOnWhitneysLineToFirstOrderInTheTilt) {
  const double hole = 0.01005, mu = 0.3;
  const PegShape shape{kPeg, 0.2, 32};
  for (const double degrees : {0.4, 0.2, 0.1}) {
    const double theta = degrees * std::numbers::pi / 180.0;
    // The tip 0.2 um into the wall: with 50 um of clearance the rim's neighbouring points
    // 11.25 degrees away stay out of it.
    TwoPoint t = two_point(theta, 2e-7, 3e-6, hole);
    t.peg.v = -1.0 * t.peg.R.col(2);  // 1 m/s: the regularisation's share is 5e-7
    auto solids = hole_box(mu, hole);
    solids[0].solid.hole_depth = 0.09;  // the tip is 60 mm deep at 0.1 degrees
    const PegContacts c = peg_contacts(solids, shape, t.peg);
    ASSERT_EQ(c.count, 2) << degrees;
    const Wrench w = peg_contact_wrench(solids, c, t.peg);
    const double fz = w.force.z(), x = w.force.x() / fz, y = -w.moment.y() / (kPeg * fz);
    const double lambda = t.lever_b / (mu * 2.0 * kPeg);
    EXPECT_NEAR(y, lambda - mu * (1.0 + lambda) * x, 2.0 * theta * std::abs(y)) << degrees;
  }
}

TEST(PegContact, FrictionOfAPegSlidingInOpposesTheInsertion) {
  const double theta = 2.0 * std::numbers::pi / 180.0, mu = 0.3, speed = 0.01;
  TwoPoint t = two_point(theta, 1e-6, 2e-6);
  const Eigen::Vector3d axis = t.peg.R.col(2);
  t.peg.v = -speed * axis;  // sliding in along its own axis
  const auto solids = hole_box(mu);
  const PegContacts c = peg_contacts(solids, peg_shape(), t.peg);
  ASSERT_EQ(c.count, 2);
  const double cs = std::cos(theta), sn = std::sin(theta);
  const double f1 = kK * 1e-6, f2 = kK * 2e-6;
  // At A the wall's tangent along the motion is z (|vt| = speed cos(theta)); at B the motion
  // is tangent (the normal is perpendicular to the axis): |vt| = speed. Regularised Coulomb:
  // mu fn |vt| / sqrt(|vt|^2 + v_s^2), v_s = 1 mm/s.
  const double vta = speed * cs, vs = 1e-3;
  const double fa = mu * f1 * vta / std::sqrt(vta * vta + vs * vs);
  const double fb = mu * f2 * speed / std::sqrt(speed * speed + vs * vs);
  const Eigen::Vector3d expected =
      Eigen::Vector3d(f1, 0.0, fa) + f2 * Eigen::Vector3d(-cs, 0.0, sn) + fb * axis;
  const Wrench w = peg_contact_wrench(solids, c, t.peg);
  EXPECT_NEAR((w.force - expected).norm(), 0.0, 1e-9);
}

TEST(PegContact, StraightPegAgainstTheWallFindsTheRimBetweenSamples) {
  // Pressed towards azimuth 30 degrees, between the hole rim's 64 samples: the side touches the
  // mouth at 30 degrees exactly, depth r - (R - e); the tip rim's points near 30 degrees are in
  // the wall by |p + r u_i| - R.
  const double alpha = std::numbers::pi / 6.0, depth = 2e-6;
  const double e = kHole - kPeg + depth;
  RigidBodyState peg;
  peg.p = {e * std::cos(alpha), e * std::sin(alpha), -0.02};
  const PegShape shape = peg_shape();
  const PegContacts c = peg_contacts(hole_box(), shape, peg);
  int tips = 0;
  for (int i = 0; i < shape.rim_points; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / shape.rim_points;
    const Eigen::Vector2d x(peg.p.x() + kPeg * std::cos(phi), peg.p.y() + kPeg * std::sin(phi));
    if (x.norm() <= kHole) continue;
    const PegContact& t = c.contact[tips++];
    EXPECT_EQ(t.rim_index, i);
    EXPECT_NEAR(t.depth, x.norm() - kHole, kLength);
    EXPECT_NEAR((t.normal.head<2>() + x.normalized()).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(tips, 1);  // 33.75 degrees (22.5 is 0.1 um short of the wall)
  ASSERT_EQ(c.count, tips + 1);
  const PegContact& rim = c.contact[tips];
  EXPECT_EQ(rim.feature, PegFeature::hole_rim);
  EXPECT_NEAR(rim.depth, depth, kLength);
  EXPECT_NEAR(
      (rim.point - Eigen::Vector3d(kHole * std::cos(alpha), kHole * std::sin(alpha), 0.0)).norm(),
      0.0, kLength);
  EXPECT_NEAR((rim.normal + Eigen::Vector3d(std::cos(alpha), std::sin(alpha), 0.0)).norm(), 0.0,
              1e-12);
}

TEST(PegContact, DampingResistsApproachAndAPullingPushIsNoForce) {
  const TwoPoint t = two_point(2.0 * std::numbers::pi / 180.0, 1e-6, 2e-6);
  auto solids = hole_box();
  solids[0].material.damping = 100.0;  // N s/m
  PegContact a = peg_contacts(solids, peg_shape(), t.peg).contact[0];
  RigidBodyState moving = t.peg;
  moving.v = {-1e-3, 0.0, 0.0};  // into the -x wall: depth grows at 1 mm/s
  EXPECT_NEAR(peg_contact_force(solids[0].material, a, moving).x(), kK * 1e-6 + 100.0 * 1e-3,
              1e-12);
  moving.v = {0.02, 0.0, 0.0};  // leaving fast: k depth + c rate = 1 - 2 < 0
  EXPECT_EQ(peg_contact_force(solids[0].material, a, moving), Eigen::Vector3d::Zero());
}

TEST(PegContact, ValidateNamesTheBadField) {
  EXPECT_THROW(validate(PegShape{0.0, 0.06, 32}), std::invalid_argument);
  EXPECT_THROW(validate(PegShape{0.01, NAN, 32}), std::invalid_argument);
  EXPECT_THROW(validate(PegShape{0.01, 0.06, 2}), std::invalid_argument);
  EXPECT_THROW(validate(PegShape{0.01, 0.06, kMaxRimPoints + 1}), std::invalid_argument);
  EXPECT_NO_THROW(validate(peg_shape()));
}

}  // namespace
}  // namespace hic::model
