// The surface-with-hole contact model: forces written out by hand per mode, root functions
// vanishing exactly at the geometric events, the transition table, the stick-or-slip test,
// and an event-driven run of a pushed point mass (own RK4 + bisection) that must visit
// top -> hole -> far wall -> corner without any root re-triggering after a switch.
#include "model/surface_with_hole.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/error.h"

namespace hic::model {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;

constexpr double kRoundOff = 1e-12;  // a handful of operations on O(1..100) N values
// Forces from a penetration p1 - plane: the subtraction loses eps |p| ~ 1e-16 m, times k.
constexpr double kForceTol = 1e-9;  // N

SurfaceParameters params() {
  SurfaceParameters s;
  s.surface_x1 = 0.5;
  s.hole_x2_low = 0.10;
  s.hole_x2_high = 0.12;
  s.depth = 0.03;
  s.stiffness = 1e5;
  s.damping = 200.0;
  s.mu = 0.3;
  s.viscous = 5.0;
  s.stick_stiffness = 2e4;
  s.stick_damping = 50.0;
  return s;
}

const SurfaceParameters kS = params();

std::vector<double> roots(const ContactMode& m, const Vector2d& p, const Vector2d& pd) {
  std::vector<double> g(static_cast<std::size_t>(root_count(m)));
  root_functions(kS, m, p, pd, g.data());
  return g;
}

int index_of(const ContactMode& m, RootKind k) {
  const RootSet set = root_kinds(m);
  for (int i = 0; i < set.count; ++i)
    if (set.kind[static_cast<std::size_t>(i)] == k) return i;
  return -1;
}

double root(const ContactMode& m, RootKind k, const Vector2d& p, const Vector2d& pd) {
  const int i = index_of(m, k);
  EXPECT_GE(i, 0) << to_string(k) << " not a root of " << to_string(m.face);
  return i < 0 ? NAN : roots(m, p, pd)[static_cast<std::size_t>(i)];
}

// next_mode with root k flagged falling (or rising).
ContactMode after(const ContactMode& m, RootKind k, const Vector2d& p, const Vector2d& pd,
                  const TipLoad& load = {}, int direction = -1) {
  std::vector<int> dirs(static_cast<std::size_t>(root_count(m)), 0);
  dirs[static_cast<std::size_t>(index_of(m, k))] = direction;
  return next_mode(kS, m, p, pd, dirs.data(), load);
}

const ContactMode kFreeAbove{Face::free_above, Friction::none, 0.0};
const ContactMode kFreeHole{Face::free_in_hole, Friction::none, 0.0};

TEST(SurfaceWithHole, ForcesPerModeWrittenOut) {
  const double k = kS.stiffness, c = kS.damping, mu = kS.mu, b = kS.viscous;
  const Vector2d pd{0.01, 0.02};
  EXPECT_EQ(contact_force(kS, kFreeAbove, {0.4, 0.05}, pd), Vector2d::Zero());
  EXPECT_EQ(contact_force(kS, kFreeHole, {0.51, 0.11}, pd), Vector2d::Zero());
  // top, slipping +x2: normal -x1, friction opposes +x2
  const double fn_top = k * 1e-4 + c * 0.01;
  Vector2d f = contact_force(kS, {Face::top, Friction::slip_positive, 0}, {0.5001, 0.05}, pd);
  EXPECT_NEAR(f(0), -fn_top, kForceTol);
  EXPECT_NEAR(f(1), -mu * fn_top - b * 0.02, kForceTol);
  f = contact_force(kS, {Face::top, Friction::slip_negative, 0}, {0.5001, 0.05}, -pd);
  EXPECT_NEAR(f(0), -(k * 1e-4 - c * 0.01), kForceTol);
  EXPECT_NEAR(f(1), mu * (k * 1e-4 - c * 0.01) + b * 0.02, kForceTol);
  // bottom, sticking with the spring displaced 1e-5 m: within the cone
  const double fn_bot = k * 2e-4 + c * 0.01;
  f = contact_force(kS, {Face::bottom, Friction::stick, 0.11}, {0.5302, 0.11001}, pd);
  EXPECT_NEAR(f(0), -fn_bot, kForceTol);
  EXPECT_NEAR(f(1), -kS.stick_stiffness * 1e-5 - kS.stick_damping * 0.02, kForceTol);
  // near wall (material at x2 < low): pushes +x2, friction along x1
  const double fn_near = k * 3e-4 - c * 0.02;
  f = contact_force(kS, {Face::near_wall, Friction::slip_positive, 0}, {0.51, 0.0997}, pd);
  EXPECT_NEAR(f(1), fn_near, kForceTol);
  EXPECT_NEAR(f(0), -mu * fn_near - b * 0.01, kForceTol);
  // far wall: pushes -x2
  const double fn_far = k * 3e-4 + c * 0.02;
  f = contact_force(kS, {Face::far_wall, Friction::slip_negative, 0}, {0.51, 0.1203}, -pd);
  EXPECT_NEAR(f(1), -(k * 3e-4 - c * 0.02), kForceTol);
  f = contact_force(kS, {Face::far_wall, Friction::slip_positive, 0}, {0.51, 0.1203}, pd);
  EXPECT_NEAR(f(1), -fn_far, kForceTol);
  EXPECT_NEAR(f(0), -mu * fn_far - b * 0.01, kForceTol);
  // far corner: both normals, no friction
  f = contact_force(kS, {Face::bottom_far_corner, Friction::none, 0}, {0.5301, 0.1202}, pd);
  EXPECT_NEAR(f(0), -(k * 1e-4 + c * 0.01), kForceTol);
  EXPECT_NEAR(f(1), -(k * 2e-4 + c * 0.02), kForceTol);
  // separating: no force
  EXPECT_EQ(contact_force(kS, {Face::top, Friction::separating, 0}, {0.5001, 0.05}, {-1, 0}),
            Vector2d::Zero());
}

TEST(SurfaceWithHole, StickForceIsClampedToTheFrictionCone) {
  const Vector2d p{0.5001, 0.05}, pd = Vector2d::Zero();
  const double fn = kS.stiffness * 1e-4;
  const Vector2d f = contact_force(kS, {Face::top, Friction::stick, 0.04}, p, pd);
  EXPECT_NEAR(f(1), -kS.mu * fn, kRoundOff);  // spring asks for 200 N, the cone allows 3 N
}

TEST(SurfaceWithHole, ForceNeverPulls) {
  std::mt19937 rng(7u);
  std::uniform_real_distribution<> u(-1.0, 1.0);
  const Face faces[] = {Face::top,
                        Face::bottom,
                        Face::near_wall,
                        Face::far_wall,
                        Face::bottom_near_corner,
                        Face::bottom_far_corner};
  const Friction frictions[] = {Friction::slip_positive, Friction::slip_negative, Friction::stick};
  for (int i = 0; i < 2000; ++i) {
    const Vector2d p{0.5 + 0.031 * (u(rng) + 1) / 2, 0.09 + 0.04 * (u(rng) + 1) / 2};
    const Vector2d pd{2.0 * u(rng), 2.0 * u(rng)};
    for (Face face : faces) {
      const ContactMode m{face, is_corner(face) ? Friction::none : frictions[i % 3], 0.1};
      const Vector2d f = contact_force(kS, m, p, pd);
      if (face == Face::top || face == Face::bottom) {
        EXPECT_LE(f(0), 0.0);
      }
      if (face == Face::near_wall || face == Face::bottom_near_corner) {
        EXPECT_GE(f(1), 0.0);
      }
      if (face == Face::far_wall || face == Face::bottom_far_corner) {
        EXPECT_LE(f(1), 0.0);
      }
      if (is_corner(face)) {
        EXPECT_LE(f(0), 0.0);
      }
      if (m.friction == Friction::stick) {
        const bool wall = face == Face::near_wall || face == Face::far_wall;
        const double fn = wall ? std::abs(f(1)) : std::abs(f(0));
        const double ft = wall ? f(0) : f(1);
        EXPECT_LE(std::abs(ft), kS.mu * fn + kRoundOff);
      }
    }
  }
}

TEST(SurfaceWithHole, RootFunctionsVanishAtTheGeometricEvents) {
  const Vector2d pd{0.03, 0.04};
  const double s = kS.surface_x1, lo = kS.hole_x2_low, hi = kS.hole_x2_high;
  const double bot = s + kS.depth;
  // gap to the surface plane
  EXPECT_EQ(root(kFreeAbove, RootKind::surface_plane, {s, 0.05}, pd), 0.0);
  EXPECT_GT(root(kFreeAbove, RootKind::surface_plane, {s - 1e-9, 0.05}, pd), 0.0);
  EXPECT_LT(root(kFreeAbove, RootKind::surface_plane, {s + 1e-9, 0.05}, pd), 0.0);
  // the four gaps inside the hole
  EXPECT_EQ(root(kFreeHole, RootKind::opening, {s, 0.11}, pd), 0.0);
  EXPECT_EQ(root(kFreeHole, RootKind::bottom_plane, {bot, 0.11}, pd), 0.0);
  EXPECT_EQ(root(kFreeHole, RootKind::near_wall_plane, {0.51, lo}, pd), 0.0);
  EXPECT_EQ(root(kFreeHole, RootKind::far_wall_plane, {0.51, hi}, pd), 0.0);
  for (double g : roots(kFreeHole, {0.51, 0.11}, pd)) EXPECT_GT(g, 0.0);
  // the hole edges under a tip on top
  const ContactMode top{Face::top, Friction::slip_positive, 0};
  EXPECT_EQ(root(top, RootKind::hole_span, {0.5001, lo}, pd), 0.0);
  EXPECT_EQ(root(top, RootKind::hole_span, {0.5001, hi}, pd), 0.0);
  EXPECT_GT(root(top, RootKind::hole_span, {0.5001, lo - 1e-9}, pd), 0.0);
  EXPECT_LT(root(top, RootKind::hole_span, {0.5001, 0.11}, pd), 0.0);
  EXPECT_GT(root(top, RootKind::hole_span, {0.5001, hi + 1e-9}, pd), 0.0);
  // normal force k delta + c delta_dot = 0 at delta = 1e-4 when delta_dot = -k/c 1e-4
  const Vector2d unloading{-kS.stiffness / kS.damping * 1e-4, 0.04};
  EXPECT_NEAR(root(top, RootKind::normal_force, {s + 1e-4, 0.05}, unloading), 0.0, kForceTol);
  const ContactMode sep{Face::top, Friction::separating, 0};
  EXPECT_NEAR(root(sep, RootKind::reload, {s + 1e-4, 0.05}, unloading), 0.0, kForceTol);
  EXPECT_EQ(root(sep, RootKind::penetration, {s, 0.05}, unloading), 0.0);
  // slip velocity
  EXPECT_EQ(root(top, RootKind::slip_velocity, {s + 1e-4, 0.05}, {0.0, 0.0}), 0.0);
  EXPECT_GT(root(top, RootKind::slip_velocity, {s + 1e-4, 0.05}, {0.0, 1e-6}), 0.0);
  const ContactMode top_neg{Face::top, Friction::slip_negative, 0};
  EXPECT_GT(root(top_neg, RootKind::slip_velocity, {s + 1e-4, 0.05}, {0.0, -1e-6}), 0.0);
  // stick limit: spring force equals mu fn at displacement mu k delta / k_st
  const double delta = 1e-4, reach = kS.mu * kS.stiffness * delta / kS.stick_stiffness;
  const ContactMode stick{Face::top, Friction::stick, 0.05};
  EXPECT_NEAR(root(stick, RootKind::stick_limit_positive, {s + delta, 0.05 + reach}, {0, 0}), 0.0,
              kRoundOff);
  EXPECT_NEAR(root(stick, RootKind::stick_limit_negative, {s + delta, 0.05 - reach}, {0, 0}), 0.0,
              kRoundOff);
  EXPECT_GT(root(stick, RootKind::stick_limit_negative, {s + delta, 0.05 + reach}, {0, 0}), 0.0);
  // corners
  const ContactMode corner{Face::bottom_near_corner, Friction::none, 0};
  EXPECT_EQ(root(corner, RootKind::bottom_penetration, {bot, lo - 1e-4}, pd), 0.0);
  EXPECT_EQ(root(corner, RootKind::wall_penetration, {bot + 1e-4, lo}, pd), 0.0);
}

TEST(SurfaceWithHole, RootCountsFitTheMaximum) {
  const Face faces[] = {Face::free_above,
                        Face::free_in_hole,
                        Face::top,
                        Face::bottom,
                        Face::near_wall,
                        Face::far_wall,
                        Face::bottom_near_corner,
                        Face::bottom_far_corner};
  const Friction frictions[] = {Friction::none, Friction::separating, Friction::slip_positive,
                                Friction::slip_negative, Friction::stick};
  for (Face f : faces)
    for (Friction fr : frictions) {
      const ContactMode m{f, fr, 0};
      EXPECT_GE(root_count(m), 1);
      EXPECT_LE(root_count(m), kMaxRootCount);
    }
  EXPECT_EQ(root_count({Face::bottom, Friction::stick, 0}), 5);
}

TEST(SurfaceWithHole, ApproachBesideTheHoleTouchesTheTop) {
  const Vector2d p{0.5 + 1e-9, 0.05};
  EXPECT_EQ(after(kFreeAbove, RootKind::surface_plane, p, {0.1, 0.02}).face, Face::top);
  EXPECT_EQ(after(kFreeAbove, RootKind::surface_plane, p, {0.1, 0.02}).friction,
            Friction::slip_positive);
  EXPECT_EQ(after(kFreeAbove, RootKind::surface_plane, p, {0.1, -0.02}).friction,
            Friction::slip_negative);
  // over the hole the plane is only the opening
  EXPECT_EQ(after(kFreeAbove, RootKind::surface_plane, {0.5 + 1e-9, 0.11}, {0.1, 0}), kFreeHole);
  // a rising crossing changes nothing
  EXPECT_EQ(after(kFreeAbove, RootKind::surface_plane, p, {0.1, 0}, {}, +1), kFreeAbove);
}

TEST(SurfaceWithHole, ZeroTangentialVelocityAtTouchdownUsesTheLoad) {
  // Touching down with v_t = 0 and no tangential load: stick, anchor at the tip.
  const Vector2d p{0.5 + 1e-9, 0.05}, pd{0.1, 0.0};
  const ContactMode m = after(kFreeAbove, RootKind::surface_plane, p, pd);
  EXPECT_EQ(m.friction, Friction::stick);
  EXPECT_NEAR(m.anchor, 0.05, kRoundOff);
}

TEST(SurfaceWithHole, SlidingOverTheEdgeFallsIntoTheHole) {
  const ContactMode top{Face::top, Friction::slip_positive, 0};
  const Vector2d p{0.5 + 2e-5, kS.hole_x2_low + 1e-12}, pd{0.0, 0.05};
  const ContactMode m = after(top, RootKind::hole_span, p, pd);
  EXPECT_EQ(m, kFreeHole);
  for (double g : roots(m, p, pd)) EXPECT_GT(g, 0.0);  // no immediate re-trigger
}

TEST(SurfaceWithHole, HoleFacesAndCorners) {
  const Vector2d pd{0.05, 0.2};
  const ContactMode far = after(kFreeHole, RootKind::far_wall_plane, {0.51, 0.12 + 1e-12}, pd);
  EXPECT_EQ(far.face, Face::far_wall);
  EXPECT_EQ(far.friction, Friction::slip_positive);  // sliding down the wall (+x1)
  const ContactMode near =
      after(kFreeHole, RootKind::near_wall_plane, {0.51, 0.10 - 1e-12}, {0.05, -0.2});
  EXPECT_EQ(near.face, Face::near_wall);
  const ContactMode bottom =
      after(kFreeHole, RootKind::bottom_plane, {0.53 + 1e-12, 0.11}, {0.2, -0.01});
  EXPECT_EQ(bottom.face, Face::bottom);
  EXPECT_EQ(bottom.friction, Friction::slip_negative);
  EXPECT_EQ(after(kFreeHole, RootKind::opening, {0.5 - 1e-12, 0.11}, {-0.1, 0}), kFreeAbove);
  // far wall sliding down to the bottom: corner; corner leaving the bottom: wall again
  const Vector2d pc{0.53 + 1e-12, 0.1201};
  const ContactMode corner = after(far, RootKind::bottom_plane, pc, {0.05, 0.0});
  EXPECT_EQ(corner.face, Face::bottom_far_corner);
  EXPECT_EQ(after(corner, RootKind::bottom_penetration, {0.53 - 1e-12, 0.1201}, {-0.05, 0.01}).face,
            Face::far_wall);
  EXPECT_EQ(after(corner, RootKind::wall_penetration, {0.5301, 0.12 - 1e-12}, {0.0, -0.05}).face,
            Face::bottom);
  // bottom sliding into the near wall
  EXPECT_EQ(after(bottom, RootKind::near_wall_plane, {0.5301, 0.1 - 1e-12}, {0, -0.1}).face,
            Face::bottom_near_corner);
  // wall sliding out through the opening
  EXPECT_EQ(after(far, RootKind::opening, {0.5 - 1e-12, 0.1201}, {-0.1, 0}), kFreeAbove);
}

TEST(SurfaceWithHole, UnloadSeparateReload) {
  const ContactMode top{Face::top, Friction::slip_positive, 0};
  const Vector2d p{0.5001, 0.05}, leaving{-60.0, 0.01};  // k delta + c delta_dot < 0
  const ContactMode sep = after(top, RootKind::normal_force, p, leaving);
  EXPECT_EQ(sep.face, Face::top);
  EXPECT_EQ(sep.friction, Friction::separating);
  for (double g : roots(sep, p, leaving)) EXPECT_GT(g, 0.0);
  EXPECT_EQ(after(sep, RootKind::penetration, {0.5 - 1e-12, 0.05}, leaving), kFreeAbove);
  const ContactMode back = after(sep, RootKind::reload, p, {-0.01, 0.01});  // 10 N - 2 N > 0
  EXPECT_EQ(back.friction, Friction::slip_positive);
  const ContactMode wall_sep{Face::near_wall, Friction::separating, 0};
  EXPECT_EQ(after(wall_sep, RootKind::penetration, {0.51, 0.1 + 1e-12}, {0, 0.1}), kFreeHole);
}

TEST(SurfaceWithHole, StickOrSlipWhenSlidingStops) {
  const ContactMode slip{Face::top, Friction::slip_positive, 0};
  const Vector2d p{0.5 + 1e-4, 0.05}, pd{0.0, -1e-9};
  const double fn = kS.stiffness * 1e-4;  // 10 N, cone 3 N
  TipLoad load;
  load.force = {5.0, 2.0};  // 2 N along +x2 < 3 N
  const ContactMode stick = after(slip, RootKind::slip_velocity, p, pd, load);
  ASSERT_EQ(stick.friction, Friction::stick);
  // the stick spring balances the load at once: friction = -2 N, limits strictly positive
  const Vector2d f = contact_force(kS, stick, p, Vector2d::Zero());
  EXPECT_NEAR(f(1), -2.0, 1e-9);
  EXPECT_NEAR(f(0), -fn, kForceTol);
  for (double g : roots(stick, p, Vector2d::Zero())) EXPECT_GT(g, 0.0);
  load.force = {5.0, 4.0};
  EXPECT_EQ(after(slip, RootKind::slip_velocity, p, pd, load).friction, Friction::slip_positive);
  load.force = {5.0, -4.0};
  EXPECT_EQ(after(slip, RootKind::slip_velocity, p, pd, load).friction, Friction::slip_negative);
  // Coupled inertia: the normal force alone drives the tip along x2 through W12; the
  // friction needed, -(t W f)/(t W t) = 0.5 fn, exceeds mu fn = 0.3 fn: slip along -x2.
  TipLoad coupled;
  coupled.inverse_inertia << 1.0, 0.5, 0.5, 1.0;
  EXPECT_EQ(after(slip, RootKind::slip_velocity, p, pd, coupled).friction, Friction::slip_negative);
  // stick breaking away
  EXPECT_EQ(after(stick, RootKind::stick_limit_positive, p, pd).friction, Friction::slip_positive);
  EXPECT_EQ(after(stick, RootKind::stick_limit_negative, p, pd).friction, Friction::slip_negative);
}

TEST(SurfaceWithHole, InitialModeClassifiesThePosition) {
  EXPECT_EQ(initial_mode(kS, {0.4, 0.05}, {0, 0}), kFreeAbove);
  EXPECT_EQ(initial_mode(kS, {0.52, 0.11}, {0, 0}), kFreeHole);
  EXPECT_EQ(initial_mode(kS, {0.5001, 0.05}, {0, 0}).face, Face::top);
  EXPECT_EQ(initial_mode(kS, {0.52, 0.1001 - 0.0002}, {0, 0}).face, Face::near_wall);
  EXPECT_EQ(initial_mode(kS, {0.5301, 0.11}, {0, 0}).face, Face::bottom);
  EXPECT_EQ(initial_mode(kS, {0.5301, 0.12005}, {0, 0}).face, Face::bottom_far_corner);
}

TEST(SurfaceWithHole, ValidateNamesTheField) {
  EXPECT_NO_THROW(validate(kS));
  SurfaceParameters bad = kS;
  bad.hole_x2_high = bad.hole_x2_low;
  try {
    validate(bad);
    FAIL() << "empty hole accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hole_x2_high"), std::string::npos) << e.what();
  }
  bad = kS;
  bad.stiffness = 0.0;
  EXPECT_THROW(validate(bad), InputError);
  bad = kS;
  bad.mu = -0.1;
  EXPECT_THROW(validate(bad), InputError);
}

