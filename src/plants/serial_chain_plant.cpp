#include "plants/serial_chain_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <kdl/rigidbodyinertia.hpp>
#include <kdl/segment.hpp>

#include "common/error.h"
#include "plants/chain_description.h"
#include "plants/chain_joint_stops.h"

namespace hic::plants {

struct SerialChainPlant::Work {
  mutable Eigen::VectorXd q, qd, qdd, tau, x, v, u;
  mutable Eigen::MatrixXd J;
  mutable Eigen::MatrixXd D;    // joint friction only
  mutable Eigen::VectorXd r0;
};

namespace {

std::string format_value(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

model::SurfaceParameters to_model(const scenario::SurfaceSpec& s) {
  return {s.surface_x1, s.hole_x2_low, s.hole_x2_high, s.depth,           s.stiffness,
          s.damping,    s.mu,          s.viscous,      s.stick_stiffness, s.stick_damping};
}

// The controller's model: the same chain with every link's inertia (mass, first and second
// moments) scaled, i.e. a uniformly wrong payload/mass estimate.
model::UrdfChain scaled(model::UrdfChain c, double scale) {
  if (scale == 1.0) return c;
  KDL::Chain out;
  for (unsigned i = 0; i < c.chain.getNrOfSegments(); ++i) {
    const KDL::Segment& s = c.chain.getSegment(i);
    out.addSegment(KDL::Segment(s.getName(), s.getJoint(), s.getFrameToTip(),
                                scale * s.getInertia()));
  }
  c.chain = out;
  return c;
}

Eigen::Vector3d vec3(const double v[3]) { return {v[0], v[1], v[2]}; }

model::ContactSolid to_model(const scenario::ContactSolidSpec& c) {
  model::ContactSolid out;
  model::Solid& s = out.solid;
  s.kind = static_cast<model::SolidKind>(c.kind);
  s.point = vec3(c.point);
  s.normal = vec3(c.normal);
  s.min = vec3(c.min);
  s.max = vec3(c.max);
  s.hole_shape = c.round_hole ? model::HoleShape::round : model::HoleShape::rectangular;
  s.hole_center = {c.hole_center[0], c.hole_center[1]};
  s.hole_half = {c.hole_size[0] / 2.0, c.hole_size[1] / 2.0};
  s.hole_radius = c.hole_radius;
  s.hole_depth = c.hole_depth;
  model::validate(s);  // the loader checked it already, with the pointers
  out.material = {c.stiffness, c.damping, c.mu, c.viscous, c.stick_stiffness, c.stick_damping};
  return out;
}

// q(0): inverse kinematics of x(0) from the posture, inside the joints' ranges.
Eigen::VectorXd initial_joints(const model::SerialChain& chain, const model::TaskSpace& task,
                               const Eigen::VectorXd& x0, const Eigen::VectorXd& posture,
                               const model::JointRanges& ranges, const std::string& file) {
  try {
    return model::inverse_kinematics(chain, task, x0, posture, ranges);
  } catch (const std::domain_error& e) {
    std::ostringstream x;
    for (int i = 0; i < x0.size(); ++i) x << (i ? " " : "") << x0(i);
    throw InputError("the initial tool position x = (" + x.str() + ") m" +
                         (x0.isZero() ? " (the default: the base origin)" : "") +
                         " is out of the chain's reach from the posture q inside the joint "
                         "limits: " + e.what() +
                         "; give a reachable initial.x, or the start configuration initial.q",
                     {file, "/initial/x", std::nullopt});
  }
}

plants::PlantModel urdf_only(const scenario::SerialChainPlant& spec) {
  plants::PlantModel out;
  out.urdf = spec.loaded ? spec.loaded
                         : model::load_urdf(spec.urdf, spec.base, spec.tip, spec.lump_below_tip);
  return out;
}

}  // namespace

SerialChainPlant::SerialChainPlant(const scenario::Scenario& s)
    : SerialChainPlant(s, urdf_only(std::get<scenario::SerialChainPlant>(s.plant))) {}

SerialChainPlant::SerialChainPlant(const scenario::Scenario& s, const plants::PlantModel& compiled)
    : work_(std::make_unique<Work>()) {
  const auto& spec = std::get<scenario::SerialChainPlant>(s.plant);
  file_ = s.file;
  const model::UrdfChain description = chain_description(spec, compiled.urdf->chain);
  if (!compiled.initial_joints.empty()) {
    solved_q0_ = Eigen::Map<const Eigen::VectorXd>(
        compiled.initial_joints.data(), static_cast<Eigen::Index>(compiled.initial_joints.size()));
  }
  joints_ = description.joints;
  chain_ = std::make_unique<model::SerialChain>(description, vec3(spec.gravity),
                                                vec3(spec.tool_offset));
  // The exact model (scale 1) is the plant's own chain: the sensors' sweep at the sample is
  // then the inner loop's too (ArticulatedChain caches the last state's sweep).
  if (spec.controller_mass_scale != 1.0) {
    controller_ = std::make_unique<model::SerialChain>(scaled(description, spec.controller_mass_scale),
                                                       vec3(spec.gravity), vec3(spec.tool_offset));
  }
  n_ = chain_->joints();
  task_.axes = spec.task_axes;
  m_ = task_.size();
  posture_.q0 = Eigen::Map<const Eigen::VectorXd>(spec.posture.data(), n_);
  posture_.stiffness = spec.posture_stiffness;
  posture_.damping = spec.posture_damping;
  posture_.acceleration = spec.posture_acceleration;
  guard_.manipulability = spec.manipulability_threshold;
  guard_.max_damping = spec.max_damping;
  tool_ = spec.tool;
  gravity_task_.resize(m_);
  for (int i = 0; i < m_; ++i) gravity_task_(i) = spec.gravity[task_.axes[static_cast<std::size_t>(i)]];
  sensor_tare_ = tool_.compensate_weight ? TaskVector(tool_.mass * gravity_task_)
                                         : TaskVector(TaskVector::Zero(m_));
  if (spec.surface) surface_ = to_model(*spec.surface);
  table_ = spec.table;
  for (const auto& c : spec.contacts) solids_.push_back(to_model(c));
  torque_limit_.assign(static_cast<std::size_t>(n_), 0.0);
  for (int j = 0; j < n_; ++j) torque_limit_[static_cast<std::size_t>(j)] = joints_[static_cast<std::size_t>(j)].effort;
  if (spec.torque_limit) torque_limit_ = *spec.torque_limit;
  ranges_ = stop_ranges(*chain_, spec.joint_stops);
  x0_ = Eigen::Map<const Eigen::VectorXd>(s.initial_x.data(), m_);
  if (!s.initial_q.empty()) {
    q0_ = Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), n_);
    check_in_ranges(*q0_);
    x0_ = model::task_position(*chain_, task_, *q0_);
  }
  v0_ = Eigen::VectorXd::Zero(m_);
  for (int i = 0; i < m_ && i < static_cast<int>(s.initial_v.size()); ++i) v0_(i) = s.initial_v[static_cast<std::size_t>(i)];
  u_ = Eigen::VectorXd::Zero(n_);
  fast_samples_.assign(static_cast<std::size_t>(n_), 0);
  fastest_.assign(static_cast<std::size_t>(n_), 0.0);
  work_->q.resize(n_);
  work_->qd.resize(n_);
  work_->qdd.resize(n_);
  work_->tau.resize(n_);
  work_->u.resize(n_);
  work_->x.resize(m_);
  work_->v.resize(m_);
  std::vector<double> y(static_cast<std::size_t>(state_size()));
  initial_state(y.data());  // throws InputError when x0 is out of reach
  const double* p = y.data() + 2 * n_;
  if (surface_) {
    mode_ = model::initial_mode(*surface_, {p[0], p[1]}, {p[2], p[3]}, tip_load(y.data()));
  }
  if (table_) on_table_ = table_force(y.data()) > 0.0;
  if (!solids_.empty()) {
    const Eigen::Map<const Eigen::Vector3d> pv(p), pdv(p + 3);
    point_mode_ = model::initial_mode(solids_, pv, pdv, point_load(y.data()));
  }
  const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(y.data(), n_);
  std::vector<JointStop> stops = chain_joint_stops(*chain_, spec.joint_stops, q0);
  if (!stops.empty()) {
    stops_.emplace(std::move(stops));
    stops_->initialise(y.data(), y.data() + n_);
  }
  std::vector<double> coulomb;
  for (const auto& j : joints_) coulomb.push_back(j.friction);
  if (std::any_of(coulomb.begin(), coulomb.end(), [](double f) { return f > 0.0; })) {
    friction_.emplace(coulomb);
    work_->r0.resize(n_);
    friction_load(y.data());
    friction_->initialise(y.data() + n_, work_->D, work_->r0);
  }
}

