#pragma once
// The tool point against a set of solids (docs/contact-3d.md): contact modes, forces, root
// functions and transitions, the 3-D counterpart of the planar surface with a hole
// (model/surface_with_hole.h). Pure functions: no integrator, no allocation.
//
// Normal push of one face (Kelvin-Voigt, as the planar surface and the table):
//   fn = max(0, k depth + c d(depth)/dt), along the face's outward normal n;
// Coulomb friction along the face, mu fn, with a stick spring; viscous b while slipping:
//   slip:  ft = -mu fn s - b vt,  s = (vt + v_s s0) / |vt + v_s s0|, v_s = 1 mm/s, s0 the
//          direction at slip onset (s = s0 once vt . s0 <= 0)
//   stick: ft = clamp_|.|<=mu fn ( P_t (-k_t (p - anchor) - c_t vt) )
// vt = P_t pd, P_t = I - n n^T. Two or more faces at once (a concave corner): each face's
// normal push, no friction, as the planar surface's corners.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/contact_geometry/solid.h"

namespace hic::model {

// v_s: below about this tangential speed the slip direction leans on s0 (contact_force), and a
// point slower than it at a slip root has stopped (the stick-or-slip test decides); faster,
// its path turned more than 90 degrees from s0 and it slips on along vt. The rigid peg's
// regularised friction uses the same speed (peg_contact.h).
constexpr double kSlipLeanSpeed = 1e-3;  // m/s

struct ContactMaterial {
  double stiffness = 0.0;        // N/m, normal spring k (> 0)
  double damping = 0.0;          // N s/m, normal damper c
  double mu = 0.0;               // 1, Coulomb coefficient (static = kinetic)
  double viscous = 0.0;          // N s/m, b while slipping
  double stick_stiffness = 0.0;  // N/m, k_t while sticking (> 0 when mu > 0)
  double stick_damping = 0.0;    // N s/m, c_t
};

struct ContactSolid {
  Solid solid;
  ContactMaterial material;
};

enum class Slide {
  none,          // free, or a corner (several faces, frictionless)
  separating,    // one face, the point inside it but k depth + c rate <= 0: no force
  frictionless,  // one face, mu = 0: viscous only
  slip,          // kinetic friction against the slip direction
  stick,         // tangential spring to `anchor`
};

struct FaceContact {
  int solid = -1;
  int face = -1;
};

constexpr int kMaxFaces = 3;  // a rectangular hole's bottom corner: the bottom and two walls

struct PointContactMode {
  std::array<FaceContact, kMaxFaces> faces{};
  int count = 0;             // faces in contact; 0 free
  Slide slide = Slide::none;  // friction state while count == 1
  Eigen::Vector3d anchor{0.0, 0.0, 0.0};  // m, stick: the stick spring's rest point
  Eigen::Vector3d slip{0.0, 0.0, 0.0};    // unit, slip: s0, the direction at slip onset
};

bool operator==(const PointContactMode& a, const PointContactMode& b);

// What else acts on the point: all forces but this contact, N. The tool's inverse inertia is
// isotropic (I / m_t), so only the force's direction matters for the stick-or-slip test.
struct PointLoad {
  Eigen::Vector3d force{0.0, 0.0, 0.0};
};

// The force the solids exert on the point, N.
Eigen::Vector3d contact_force(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                              const Eigen::Vector3d& p, const Eigen::Vector3d& pd);

// Root functions of mode m, every one positive while m holds; a falling crossing ends it.
enum class PointRootKind {
  enter_solid,      // a solid not in contact: its gap
  leave_extent,     // a face in contact: its extent (convex edges)
  enter_neighbour,  // a concave neighbour of a face in contact: minus its depth
  corner_depth,     // several faces: a face's depth
  normal_force,     // one loaded face: k depth + c rate
  slip_velocity,    // slip: vt . s0 (a stop, or a turn by more than 90 degrees)
  stick_limit,      // stick: mu fn - |ft| (ft unclamped)
  penetration,      // separating: depth
  reload,           // separating: -(k depth + c rate)
};
struct PointRootSlot {
  PointRootKind kind;
  int solid;
  int face;
};
constexpr int kMaxPointRoots = 32;
struct PointRootSlots {
  std::array<PointRootSlot, kMaxPointRoots> slot{};
  int count = 0;
};
PointRootSlots root_slots(const std::vector<ContactSolid>& solids, const PointContactMode& m);
int root_count(const std::vector<ContactSolid>& solids, const PointContactMode& m);
void root_functions(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                    const Eigen::Vector3d& p, const Eigen::Vector3d& pd, double* g);

// The mode after the roots with directions[i] < 0 fell (geometric changes first, then the
// normal force, then friction).
PointContactMode next_mode(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                           const Eigen::Vector3d& p, const Eigen::Vector3d& pd,
                           const int* directions, const PointLoad& load);

// The mode of a point at rest or moving at p, pd (the face of least penetration when inside).
PointContactMode initial_mode(const std::vector<ContactSolid>& solids, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& pd, const PointLoad& load);

// Raw normal push k depth + c d(depth)/dt of face f of solid s, N (negative: pulling).
double raw_normal_force(const ContactSolid& s, int f, const Eigen::Vector3d& p,
                        const Eigen::Vector3d& pd);

// "free", or e.g. "box_with_hole[0].hole_wall/stick", "corner:hole_bottom+hole_wall".
std::string mode_name(const std::vector<ContactSolid>& solids, const PointContactMode& m);

// 0 free; else 1 + the first face's number + 20 x its solid's index, plus 100 in a corner.
int contact_code(const PointContactMode& m);

}  // namespace hic::model