// ---- an event-driven run: point mass m under a constant push, own RK4 and bisection ----

struct TipState {
  ContactMode mode;
  Vector2d p, v;
};

constexpr double kMass = 0.1;    // kg
const Vector2d kPush{2.0, 1.5};  // N: into the surface, and along +x2 above mu * 2 N

void rk4(const ContactMode& m, Vector2d& p, Vector2d& v, double h) {
  auto acc = [&m](const Vector2d& pp, const Vector2d& vv) {
    return Vector2d((kPush + contact_force(kS, m, pp, vv)) / kMass);
  };
  const Vector2d k1p = v, k1v = acc(p, v);
  const Vector2d k2p = v + 0.5 * h * k1v, k2v = acc(p + 0.5 * h * k1p, v + 0.5 * h * k1v);
  const Vector2d k3p = v + 0.5 * h * k2v, k3v = acc(p + 0.5 * h * k2p, v + 0.5 * h * k2v);
  const Vector2d k4p = v + h * k3v, k4v = acc(p + h * k3p, v + h * k3v);
  p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
  v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
}

bool any_fell(const std::vector<double>& before, const std::vector<double>& now) {
  for (std::size_t i = 0; i < now.size(); ++i)
    if (before[i] > 0.0 && now[i] <= 0.0) return true;
  return false;
}