SerialChainPlant::~SerialChainPlant() = default;

// initial.q outside the joints' ranges: refused, naming every joint out of range.
void SerialChainPlant::check_in_ranges(const Eigen::VectorXd& q) const {
  std::ostringstream out;
  int count = 0;
  for (int j = 0; j < n_; ++j) {
    if (ranges_.contains(j, q(j))) continue;
    const bool prismatic = joints_[static_cast<std::size_t>(j)].type == model::ChainJoint::Type::Prismatic;
    out << (count++ ? "; " : "") << "joint '" << joints_[static_cast<std::size_t>(j)].name
        << "' (q" << j + 1 << ") = " << q(j) << (prismatic ? " m" : " rad") << " is outside ["
        << ranges_.lower(j) << ", " << ranges_.upper(j) << "]";
  }
  if (count == 0) return;
  throw InputError("the start configuration is outside the joint limits (the URDF's <limit>, "
                   "or joint_stops.limits): " + out.str(),
                   {file_, "/initial/q", std::nullopt});
}

void SerialChainPlant::initial_state(double* y) const {
  const Eigen::VectorXd q = q0_            ? *q0_
                            : solved_q0_.size() > 0 ? solved_q0_
                                                    : initial_joints(*chain_, task_, x0_, posture_.q0, ranges_, file_);
  const Eigen::VectorXd qd = model::joint_velocity(*chain_, task_, q, v0_);
  // The tool hangs at rest on its spring: K_t (x - p) = -m_t S gravity.
  const Eigen::VectorXd p = x0_ + tool_.mass * gravity_task_ / tool_.stiffness;
  std::copy(q.data(), q.data() + n_, y);
  std::copy(qd.data(), qd.data() + n_, y + n_);
  std::copy(p.data(), p.data() + m_, y + 2 * n_);
  std::copy(v0_.data(), v0_.data() + m_, y + 2 * n_ + m_);
}

