#include "model/contact_geometry/point_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hic::model {

namespace {

Eigen::Vector3d tangential(const Eigen::Vector3d& n, const Eigen::Vector3d& v) {
  return v - n.dot(v) * n;
}

const ContactSolid& solid_of(const std::vector<ContactSolid>& solids, const FaceContact& c) {
  return solids[static_cast<std::size_t>(c.solid)];
}

bool touches(const PointContactMode& m, int solid) {
  for (int i = 0; i < m.count; ++i) {
    if (m.faces[static_cast<std::size_t>(i)].solid == solid) return true;
  }
  return false;
}

bool has_face(const PointContactMode& m, int solid, int f) {
  for (int i = 0; i < m.count; ++i) {
    const FaceContact& c = m.faces[static_cast<std::size_t>(i)];
    if (c.solid == solid && c.face == f) return true;
  }
  return false;
}

// Stick spring force along the face, unclamped: P_t (-k_t (p - anchor) - c_t vt).
Eigen::Vector3d stick_force(const ContactMaterial& mat, const Eigen::Vector3d& n,
                            const PointContactMode& m, const Eigen::Vector3d& p,
                            const Eigen::Vector3d& pd) {
  return tangential(n, -mat.stick_stiffness * (p - m.anchor) - mat.stick_damping * pd);
}

// The applied-force test: the friction that keeps the point from accelerating along the face
// is f_req = -P_t (load + fn n); it sticks if |f_req| < mu fn, else it slips along -f_req.
PointContactMode stick_or_slip(const ContactSolid& s, PointContactMode m, const FacePoint& fp,
                               double fn, const Eigen::Vector3d& p, const PointLoad& load) {
  const Eigen::Vector3d f_req = -tangential(fp.normal, load.force + fn * fp.normal);
  const double size = f_req.norm();
  if (size < s.material.mu * fn) {
    m.slide = Slide::stick;
    m.anchor = p + f_req / s.material.stick_stiffness;  // the spring carries f_req at once
    return m;
  }
  m.slide = Slide::slip;
  m.slip = size > 0.0 ? Eigen::Vector3d(-f_req / size) : Eigen::Vector3d::UnitX();
  return m;
}

// Entering face c: loaded if k depth + c rate > 0 (then slip along vt, or the stick-or-slip
// test at vt = 0), separating if only inside it, else free.
PointContactMode enter_face(const std::vector<ContactSolid>& solids, const FaceContact& c,
                            const Eigen::Vector3d& p, const Eigen::Vector3d& pd,
                            const PointLoad& load) {
  const ContactSolid& s = solid_of(solids, c);
  const FacePoint fp = face_point(s.solid, c.face, p);
  const double fn = raw_normal_force(s, c.face, p, pd);
  PointContactMode m;
  m.faces[0] = c;
  m.count = 1;
  if (fn <= 0.0) {
    m.slide = Slide::separating;
    if (fp.depth <= 0.0) m = PointContactMode{};
    return m;
  }
  if (s.material.mu == 0.0) {
    m.slide = Slide::frictionless;
    return m;
  }
  const Eigen::Vector3d vt = tangential(fp.normal, pd);
  if (vt.norm() > 0.0) {
    m.slide = Slide::slip;
    m.slip = vt.normalized();
    return m;
  }
  return stick_or_slip(s, m, fp, fn, p, load);
}

// A concave neighbour already penetrated joins the contact: its entry root would start
// negative and never fall (entries exactly at a corner, e.g. a point arriving on its diagonal).
void add_penetrated_neighbours(const std::vector<ContactSolid>& solids, PointContactMode& m,
                               const Eigen::Vector3d& p) {
  for (int i = 0; i < m.count && m.count < kMaxFaces; ++i) {
    const FaceContact c = m.faces[static_cast<std::size_t>(i)];
    const Solid& s = solid_of(solids, c).solid;
    const Neighbours nb = concave_neighbours(s, c.face);
    for (int k = 0; k < nb.count && m.count < kMaxFaces; ++k) {
      const int g = nb.face[static_cast<std::size_t>(k)];
      if (!has_face(m, c.solid, g) && face_point(s, g, p).depth > 0.0) {
        m.faces[static_cast<std::size_t>(m.count++)] = {c.solid, g};
      }
    }
  }
}

// The face of least penetration over all solids, entered; free when outside every solid.
PointContactMode classify(const std::vector<ContactSolid>& solids, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& pd, const PointLoad& load) {
  FaceContact best;
  double best_depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const int f = least_penetration_face(solids[i].solid, p);
    if (f < 0) continue;
    const double depth = face_point(solids[i].solid, f, p).depth;
    if (depth < best_depth) {
      best = {static_cast<int>(i), f};
      best_depth = depth;
    }
  }
  if (best.solid < 0) return {};
  PointContactMode m;
  m.faces[0] = best;
  m.count = 1;
  add_penetrated_neighbours(solids, m, p);
  if (m.count > 1) return m;  // a corner
  return enter_face(solids, best, p, pd, load);
}

