// The tool point against 3-D solids (model/contact_geometry/): geometry on constructed
// points, and event-driven runs (our own RK4 with bisection on the root functions) against
// closed forms: a block pushed tangentially (sticks while |Ft| < mu Fn, breaks away at
// Ft = mu Fn, then slips against mu Fn), a block sliding to rest under kinetic friction, and a
// frictionless point sliding off a top face into a round hole, onto its bottom, into the corner.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact_geometry/point_contact.h"
#include "model/contact_geometry/solid.h"

namespace hic::model {
namespace {

Solid round_hole_box() {
  Solid s;
  s.kind = SolidKind::box_with_hole;
  s.min = {-0.1, -0.1, -0.1};
  s.max = {0.1, 0.1, 0.0};
  s.hole_shape = HoleShape::round;
  s.hole_center = {0.0, 0.0};
  s.hole_radius = 0.01;
  s.hole_depth = 0.005;
  return s;
}

Solid square_hole_box() {
  Solid s = round_hole_box();
  s.hole_shape = HoleShape::rectangular;
  s.hole_half = {0.01, 0.02};
  return s;
}

TEST(Solid, HalfSpaceDepthNormalAndGap) {
  Solid s;
  s.point = {0.0, 0.0, 1.0};
  s.normal = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  const Eigen::Vector3d p(0.0, 0.0, 0.5);  // 0.5 / sqrt(2) inside
  const FacePoint fp = face_point(s, face::plane, p);
  EXPECT_NEAR(fp.depth, 0.5 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((fp.normal - s.normal).norm(), 0.0, 1e-15);
  EXPECT_NEAR(solid_gap(s, p), -fp.depth, 1e-15);
  EXPECT_EQ(least_penetration_face(s, p), face::plane);
  EXPECT_EQ(least_penetration_face(s, Eigen::Vector3d(0.0, 0.0, 2.0)), -1);
}

TEST(Solid, BoxFacesAndGap) {
  Solid s;
  s.kind = SolidKind::box;
  s.min = {0.0, 0.0, 0.0};
  s.max = {1.0, 2.0, 3.0};
  // Inside, nearest the x_max face (0.1 away) and the y_min face (0.2 away).
  const Eigen::Vector3d p(0.9, 0.2, 1.5);
  EXPECT_EQ(least_penetration_face(s, p), face::x_max);
  EXPECT_NEAR(face_point(s, face::x_max, p).depth, 0.1, 1e-15);
  EXPECT_NEAR(face_point(s, face::y_min, p).depth, 0.2, 1e-15);
  EXPECT_EQ(face_point(s, face::y_min, p).normal, -Eigen::Vector3d::UnitY());
  EXPECT_NEAR(solid_gap(s, p), -0.1, 1e-15);
  EXPECT_NEAR(solid_gap(s, Eigen::Vector3d(0.5, 1.0, 3.25)), 0.25, 1e-15);  // above the top
  // The top face's extent: positive inside its rectangle, 0 on the edge x = 1, negative past it.
  EXPECT_NEAR(face_extent(s, face::top, Eigen::Vector3d(0.75, 1.0, 3.0)), 0.25, 1e-15);
  EXPECT_NEAR(face_extent(s, face::top, Eigen::Vector3d(1.0, 1.0, 3.0)), 0.0, 1e-15);
  EXPECT_LT(face_extent(s, face::top, Eigen::Vector3d(1.01, 1.0, 3.0)), 0.0);
  EXPECT_EQ(concave_neighbours(s, face::top).count, 0);
}

TEST(Solid, RoundHoleWallBottomRimAndFreeHole) {
  const Solid s = round_hole_box();
  // In the hole, above the bottom: free.
  EXPECT_GT(solid_gap(s, Eigen::Vector3d(0.003, 0.004, -0.002)), 0.0);
  // min(r - |rho|, height above the bottom) = min(0.005, 0.003)
  EXPECT_NEAR(solid_gap(s, Eigen::Vector3d(0.003, 0.004, -0.002)), 0.003, 1e-15);
  // 1 mm into the wall at mid-depth: depth |rho| - r, normal towards the axis.
  const Eigen::Vector3d w(0.0066, 0.0088, -0.0025);  // |rho| = 0.011
  EXPECT_EQ(least_penetration_face(s, w), face::round_wall);
  const FacePoint fp = face_point(s, face::round_wall, w);
  EXPECT_NEAR(fp.depth, 0.001, 1e-15);
  EXPECT_NEAR((fp.normal - Eigen::Vector3d(-0.6, -0.8, 0.0)).norm(), 0.0, 1e-15);
  // 0.2 mm below the bottom, on the axis: the hole bottom.
  const Eigen::Vector3d b(0.001, 0.0, -0.0052);
  EXPECT_EQ(least_penetration_face(s, b), face::hole_bottom);
  EXPECT_NEAR(face_point(s, face::hole_bottom, b).depth, 0.0002, 1e-15);
  // Beside the hole, 0.1 mm under the top: the top (not the wall's extended surface).
  EXPECT_EQ(least_penetration_face(s, Eigen::Vector3d(0.05, 0.0, -0.0001)), face::top);
  // The rim: the top face's extent is |rho| - r, the wall's is the height below the top.
  EXPECT_NEAR(face_extent(s, face::top, Eigen::Vector3d(0.012, 0.0, 0.0)), 0.002, 1e-15);
  EXPECT_NEAR(face_extent(s, face::top, Eigen::Vector3d(0.0, -0.01, 0.0)), 0.0, 1e-15);
  EXPECT_NEAR(face_extent(s, face::round_wall, Eigen::Vector3d(0.0, 0.011, -0.003)), 0.003,
              1e-15);
  const Neighbours nb = concave_neighbours(s, face::round_wall);
  ASSERT_EQ(nb.count, 1);
  EXPECT_EQ(nb.face[0], face::hole_bottom);
}

TEST(Solid, RectangularHoleWallsAndCorners) {
  const Solid s = square_hole_box();  // x in [-0.01, 0.01], y in [-0.02, 0.02]
  const Eigen::Vector3d p(0.0105, 0.0, -0.002);  // 0.5 mm into the x-high wall
  EXPECT_EQ(least_penetration_face(s, p), face::wall_x_high);
  EXPECT_NEAR(face_point(s, face::wall_x_high, p).depth, 0.0005, 1e-15);
  EXPECT_EQ(face_point(s, face::wall_x_high, p).normal, -Eigen::Vector3d::UnitX());
  EXPECT_NEAR(face_point(s, face::wall_y_low, Eigen::Vector3d(0.0, -0.0203, -0.002)).depth,
              0.0003, 1e-15);
  EXPECT_EQ(concave_neighbours(s, face::wall_x_high).count, 3);  // bottom and both y walls
  EXPECT_EQ(concave_neighbours(s, face::hole_bottom).count, 4);
  EXPECT_NO_THROW(validate(s));
  Solid bad = s;
  bad.hole_depth = 0.1;  // as deep as the box
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

// --- event-driven runs --------------------------------------------------------------------

struct EventRun {
  std::vector<ContactSolid> solids;
  double mass = 1.0;                                  // kg
  std::function<Eigen::Vector3d(double)> applied;     // N, everything but the contact
  PointContactMode mode;
  Eigen::Vector3d p, pd;
  double t = 0.0;
  std::vector<std::pair<double, std::string>> events;  // time, new mode

  void rhs(double tt, const Eigen::Matrix<double, 6, 1>& y, Eigen::Matrix<double, 6, 1>& dy) const {
    const Eigen::Vector3d pp = y.head<3>(), vv = y.tail<3>();
    dy.head<3>() = vv;
    dy.tail<3>() = (applied(tt) + contact_force(solids, mode, pp, vv)) / mass;
  }
  Eigen::Matrix<double, 6, 1> step(double t0, const Eigen::Matrix<double, 6, 1>& y, double h) const {
    Eigen::Matrix<double, 6, 1> k1, k2, k3, k4;
    rhs(t0, y, k1);
    rhs(t0 + h / 2, y + h / 2 * k1, k2);
    rhs(t0 + h / 2, y + h / 2 * k2, k3);
    rhs(t0 + h, y + h * k3, k4);
    return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  std::vector<double> roots(const Eigen::Matrix<double, 6, 1>& y) const {
    std::vector<double> g(static_cast<std::size_t>(root_count(solids, mode)));
    root_functions(solids, mode, y.head<3>(), y.tail<3>(), g.data());
    return g;
  }
  void start() {
    mode = initial_mode(solids, p, pd, {applied(0.0)});
  }
  // RK4 at step h; a falling root is bisected to 1e-12 s and the mode switched there.
  void run_to(double t_end, double h) {
    Eigen::Matrix<double, 6, 1> y;
    y << p, pd;
    while (t < t_end - 1e-15) {
      const double hh = std::min(h, t_end - t);
      Eigen::Matrix<double, 6, 1> y1 = step(t, y, hh);
      const std::vector<double> g0 = roots(y), g1 = roots(y1);
      bool fell = false;
      for (std::size_t i = 0; i < g0.size(); ++i) fell = fell || (g0[i] > 0.0 && g1[i] <= 0.0);
      if (!fell) {
        y = y1;
        t += hh;
        continue;
      }
      double lo = 0.0, hi = hh;
      while (hi - lo > 1e-12) {
        const double mid = (lo + hi) / 2;
        const std::vector<double> gm = roots(step(t, y, mid));
        bool any = false;
        for (std::size_t i = 0; i < g0.size(); ++i) any = any || (g0[i] > 0.0 && gm[i] <= 0.0);
        (any ? hi : lo) = mid;
      }
      y = step(t, y, hi);
      t += hi;
      const std::vector<double> gh = roots(y);
      std::vector<int> dirs(g0.size(), 0);
      for (std::size_t i = 0; i < g0.size(); ++i) dirs[i] = (g0[i] > 0.0 && gh[i] <= 0.0) ? -1 : 0;
      const PointContactMode next =
          next_mode(solids, mode, y.head<3>(), y.tail<3>(), dirs.data(), {applied(t)});
      if (!(next == mode)) events.emplace_back(t, mode_name(solids, next));
      mode = next;
      for (double v : roots(y)) EXPECT_GE(v, -1e-9) << "a root of the new mode is negative";
    }
    p = y.head<3>();
    pd = y.tail<3>();
  }
};

ContactMaterial table_material(double mu) {
  // Stiff normal spring, critically damped stick spring for 1 kg (zeta = 1).
  return {1e5, 200.0, mu, 0.0, 1e6, 2000.0};
}

TEST(PointContactRun, RampedPushSticksUntilMuFnThenSlipsAgainstTheKineticForce) {
  Solid table;  // z <= 0 is material
  const double mu = 0.3, Fn = 10.0, r = 10.0;  // r: N/s, the tangential push's ramp
  const Eigen::Vector3d dir = Eigen::Vector3d(0.6, 0.8, 0.0);
  EventRun run;
  run.solids = {{table, table_material(mu)}};
  run.applied = [&](double t) { return Eigen::Vector3d(r * t * dir - Fn * Eigen::Vector3d::UnitZ()); };
  run.p = {0.0, 0.0, -Fn / 1e5};  // resting at the depth where k depth = Fn
  run.pd.setZero();
  run.start();
  EXPECT_EQ(run.mode.slide, Slide::stick);
  run.run_to(0.5, 1e-6);  // fixed-step RK4: true Coulomb is stiff at the low breakaway speed
  ASSERT_EQ(run.events.size(), 1u);
  const double t_star = mu * Fn / r;  // 0.3 s: Ft = mu Fn
  EXPECT_NEAR(run.events[0].first, t_star, 1e-6);
  EXPECT_EQ(run.events[0].second, "half_space[0].plane/slip");
  // After breakaway, m s_dd = r t - mu Fn along dir (v(t*) = r / k_t, the stick spring's rate).
  const double t = 0.5, v_star = r / 1e6;
  const double v = r * (t * t - t_star * t_star) / 2 - mu * Fn * (t - t_star) + v_star;
  EXPECT_NEAR(run.pd.dot(dir), v, 1e-5);  // 0.2 m/s
  EXPECT_NEAR((run.pd - run.pd.dot(dir) * dir).norm(), 0.0, 1e-9);  // no sideways drift
  const Eigen::Vector3d f = contact_force(run.solids, run.mode, run.p, run.pd);
  EXPECT_NEAR(f.z(), Fn, 1e-6);
  EXPECT_NEAR(f.head<2>().norm(), mu * Fn, 1e-6);  // the kinetic force mu Fn
  EXPECT_NEAR(f.head<2>().normalized().dot(dir.head<2>()), -1.0, 1e-12);
}

TEST(PointContactRun, SlideComesToRestAtTheClosedFormTimeAndDistanceThenSticks) {
  Solid table;
  const double mu = 0.25, Fn = 10.0;
  EventRun run;
  run.solids = {{table, table_material(mu)}};
  run.applied = [&](double) { return Eigen::Vector3d(-Fn * Eigen::Vector3d::UnitZ()); };
  run.p = {0.0, 0.0, -Fn / 1e5};
  run.pd = {0.3, 0.4, 0.0};  // 0.5 m/s
  run.start();
  EXPECT_EQ(run.mode.slide, Slide::slip);
  run.run_to(0.4, 1e-4);
  ASSERT_GE(run.events.size(), 1u);
  ASSERT_LE(run.events.size(), 2u);  // no chatter
  const double a = mu * Fn / run.mass;   // 2.5 m/s^2
  EXPECT_NEAR(run.events[0].first, 0.5 / a, 1e-6);  // 0.2 s
  EXPECT_EQ(run.events[0].second, "half_space[0].plane/stick");
  EXPECT_NEAR(run.p.head<2>().norm(), 0.5 * 0.5 / (2 * a), 1e-6);  // 0.05 m
  EXPECT_NEAR(run.pd.norm(), 0.0, 1e-6);
}

TEST(PointContactRun, SlidesOffTheRimIntoTheHoleOntoTheBottomAndIntoTheCorner) {
  const double k = 1e6, load = 10.0, v = 0.1;
  EventRun run;
  run.solids = {{round_hole_box(), {k, 2000.0, 0.0, 0.0, 0.0, 0.0}}};  // frictionless, zeta = 1
  run.applied = [&](double) { return Eigen::Vector3d(-load * Eigen::Vector3d::UnitZ()); };
  const double y0 = 0.02, depth0 = load / k;
  run.p = {0.0, y0, -depth0};
  run.pd = {0.0, -v, 0.0};
  run.start();
  EXPECT_EQ(mode_name(run.solids, run.mode), "box_with_hole[0].top/frictionless");
  run.run_to(0.35, 1e-4);
  // free, the bottom, (the damped landing may unload once: separating, then loaded again),
  // the corner, the bottom.
  ASSERT_GE(run.events.size(), 4u);
  ASSERT_LE(run.events.size(), 6u);
  const double t_rim = (y0 - 0.01) / v;  // 0.1 s: the rim at |rho| = r
  EXPECT_NEAR(run.events[0].first, t_rim, 1e-9);
  EXPECT_EQ(run.events[0].second, "free");
  const double fall = 0.005 - depth0;  // from the top's depth to the bottom, at g = load / m
  EXPECT_NEAR(run.events[1].first, t_rim + std::sqrt(2 * fall / load), 1e-8);
  EXPECT_EQ(run.events[1].second, "box_with_hole[0].hole_bottom/frictionless");
  // Along y the speed is unchanged (frictionless, normals along z): the far wall at y = -r.
  const auto& corner = run.events[run.events.size() - 2];
  EXPECT_NEAR(corner.first, (y0 + 0.01) / v, 1e-8);
  EXPECT_EQ(corner.second, "corner:box_with_hole[0].hole_bottom+box_with_hole[0].hole_wall");
  // Nothing pushes into the wall: its spring throws the point back (slower, the wall is
  // damped) and the point leaves the corner, sliding on the bottom.
  EXPECT_EQ(run.events.back().second, "box_with_hole[0].hole_bottom/frictionless");
  EXPECT_GT(run.pd.y(), 0.0);
  EXPECT_LT(run.pd.y(), v);
}

TEST(PointContactRun, PushedIntoARectangularHolesCornerItRestsOnThreeFaces) {
  // A 1 kg point pushed by (1, 1, -1) N into the corner of the bottom and the x-high and
  // y-high walls; each face's spring carries 1 N at rest: depth 1 N / k on each.
  const Solid s = square_hole_box();  // x in [-0.01, 0.01], y in [-0.02, 0.02], bottom z = -0.005
  const double k = 1e4;
  EventRun run;
  run.solids = {{s, {k, 200.0, 0.0, 0.0, 0.0, 0.0}}};  // zeta = 1 for 1 kg, frictionless
  run.applied = [](double) { return Eigen::Vector3d(1.0, 1.0, -1.0); };
  run.p = {0.009, 0.019, -0.004};  // 1 mm from each face: it reaches all three at once
  run.pd.setZero();
  run.start();
  EXPECT_EQ(mode_name(run.solids, run.mode), "free");
  run.run_to(2.0, 1e-4);
  ASSERT_EQ(run.mode.count, 3);
  EXPECT_EQ(contact_code(run.mode) / 100, 1);  // a corner
  const Eigen::Vector3d rest(0.01 + 1.0 / k, 0.02 + 1.0 / k, -0.005 - 1.0 / k);
  EXPECT_NEAR((run.p - rest).norm(), 0.0, 1e-9);
  ASSERT_GE(run.events.size(), 1u);
  EXPECT_NEAR(run.events[0].first, std::sqrt(2 * 0.001), 1e-9);  // 1 mm at 1 m/s^2
  EXPECT_EQ(run.events[0].second.substr(0, 7), "corner:");
  EXPECT_LE(run.events.size(), 8u);  // a few damped rebounds at most
}

TEST(PointContact, SlipForceOpposesTheVelocityAndItsRootFallsAtAStop) {
  Solid table;
  const std::vector<ContactSolid> solids = {{table, {1e5, 0.0, 0.5, 2.0, 1e6, 0.0}}};
  PointContactMode m;
  m.faces[0] = {0, face::plane};
  m.count = 1;
  m.slide = Slide::slip;
  const Eigen::Vector3d p(0.0, 0.0, -1e-4), pd(0.1, 0.2, 0.0);
  m.slip = pd.normalized();
  const Eigen::Vector3d f = contact_force(solids, m, p, pd);
  const Eigen::Vector3d expected = Eigen::Vector3d(0.0, 0.0, 10.0) -
                                   0.5 * 10.0 * pd.normalized() - 2.0 * pd;
  EXPECT_NEAR((f - expected).norm(), 0.0, 1e-12);
  // With s0 along x, a velocity along y: still against vt (true Coulomb in the plane).
  m.slip = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d vt(0.01, 0.3, 0.0);
  const Eigen::Vector3d f2 = contact_force(solids, m, p, vt) + 2.0 * vt;  // less the viscous part
  // (leaning on s0 by v_s = 1 mm/s: s = (vt + v_s s0) / |vt + v_s s0|)
  const Eigen::Vector2d lean = Eigen::Vector2d(0.01 + 1e-3, 0.3).normalized();
  EXPECT_NEAR(f2.head<2>().normalized().dot(lean), -1.0, 1e-12);
  EXPECT_NEAR(f2.head<2>().norm(), 0.5 * 10.0, 1e-9);
  // The slip root (after the normal force's): vt . s0.
  double g[8];
  ASSERT_EQ(root_count(solids, m), 2);
  root_functions(solids, m, p, Eigen::Vector3d(0.0, 0.3, 0.0), g);
  EXPECT_NEAR(g[1], 0.0, 1e-15);
  root_functions(solids, m, p, Eigen::Vector3d(0.3, 0.0, 0.0), g);
  EXPECT_GT(g[1], 0.0);
  root_functions(solids, m, p, Eigen::Vector3d(-0.001, 0.0, 0.0), g);
  EXPECT_LT(g[1], 0.0);  // stopped and reversing
}

TEST(PointContact, TouchdownAtRestSticksOrSlipsByTheAppliedForceTest) {
  Solid table;
  const std::vector<ContactSolid> solids = {{table, {1e5, 0.0, 0.2, 0.0, 1e6, 0.0}}};
  const Eigen::Vector3d p(0.0, 0.0, -1e-4), pd(0.0, 0.0, 0.0);  // fn = 10 N
  const PointContactMode stick = initial_mode(solids, p, pd, {Eigen::Vector3d(0.9, 1.2, -10.0)});
  EXPECT_EQ(stick.slide, Slide::stick);  // |Ft| = 1.5 N < mu fn = 2 N
  const PointContactMode slip = initial_mode(solids, p, pd, {Eigen::Vector3d(3.0, 4.0, -10.0)});
  ASSERT_EQ(slip.slide, Slide::slip);
  EXPECT_NEAR((slip.slip - Eigen::Vector3d(0.6, 0.8, 0.0)).norm(), 0.0, 1e-15);
  // The stick spring carries the applied tangential force at once.
  const Eigen::Vector3d f = contact_force(solids, stick, p, pd);
  EXPECT_NEAR((f.head<2>() - Eigen::Vector2d(-0.9, -1.2)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace hic::model