// Also leaves the chain's poses and velocities at y for forward_dynamics (derivative).
void SerialChainPlant::task_state(const double* y, Eigen::VectorXd& x, Eigen::VectorXd& v) const {
  const model::ArticulatedChain& dyn = chain_->recursive();
  dyn.kinematics(y, y + n_);
  x.resize(m_);
  v.resize(m_);
  for (int i = 0; i < m_; ++i) {
    x(i) = dyn.tool_position()(task_.axes[static_cast<std::size_t>(i)]);
    v(i) = dyn.tool_velocity()(task_.axes[static_cast<std::size_t>(i)]);
  }
}

SerialChainPlant::TaskVector SerialChainPlant::spring_force(const double* y) const {
  Eigen::VectorXd& x = work_->x;  // sized once: no allocation per call
  Eigen::VectorXd& v = work_->v;
  task_state(y, x, v);
  const Eigen::Map<const Eigen::VectorXd> p(y + 2 * n_, m_), pd(y + 2 * n_ + m_, m_);
  return tool_.stiffness * (x - p) + tool_.damping * (v - pd);
}

model::TipLoad SerialChainPlant::tip_load(const double* y) const {
  model::TipLoad load;
  const TaskVector F = spring_force(y);
  load.force = Eigen::Vector2d(F(0), F(1)) + tool_.mass * Eigen::Vector2d(gravity_task_(0), gravity_task_(1));
  load.inverse_inertia = Eigen::Matrix2d::Identity() / tool_.mass;
  return load;
}

// Everything on the tool but the contact: the wrist spring and the tool's weight.
model::PointLoad SerialChainPlant::point_load(const double* y) const {
  const TaskVector F = spring_force(y);
  model::PointLoad load;
  load.force = Eigen::Vector3d(F(0), F(1), F(2)) + tool_.mass * gravity_task_.head<3>();
  return load;
}

