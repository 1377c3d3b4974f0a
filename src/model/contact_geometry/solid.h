#pragma once
// Solid primitives for the 3-D point contact of the serial chain's tool (docs/contact-3d.md):
// a half-space, an axis-aligned box, and an axis-aligned box with a blind rectangular or round
// hole opening in its top face (+z), the peg task in 3-D. Pure geometry: which faces a solid
// has, the penetration depth and outward normal of the tool point against each face, the face's
// extent (up to its convex edges), its concave neighbours and the gap to the solid.
// Every "positive while" function below falls through 0 at the geometric event it names.
#include <array>

#include <Eigen/Core>

namespace hic::model {

enum class SolidKind { half_space, box, box_with_hole };
enum class HoleShape { rectangular, round };

struct Solid {
  SolidKind kind = SolidKind::half_space;
  Eigen::Vector3d point{0.0, 0.0, 0.0};   // m, half-space: a point of its plane
  Eigen::Vector3d normal{0.0, 0.0, 1.0};  // unit, half-space: out of the material
  Eigen::Vector3d min{0.0, 0.0, 0.0};     // m, boxes: the lower corner
  Eigen::Vector3d max{0.0, 0.0, 0.0};     // m, boxes: the upper corner (top face z = max.z)
  HoleShape hole_shape = HoleShape::round;
  Eigen::Vector2d hole_center{0.0, 0.0};  // m, (x, y) of the hole's axis
  Eigen::Vector2d hole_half{0.0, 0.0};    // m, rectangular hole: half widths along x and y
  double hole_radius = 0.0;               // m, round hole
  double hole_depth = 0.0;                // m, from the top face; < box height (blind)
  double hole_bottom() const { return max.z() - hole_depth; }
};

// Face numbering. Box faces (also of the box with a hole), then the hole's.
namespace face {
constexpr int plane = 0;  // the half-space's only face
constexpr int x_max = 0, x_min = 1, y_max = 2, y_min = 3, top = 4, bottom = 5;
constexpr int hole_bottom = 6;
constexpr int round_wall = 7;                                    // material at r > radius
constexpr int wall_x_low = 7, wall_x_high = 8, wall_y_low = 9, wall_y_high = 10;  // rectangular
}  // namespace face

// A box with a round hole (the hole's wall is face::round_wall, its mouth a circle).
bool round_hole(const Solid& s);

int face_count(const Solid& s);
const char* face_name(const Solid& s, int f);

// Penetration of point p into face f: depth > 0 inside, with the face's normal out of the
// material (for the round wall, towards the hole's axis).
struct FacePoint {
  double depth = 0.0;  // m
  Eigen::Vector3d normal{0.0, 0.0, 1.0};
};
FacePoint face_point(const Solid& s, int f, const Eigen::Vector3d& p);

// Positive while p's projection stays on face f, up to its convex edges (the box's edges, the
// hole's rim); +infinity for a face without convex edges (the plane, the hole bottom).
double face_extent(const Solid& s, int f, const Eigen::Vector3d& p);

// The faces meeting f at a concave edge (the hole bottom and its walls, adjacent rectangular
// walls): the tool point enters one of them from f without leaving the solid.
struct Neighbours {
  std::array<int, 4> face{};
  int count = 0;
};
Neighbours concave_neighbours(const Solid& s, int f);

// Positive while p is outside the material (free space, the hole included).
double solid_gap(const Solid& s, const Eigen::Vector3d& p);

// The face of least penetration for p inside the material (on entry, the face crossed);
// -1 when p is outside.
int least_penetration_face(const Solid& s, const Eigen::Vector3d& p);

// Throws std::invalid_argument naming the field when the solid is not well formed.
void validate(const Solid& s);

}  // namespace hic::model
