#pragma once
// A test-only plant added through the extension points (docs/engine.md, "Adding a plant"): a
// point mass m on a massless rod of length L, hinged at the origin, angle q from the downward
// vertical, pressing tangentially against a spring-damper wall. Its one task axis is the arc
// length x = L q of the mass; the wall pushes back with F = k (x - x_w) + c v (bilateral, so
// the force is smooth), which the wrist sensor reads as the force the manipulator exerts.
//   m L^2 qdd = u - m g L sin q - L F                  (the plant)
//   u = m L a + m g L sin q + L F                      (its inner loop, eq. 3 in one DOF)
// so that xdd = a with the exact model, up to the change of sin q within a sample.
// Registered as {"type": "extension", "kind": "pendulum", "mass", "length", "gravity",
// "wall": {"position", "stiffness", "damping"}}.
namespace hic::testing {

struct PendulumSpec {
  double mass = 1.0;      // kg
  double length = 1.0;    // m
  double gravity = 9.81;  // m/s^2
  double wall_position = 0.0;   // m of arc length
  double wall_stiffness = 0.0;  // N/m
  double wall_damping = 0.0;    // N s/m
};

// Registers the kind "pendulum" once per process (idempotent).
void register_pendulum();

}  // namespace hic::testing