// Normal push of the table on the tool: k depth + c d(depth)/dt, depth = (point - p) . n, so
// d(depth)/dt = -pd . n (docs/serial-chain.md, "Contact").
double SerialChainPlant::table_force(const double* y) const {
  const Eigen::Map<const Eigen::Vector3d> p(y + 2 * n_), pd(y + 2 * n_ + 3);
  const Eigen::Vector3d nrm = vec3(table_->normal);
  const double depth = (vec3(table_->point) - p).dot(nrm);
  return table_->stiffness * depth + table_->damping * pd.dot(nrm) * -1.0;
}

SerialChainPlant::TaskVector SerialChainPlant::table_contact(const double* y) const {
  TaskVector f = TaskVector::Zero(3);
  if (!on_table_) return f;
  const Eigen::Map<const Eigen::Vector3d> pd(y + 2 * n_ + 3);
  const Eigen::Vector3d nrm = vec3(table_->normal);
  const Eigen::Vector3d tangential = pd - pd.dot(nrm) * nrm;
  f = std::max(0.0, table_force(y)) * nrm - table_->viscous * tangential;
  return f;
}

SerialChainPlant::TaskVector SerialChainPlant::contact_force(const double* y) const {
  TaskVector contact = TaskVector::Zero(m_);
  const Eigen::Map<const Eigen::VectorXd> p(y + 2 * n_, m_), pd(y + 2 * n_ + m_, m_);
  if (surface_) {
    const Eigen::Vector2d c =
        model::contact_force(*surface_, mode_, {p(0), p(1)}, {pd(0), pd(1)});
    contact(0) = c(0);
    contact(1) = c(1);
  }
  if (table_) contact = table_contact(y);
  if (!solids_.empty()) {
    contact = model::contact_force(solids_, point_mode_, p.head<3>(), pd.head<3>());
  }
  return contact;
}

inline Eigen::Vector3d SerialChainPlant::applied_load(const double* y, const TaskVector& F) const {
  Work& w = *work_;
  w.tau = u_;
  if (stops_) stops_->add_torque(y, y + n_, w.tau.data());  // + tau_stops
  Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
  for (int i = 0; i < m_; ++i) reaction(task_.axes[static_cast<std::size_t>(i)]) = -F(i);
  return reaction;
}

// r0 = D qdd0 = tau - C qd - g - B qd - J^T F, from the articulated-body qdd0 without friction.
void SerialChainPlant::friction_load(const double* y) const {
  Work& w = *work_;
  const Eigen::Vector3d reaction = applied_load(y, spring_force(y));  // kinematics at y
  const model::ArticulatedChain& dyn = chain_->recursive();
  dyn.forward_dynamics(w.tau.data(), reaction, w.qdd.data());
  dyn.mass_matrix(w.D);
  w.r0.noalias() = w.D * w.qdd;
}

bool SerialChainPlant::derivative(double, const double* y, double* ydot) const {
  Work& w = *work_;
  const TaskVector F = spring_force(y);  // the chain's kinematics at y
  if (friction_ && friction_->any_stuck()) {
    // the stuck joints held at qdd = 0 by their friction (plants/joint_friction.h)
    friction_load(y);
    friction_->accelerations(w.D, w.r0, w.qdd.data());
  } else {
    // D qdd + C qd + g + B qd = tau + tau_f - J^T F: the wrist force's reaction -F on the arm
    // at the tool point, in one articulated-body pass (no D, no J: model/articulated_chain.h)
    const Eigen::Vector3d reaction = applied_load(y, F);
    if (friction_) friction_->add_slip_torque(w.tau.data());
    chain_->recursive().forward_dynamics(w.tau.data(), reaction, w.qdd.data());
  }
  if (!w.qdd.allFinite()) return false;
  const TaskVector contact = contact_force(y);
  const Eigen::Map<const Eigen::VectorXd> pd(y + 2 * n_ + m_, m_);
  std::copy(y + n_, y + 2 * n_, ydot);
  if (friction_) {
    for (int j = 0; j < n_; ++j) {
      if (friction_->stuck(j)) ydot[j] = 0.0;  // held exactly where it stuck
    }
  }
  std::copy(w.qdd.data(), w.qdd.data() + n_, ydot + n_);
  std::copy(pd.data(), pd.data() + m_, ydot + 2 * n_);
  // m_t pdd = F + F_contact + m_t S gravity
  const TaskVector pdd = (F + contact) / tool_.mass + gravity_task_;
  std::copy(pdd.data(), pdd.data() + m_, ydot + 2 * n_ + m_);
  return true;
}