void add_slot(PointRootSlots& out, PointRootKind kind, int solid, int f) {
  if (out.count < kMaxPointRoots) out.slot[static_cast<std::size_t>(out.count++)] = {kind, solid, f};
}

double root_value(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                  const PointRootSlot& r, const Eigen::Vector3d& p, const Eigen::Vector3d& pd) {
  const ContactSolid& s = solids[static_cast<std::size_t>(r.solid)];
  switch (r.kind) {
    case PointRootKind::enter_solid:
      return solid_gap(s.solid, p);
    case PointRootKind::leave_extent:
      return face_extent(s.solid, r.face, p);
    case PointRootKind::enter_neighbour:
      return -face_point(s.solid, r.face, p).depth;
    case PointRootKind::corner_depth:
    case PointRootKind::penetration:
      return face_point(s.solid, r.face, p).depth;
    case PointRootKind::normal_force:
      return raw_normal_force(s, r.face, p, pd);
    case PointRootKind::reload:
      return -raw_normal_force(s, r.face, p, pd);
    case PointRootKind::slip_velocity:
      return tangential(face_point(s.solid, r.face, p).normal, pd).dot(m.slip);
    case PointRootKind::stick_limit: {
      const FacePoint fp = face_point(s.solid, r.face, p);
      const double fn = raw_normal_force(s, r.face, p, pd);
      return s.material.mu * fn - stick_force(s.material, fp.normal, m, p, pd).norm();
    }
  }
  return 1.0;
}

}  // namespace

bool operator==(const PointContactMode& a, const PointContactMode& b) {
  if (a.count != b.count || a.slide != b.slide) return false;
  for (int i = 0; i < a.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.faces[k].solid != b.faces[k].solid || a.faces[k].face != b.faces[k].face) return false;
  }
  if (a.slide == Slide::stick && a.anchor != b.anchor) return false;
  if (a.slide == Slide::slip && a.slip != b.slip) return false;
  return true;
}

double raw_normal_force(const ContactSolid& s, int f, const Eigen::Vector3d& p,
                        const Eigen::Vector3d& pd) {
  const FacePoint fp = face_point(s.solid, f, p);
  // d(depth)/dt = -n . pd (exact for the round wall too: n is radial and horizontal).
  return s.material.stiffness * fp.depth - s.material.damping * fp.normal.dot(pd);
}