TEST(SurfaceWithHole, PushedMassFindsTheHoleWithoutRetriggering) {
  constexpr double dt = 1e-5, t_end = 1.0, t_resolution = 1e-13;  // s
  TipState r{kFreeAbove, {0.49, 0.05}, {0.1, 0.0}};
  std::vector<Face> faces{r.mode.face};
  int switches = 0;
  for (double t = 0.0; t < t_end;) {
    const std::vector<double> g0 = roots(r.mode, r.p, r.v);
    Vector2d p = r.p, v = r.v;
    rk4(r.mode, p, v, dt);
    if (!any_fell(g0, roots(r.mode, p, v))) {
      r.p = p, r.v = v, t += dt;
      continue;
    }
    // bisect the step for the first falling crossing; keep the far side
    double lo = 0.0, hi = dt;
    while (hi - lo > t_resolution) {
      const double mid = 0.5 * (lo + hi);
      Vector2d pm = r.p, vm = r.v;
      rk4(r.mode, pm, vm, mid);
      (any_fell(g0, roots(r.mode, pm, vm)) ? hi : lo) = mid;
    }
    rk4(r.mode, r.p, r.v, hi);
    t += hi;
    const std::vector<double> g1 = roots(r.mode, r.p, r.v);
    std::vector<int> dirs(g1.size(), 0);
    for (std::size_t i = 0; i < g1.size(); ++i)
      if (g0[i] > 0.0 && g1[i] <= 0.0) dirs[i] = -1;
    const ContactMode next = next_mode(kS, r.mode, r.p, r.v, dirs.data(), TipLoad{kPush, {}});
    ASSERT_FALSE(next == r.mode) << "a falling root left " << to_string(r.mode.face)
                                 << " unchanged at t = " << t;
    r.mode = next;
    // the new mode's functions must not be on the wrong side: nothing re-triggers
    for (double g : roots(r.mode, r.p, r.v))
      EXPECT_GE(g, 0.0) << "after switching to " << to_string(r.mode.face) << "/"
                        << to_string(r.mode.friction) << " at t = " << t;
    if (faces.back() != r.mode.face) faces.push_back(r.mode.face);
    ASSERT_LT(++switches, 100) << "chattering";
  }
  // top -> over the edge -> the far wall (the Kelvin-Voigt wall may bounce the mass back into
  // the hole and catch it again) -> down the wall into the far corner
  ASSERT_GE(faces.size(), 5u);
  EXPECT_EQ(faces[0], Face::free_above);
  EXPECT_EQ(faces[1], Face::top);
  EXPECT_EQ(faces[2], Face::free_in_hole);
  EXPECT_EQ(faces[3], Face::far_wall);
  for (std::size_t i = 4; i + 1 < faces.size(); ++i)
    EXPECT_TRUE(faces[i] == Face::free_in_hole || faces[i] == Face::far_wall) << i;
  EXPECT_EQ(faces.back(), Face::bottom_far_corner);
  // settled in the corner under the push: each spring carries its component of the push
  EXPECT_NEAR(r.p(0) - (kS.surface_x1 + kS.depth), kPush(0) / kS.stiffness, 1e-8);
  EXPECT_NEAR(r.p(1) - kS.hole_x2_high, kPush(1) / kS.stiffness, 1e-8);
}

}  // namespace
}  // namespace hic::model