// Root functions, in this order: the surface's of its current mode, the table's one, the
// contact solids' (model/contact_geometry/point_contact.h), the joint stops', then the joint
// friction's. All fall through 0 at the event: free, the gap to the table plane; in contact,
// the table's normal push.
int SerialChainPlant::root_count() const {
  return surface_roots() + (table_ ? 1 : 0) + solid_roots() +
         (stops_ ? stops_->root_count() : 0) + (friction_ ? friction_->root_count() : 0);
}

void SerialChainPlant::roots(double, const double* y, double* g) const {
  const double* p = y + 2 * n_;
  if (surface_) {
    model::root_functions(*surface_, mode_, {p[0], p[1]}, {p[2], p[3]}, g);
  }
  if (table_) {
    const Eigen::Map<const Eigen::Vector3d> pv(p);
    const double gap = (pv - vec3(table_->point)).dot(vec3(table_->normal));
    g[surface_roots()] = on_table_ ? table_force(y) : gap;
  }
  if (!solids_.empty()) {
    const Eigen::Map<const Eigen::Vector3d> pv(p), pdv(p + 3);
    model::root_functions(solids_, point_mode_, pv, pdv, g + surface_roots() + (table_ ? 1 : 0));
  }
  if (stops_) stops_->roots(y, y + n_, g + stop_roots_at());
  if (friction_) {
    if (friction_->any_stuck()) friction_load(y);
    friction_->roots(y + n_, work_->D, work_->r0, g + friction_roots_at());
  }
}

bool SerialChainPlant::on_roots(double, double* y, const int* directions) {
  bool changed = stops_ && stops_->on_roots(y, y + n_, directions + stop_roots_at());
  if (table_ && directions[surface_roots()] != 0) {
    on_table_ = !on_table_;
    changed = true;
  }
  if (!solids_.empty()) {
    const Eigen::Map<const Eigen::Vector3d> pv(y + 2 * n_), pdv(y + 2 * n_ + 3);
    const model::PointContactMode next =
        model::next_mode(solids_, point_mode_, pv, pdv, directions + surface_roots() + (table_ ? 1 : 0),
                         point_load(y));
    changed = changed || !(next == point_mode_);
    point_mode_ = next;
  }
  if (surface_) {
    const double* p = y + 2 * n_;
    const model::ContactMode next = model::next_mode(*surface_, mode_, {p[0], p[1]},
                                                     {p[2], p[3]}, directions, tip_load(y));
    changed = changed || !(next == mode_);
    mode_ = next;
  }
  if (!friction_) return changed;
  // after the stops' change: the joints' load is the new mode's
  friction_load(y);
  const bool friction = friction_->on_roots(y + n_, directions + friction_roots_at(), work_->D,
                                            work_->r0);
  return friction || changed;
}

// The held torque jumped: a stuck joint may no longer hold, or a joint at rest hold again.
bool SerialChainPlant::on_actuation(double, const double* y) {
  if (!friction_) return false;
  friction_load(y);
  return friction_->resolve(y + n_, work_->D, work_->r0);
}

void SerialChainPlant::measure(double, const double* y, Sensors& out) const {
  const TaskVector F = spring_force(y) + sensor_tare_;  // leaves x and v in work_
  const Eigen::VectorXd& x = work_->x;
  const Eigen::VectorXd& v = work_->v;
  for (int i = 0; i < m_; ++i) {
    out.x[static_cast<std::size_t>(i)] = x(i);
    out.v[static_cast<std::size_t>(i)] = v(i);
    out.F[static_cast<std::size_t>(i)] = F(i);
  }
}