Eigen::Vector3d contact_force(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                              const Eigen::Vector3d& p, const Eigen::Vector3d& pd) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  if (m.count == 0 || m.slide == Slide::separating) return f;
  for (int i = 0; i < m.count; ++i) {  // each face's normal push, clamped at 0
    const FaceContact& c = m.faces[static_cast<std::size_t>(i)];
    const ContactSolid& s = solid_of(solids, c);
    const FacePoint fp = face_point(s.solid, c.face, p);
    f += std::max(0.0, raw_normal_force(s, c.face, p, pd)) * fp.normal;
  }
  if (m.count > 1) return f;  // a corner: frictionless
  const ContactSolid& s = solid_of(solids, m.faces[0]);
  const FacePoint fp = face_point(s.solid, m.faces[0].face, p);
  const double fn = std::max(0.0, raw_normal_force(s, m.faces[0].face, p, pd));
  const Eigen::Vector3d vt = tangential(fp.normal, pd);
  const ContactMaterial& mat = s.material;
  if (m.slide == Slide::frictionless) return f - mat.viscous * vt;
  if (m.slide == Slide::slip) {
    // s = (vt + v_s s0) / |vt + v_s s0| while vt keeps to s0's side, s0 past the root: s0 at
    // slip onset (vt ~ 0), vt's direction once |vt| >> v_s. A bare vt / |vt| is stiff near
    // the onset: a sideways velocity decays at the rate mu fn / (m |vt|), unbounded; v_s
    // bounds it by mu fn / (m v_s).
    const Eigen::Vector3d lean = vt + kSlipLeanSpeed * m.slip;
    const Eigen::Vector3d s = vt.dot(m.slip) > 0.0 ? Eigen::Vector3d(lean.normalized()) : m.slip;
    return f - mat.mu * fn * s - mat.viscous * vt;
  }
  Eigen::Vector3d ft = stick_force(mat, fp.normal, m, p, pd);  // stick
  const double size = ft.norm(), limit = mat.mu * fn;
  if (size > limit) ft *= limit / size;
  return f + ft;
}

PointRootSlots root_slots(const std::vector<ContactSolid>& solids, const PointContactMode& m) {
  PointRootSlots out;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (!touches(m, static_cast<int>(i))) add_slot(out, PointRootKind::enter_solid, static_cast<int>(i), -1);
  }
  for (int i = 0; i < m.count; ++i) {
    const FaceContact& c = m.faces[static_cast<std::size_t>(i)];
    const Solid& s = solid_of(solids, c).solid;
    if (c.face != face::hole_bottom && s.kind != SolidKind::half_space) {
      add_slot(out, PointRootKind::leave_extent, c.solid, c.face);
    }
    const Neighbours nb = concave_neighbours(s, c.face);
    for (int k = 0; k < nb.count; ++k) {
      const int g = nb.face[static_cast<std::size_t>(k)];
      if (!has_face(m, c.solid, g)) add_slot(out, PointRootKind::enter_neighbour, c.solid, g);
    }
    if (m.count > 1) add_slot(out, PointRootKind::corner_depth, c.solid, c.face);
  }
  if (m.count != 1) return out;
  const FaceContact& c = m.faces[0];
  switch (m.slide) {
    case Slide::separating:
      add_slot(out, PointRootKind::penetration, c.solid, c.face);
      add_slot(out, PointRootKind::reload, c.solid, c.face);
      break;
    case Slide::slip:
      add_slot(out, PointRootKind::normal_force, c.solid, c.face);
      add_slot(out, PointRootKind::slip_velocity, c.solid, c.face);
      break;
    case Slide::stick:
      add_slot(out, PointRootKind::normal_force, c.solid, c.face);
      add_slot(out, PointRootKind::stick_limit, c.solid, c.face);
      break;
    default:
      add_slot(out, PointRootKind::normal_force, c.solid, c.face);
      break;
  }
  return out;
}

int root_count(const std::vector<ContactSolid>& solids, const PointContactMode& m) {
  return root_slots(solids, m).count;
}

void root_functions(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                    const Eigen::Vector3d& p, const Eigen::Vector3d& pd, double* g) {
  const PointRootSlots slots = root_slots(solids, m);
  for (int i = 0; i < slots.count; ++i) {
    g[i] = root_value(solids, m, slots.slot[static_cast<std::size_t>(i)], p, pd);
  }
}