void SerialChainPlant::actuate(double, const double* y, const double* a, const Sensors& measured) {
  const Eigen::Map<const Eigen::VectorXd> q(y, n_), qd(y + n_, n_);
  const Eigen::Map<const Eigen::VectorXd> av(a, m_);
  // The inner loop cancels the wrist's whole load, the tool's weight with it: a tared sensor's
  // reading (measure) gets the weight back.
  const TaskVector F = Eigen::Map<const Eigen::VectorXd>(measured.F.data(), m_) - sensor_tare_;
  Eigen::VectorXd& u = work_->u;  // sized once: no allocation per sample
  // u = J^T (Lambda a + mu + F) + N^T tau_posture with the controller's model      (eq. 3)
  const model::InnerLoopResult r =
      model::inner_loop_torque(controller_model(), task_, q, qd, av, F, posture_, guard_, u);
  if (!u.allFinite()) throw PlantFailure("the inner loop (eq. 3) gave a non-finite torque");
  if (r.damping > 0.0) {
    ++damped_samples_;
    largest_damping_ = std::max(largest_damping_, r.damping);
  }
  smallest_manipulability_ = std::min(smallest_manipulability_, r.manipulability);
  if (stops_ && stops_->any_engaged()) ++stop_samples_;
  for (int j = 0; j < n_; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const double limit = joints_[jj].velocity, speed = std::abs(qd(j));
    if (limit > 0.0 && speed > limit) {
      ++fast_samples_[jj];
      fastest_[jj] = std::max(fastest_[jj], speed);
    }
  }
  hold(u);
}

// The actuation held until the next sample, clipped to the per-joint torque limits.
void SerialChainPlant::hold(const Eigen::VectorXd& u) {
  u_ = u;
  saturated_now_ = false;
  for (int j = 0; j < n_; ++j) {
    const double limit = torque_limit_[static_cast<std::size_t>(j)];
    if (limit > 0.0 && std::abs(u_(j)) > limit) {
      u_(j) = std::copysign(limit, u_(j));
      saturated_now_ = true;
    }
  }
  if (saturated_now_) ++saturated_samples_;
}

// q<j> rad|m, u<j> N m|N, p<i> m (the tool point), then qd<j> rad/s|m/s and Fc<i> N (the
// contact force on the tool, base frame), contact (the mode's code), limits, and stuck (the
// joints held by their friction) when a joint has friction (docs/trace-format.md). qd and Fc come
// after the arm's layout so that a chain's first columns read as the arm's.
std::vector<std::string> SerialChainPlant::extra_columns() const {
  std::vector<std::string> names;
  for (int j = 1; j <= n_; ++j) names.push_back("q" + std::to_string(j));
  for (int j = 1; j <= n_; ++j) names.push_back("u" + std::to_string(j));
  for (int i = 1; i <= m_; ++i) names.push_back("p" + std::to_string(i));
  names.emplace_back("contact");
  names.emplace_back("limits");
  for (int j = 1; j <= n_; ++j) names.push_back("qd" + std::to_string(j));
  for (int i = 1; i <= m_; ++i) names.push_back("Fc" + std::to_string(i));
  if (friction_) names.emplace_back("stuck");
  return names;
}

void SerialChainPlant::extra_values(double, const double* y, double* out) const {
  std::copy(y, y + n_, out);
  std::copy(u_.data(), u_.data() + n_, out + n_);
  std::copy(y + 2 * n_, y + 2 * n_ + m_, out + 2 * n_);
  double contact = 0.0;
  if (surface_) contact = static_cast<double>(mode_.face);
  if (table_) contact = on_table_ ? 1.0 : 0.0;
  if (!solids_.empty()) contact = model::contact_code(point_mode_);
  out[2 * n_ + m_] = contact;
  // limits: bits 2j, 2j+1 joint j+1 on its low, high stop; bit 2n the torque limit clipped u
  // (16 for two joints, as the arm's column)
  const long mask = (stops_ ? stops_->engaged_mask() : 0) + (saturated_now_ ? 1L << (2 * n_) : 0);
  out[2 * n_ + m_ + 1] = static_cast<double>(mask);
  double* const rest = out + 2 * n_ + m_ + 2;
  std::copy(y + n_, y + 2 * n_, rest);
  const TaskVector Fc = contact_force(y);
  std::copy(Fc.data(), Fc.data() + m_, rest + n_);
  if (!friction_) return;
  long stuck = 0;  // bit j-1: joint j held by its friction
  for (int j = 0; j < n_; ++j) stuck |= friction_->stuck(j) ? 1L << j : 0L;
  rest[n_ + m_] = static_cast<double>(stuck);
}

void SerialChainPlant::extra_symbols(const double* y, double* q) const {
  std::copy(y, y + n_, q);
}

std::string SerialChainPlant::mode_name() const {
  if (surface_) {
    return std::string(model::to_string(mode_.face)) + "/" +
           std::string(model::to_string(mode_.friction));
  }
  if (table_) return on_table_ ? "table" : "free";
  if (!solids_.empty()) return model::mode_name(solids_, point_mode_);
  return {};
}

std::vector<StopEvent> SerialChainPlant::stop_events() const {
  if (!stops_) return {};
  std::vector<std::string> names;
  for (const auto& j : joints_) names.push_back(j.name);
  return stops_->last_events(names);
}

std::vector<FrictionEvent> SerialChainPlant::friction_events() const {
  if (!friction_) return {};
  std::vector<std::string> names;
  for (const auto& j : joints_) names.push_back(j.name);
  return friction_->last_events(names);
}

std::vector<std::pair<std::string, double>> SerialChainPlant::final_values(const double* y) const {
  std::vector<std::pair<std::string, double>> values;
  for (int i = 0; i < m_; ++i) values.emplace_back("tool_x" + std::to_string(i + 1), y[2 * n_ + i]);
  if (surface_) values.emplace_back("peg_depth", y[2 * n_] - surface_->surface_x1);
  return values;
}

std::vector<std::string> SerialChainPlant::warnings() const {
  std::vector<std::string> out;
  if (saturated_samples_ > 0) {
    out.push_back("torque limit active in " + std::to_string(saturated_samples_) + " samples");
  }
  if (damped_samples_ > 0) {
    out.push_back("manipulability below " + std::to_string(guard_.manipulability) + " in " +
                  std::to_string(damped_samples_) +
                  " samples: damped pseudo-inverse, largest damping " +
                  std::to_string(largest_damping_) + ", smallest manipulability " +
                  std::to_string(smallest_manipulability_));
  }
  if (stop_samples_ > 0) {
    out.push_back("a joint on its limit stop in " + std::to_string(stop_samples_) + " samples");
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (fast_samples_[j] == 0) continue;
    const char* unit = joints_[j].type == model::ChainJoint::Type::Prismatic ? " m/s" : " rad/s";
    out.push_back("joint '" + joints_[j].name + "' faster than its URDF velocity limit " +
                  format_value(joints_[j].velocity) + unit + " in " +
                  std::to_string(fast_samples_[j]) + " samples, fastest " +
                  format_value(fastest_[j]) + unit);
  }
  return out;
}

void SerialChainPlant::solve_initial(const scenario::Scenario& s, plants::PlantModel& out) {
  const auto& spec = std::get<scenario::SerialChainPlant>(s.plant);
  const model::SerialChain chain(chain_description(spec, out.urdf->chain), vec3(spec.gravity),
                                 vec3(spec.tool_offset));
  const model::TaskSpace task{spec.task_axes};
  const Eigen::VectorXd posture = Eigen::Map<const Eigen::VectorXd>(spec.posture.data(), chain.joints());
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(s.initial_x.data(), task.size());
  // initial.q as given (the plant checks its ranges), or x(0)'s inverse kinematics.
  const Eigen::VectorXd q0 =
      !s.initial_q.empty()
          ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(s.initial_q.data(), chain.joints()))
          : initial_joints(chain, task, x0, posture, stop_ranges(chain, spec.joint_stops), s.file);
  out.initial_joints.assign(q0.data(), q0.data() + q0.size());
  Eigen::MatrixXd L;
  try {
    L = model::task_inertia(chain, task, q0);
  } catch (const std::domain_error& e) {
    // The input's fault, not ours: x(0) is reached only where J D^-1 J^T is singular.
    throw InputError(std::string("the initial tool position has no operational-space inertia: ") +
                         e.what() + " (a singular configuration of the chain)",
                     {s.file, "/initial/x", std::nullopt});
  }
  out.task_inertia.clear();
  for (int i = 0; i < task.size(); ++i) out.task_inertia.push_back(L(i, i));
}

}  // namespace hic::plants