PointContactMode next_mode(const std::vector<ContactSolid>& solids, const PointContactMode& m,
                           const Eigen::Vector3d& p, const Eigen::Vector3d& pd,
                           const int* directions, const PointLoad& load) {
  const PointRootSlots slots = root_slots(solids, m);
  PointContactMode faces = m;  // the face set after the geometric roots
  bool geometric = false;
  PointRootKind other = PointRootKind::enter_solid;  // the one non-geometric root that fell, if any
  bool other_fell = false;
  auto remove = [&faces](int solid, int f) {
    for (int i = 0; i < faces.count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (faces.faces[k].solid == solid && faces.faces[k].face == f) {
        for (int j = i; j + 1 < faces.count; ++j) {
          faces.faces[static_cast<std::size_t>(j)] = faces.faces[static_cast<std::size_t>(j + 1)];
        }
        --faces.count;
        return;
      }
    }
  };
  auto add = [&faces](int solid, int f) {
    if (f < 0 || has_face(faces, solid, f) || faces.count == kMaxFaces) return;
    faces.faces[static_cast<std::size_t>(faces.count++)] = {solid, f};
  };
  for (int i = 0; i < slots.count; ++i) {
    if (directions[i] >= 0) continue;
    const PointRootSlot& r = slots.slot[static_cast<std::size_t>(i)];
    switch (r.kind) {
      case PointRootKind::enter_solid:
        add(r.solid, least_penetration_face(solids[static_cast<std::size_t>(r.solid)].solid, p));
        geometric = true;
        break;
      case PointRootKind::enter_neighbour:
        add(r.solid, r.face);
        geometric = true;
        break;
      case PointRootKind::leave_extent:
      case PointRootKind::corner_depth:
        remove(r.solid, r.face);
        geometric = true;
        break;
      default:
        if (!other_fell) other = r.kind;
        other_fell = true;
        break;
    }
  }
  if (geometric) {
    add_penetrated_neighbours(solids, faces, p);
    if (faces.count == 0) return classify(solids, p, pd, load);
    if (faces.count == 1) return enter_face(solids, faces.faces[0], p, pd, load);
    faces.slide = Slide::none;
    return faces;
  }
  if (!other_fell || m.count != 1) return m;
  const ContactSolid& s = solid_of(solids, m.faces[0]);
  const FacePoint fp = face_point(s.solid, m.faces[0].face, p);
  switch (other) {
    case PointRootKind::normal_force: {
      if (fp.depth <= 0.0) return {};
      PointContactMode out = m;
      out.slide = Slide::separating;
      return out;
    }
    case PointRootKind::penetration:
      return {};
    case PointRootKind::reload:
      return enter_face(solids, m.faces[0], p, pd, load);
    case PointRootKind::slip_velocity: {
      const Eigen::Vector3d vt = tangential(fp.normal, pd);
      PointContactMode out = m;
      if (vt.norm() > kSlipLeanSpeed) {
        out.slip = vt.normalized();
        return out;
      }
      return stick_or_slip(s, out, fp, raw_normal_force(s, m.faces[0].face, p, pd), p, load);
    }
    case PointRootKind::stick_limit: {
      const Eigen::Vector3d ft = stick_force(s.material, fp.normal, m, p, pd);
      PointContactMode out = m;
      out.slide = Slide::slip;
      out.slip = ft.norm() > 0.0 ? Eigen::Vector3d(-ft.normalized()) : Eigen::Vector3d::UnitX();
      return out;
    }
    default:
      return m;
  }
}

PointContactMode initial_mode(const std::vector<ContactSolid>& solids, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& pd, const PointLoad& load) {
  return classify(solids, p, pd, load);
}

std::string mode_name(const std::vector<ContactSolid>& solids, const PointContactMode& m) {
  if (m.count == 0) return "free";
  static const char* const kinds[] = {"half_space", "box", "box_with_hole"};
  static const char* const slides[] = {"none", "separating", "frictionless", "slip", "stick"};
  auto face_label = [&solids](const FaceContact& c) {
    const Solid& s = solid_of(solids, c).solid;
    return std::string(kinds[static_cast<int>(s.kind)]) + "[" + std::to_string(c.solid) + "]." +
           face_name(s, c.face);
  };
  if (m.count == 1) {
    return face_label(m.faces[0]) + "/" + slides[static_cast<int>(m.slide)];
  }
  std::string out = "corner:";
  for (int i = 0; i < m.count; ++i) {
    if (i > 0) out += "+";
    out += face_label(m.faces[static_cast<std::size_t>(i)]);
  }
  return out;
}

int contact_code(const PointContactMode& m) {
  if (m.count == 0) return 0;
  return 1 + m.faces[0].face + 20 * m.faces[0].solid + (m.count > 1 ? 100 : 0);
}

}  // namespace hic::model
