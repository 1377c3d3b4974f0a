#include "model/urdf_chain.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <console_bridge/console.h>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/segment.hpp>
#include <urdf_parser/urdf_parser.h>

#include "common/did_you_mean.h"
#include "common/error.h"
#include "common/read_bounded.h"
#include "model/urdf_validation.h"

namespace hic::model {
namespace {

// urdfdom reports parse errors through console_bridge; we keep the text for our InputError
// instead of letting it go to stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

[[noreturn]] void refuse(const std::string& source, const std::string& message) {
  throw InputError(message, Location{source, "", std::nullopt});
}

KDL::Frame to_kdl(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  return {KDL::Rotation::Quaternion(x, y, z, w),
          KDL::Vector(pose.position.x, pose.position.y, pose.position.z)};
}

// KDL wants the inertia about the centre of mass in the link frame; URDF gives it in the
// <inertial><origin> frame, so rotate it (the same construction as kdl_parser).
KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& inertial) {
  if (!inertial) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame origin = to_kdl(inertial->origin);
  const KDL::RotationalInertia about_com(inertial->ixx, inertial->iyy, inertial->izz,
                                         inertial->ixy, inertial->ixz, inertial->iyz);
  const KDL::RigidBodyInertia rotated =
      origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), about_com);
  return KDL::RigidBodyInertia(inertial->mass, origin.p, rotated.getRotationalInertia());
}

// What is wrong with the chain's joints, each problem with every joint that has it, so that
// one refusal names them all (not the first met walking up from the tip).
class JointProblems {
 public:
  void add(const std::string& tag, const std::string& problem) {
    for (auto& [p, tags] : problems_) {
      if (p == problem) {
        tags.push_back(tag);
        return;
      }
    }
    problems_.push_back({problem, {tag}});
  }
  // Joints were met tip first: listed base to tip.
  void refuse_if_any(const std::string& source) const {
    if (problems_.empty()) return;
    std::string message;
    for (const auto& [problem, tags] : problems_) {
      if (!message.empty()) message += "; ";
      for (auto t = tags.rbegin(); t != tags.rend(); ++t) {
        message += (t == tags.rbegin() ? "" : ", ") + *t;
      }
      if (tags.size() > 1) message += " (" + std::to_string(tags.size()) + " joints), each";
      message += tags.size() > 1 && problem[0] != ':' ? " " + problem : problem;
    }
    refuse(source, message);
  }

 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> problems_;
};

std::string joint_tag(const urdf::Joint& joint, const char* type) {
  return "<joint name=\"" + joint.name + "\" type=\"" + type + "\">";
}

void check_link(const std::string& source, const urdf::Link& link) {
  if (!link.inertial) return;
  const auto& i = *link.inertial;
  if (!(std::isfinite(i.mass) && i.mass >= 0.0)) {
    refuse(source, "<link name=\"" + link.name + "\"><inertial><mass value>: must be finite and >= 0");
  }
}

ChainJoint joint_data(const urdf::Joint& joint, ChainJoint::Type type, const char* tag_type,
                      JointProblems& problems) {
  ChainJoint out;
  out.name = joint.name;
  out.type = type;
  const std::string tag = joint_tag(joint, tag_type);
  if (joint.mimic) {
    problems.add(tag, "<mimic>: coupled joints are not supported (each joint is actuated)");
  }
  if (joint.dynamics) {
    if (!(std::isfinite(joint.dynamics->friction) && joint.dynamics->friction >= 0.0)) {
      problems.add(tag, "<dynamics friction>: must be finite and >= 0 (N m or N, Coulomb)");
    }
    if (!(std::isfinite(joint.dynamics->damping) && joint.dynamics->damping >= 0.0)) {
      problems.add(tag, "<dynamics damping>: must be finite and >= 0");
    }
    out.damping = joint.dynamics->damping;
    out.friction = joint.dynamics->friction;
  }
  if (joint.limits) {
    out.effort = joint.limits->effort;
    out.velocity = joint.limits->velocity;
    if (joint.type != urdf::Joint::CONTINUOUS) {
      out.limited = true;
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
      if (!(out.lower <= out.upper)) problems.add(tag, "<limit>: lower must be <= upper");
    }
    if (!(out.effort >= 0.0)) problems.add(tag, "<limit effort>: must be >= 0");
  }
  return out;
}

// The KDL segment that the joint above `link` and the link itself make.
KDL::Segment segment_of(const std::string& source, const urdf::Link& link,
                        std::vector<ChainJoint>& joints, JointProblems& problems) {
  const urdf::Joint& joint = *link.parent_joint;
  const KDL::Frame parent_to_joint = to_kdl(joint.parent_to_joint_origin_transform);
  const KDL::Vector axis = parent_to_joint.M *
                           KDL::Vector(joint.axis.x, joint.axis.y, joint.axis.z);
  check_link(source, link);
  const KDL::RigidBodyInertia inertia = to_kdl(link.inertial);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: {
      const char* t = joint.type == urdf::Joint::REVOLUTE ? "revolute" : "continuous";
      joints.push_back(joint_data(joint, ChainJoint::Type::Revolute, t, problems));
      return KDL::Segment(link.name,
                          KDL::Joint(joint.name, parent_to_joint.p, axis, KDL::Joint::RotAxis),
                          parent_to_joint, inertia);
    }
    case urdf::Joint::PRISMATIC:
      joints.push_back(joint_data(joint, ChainJoint::Type::Prismatic, "prismatic", problems));
      return KDL::Segment(link.name,
                          KDL::Joint(joint.name, parent_to_joint.p, axis, KDL::Joint::TransAxis),
                          parent_to_joint, inertia);
    case urdf::Joint::FIXED:
      return KDL::Segment(link.name, KDL::Joint(joint.name, KDL::Joint::None), parent_to_joint,
                          inertia);
    case urdf::Joint::FLOATING:
      problems.add(joint_tag(joint, "floating"),
                   ": floating joints are not supported (revolute, continuous, prismatic, fixed "
                   "are)");
      break;
    case urdf::Joint::PLANAR:
      problems.add(joint_tag(joint, "planar"),
                   ": planar joints are not supported (revolute, continuous, prismatic, fixed "
                   "are)");
      break;
    default:
      problems.add("<joint name=\"" + joint.name + "\">", ": unknown joint type");
  }
  // a placeholder in place of the refused joint, so that the walk goes on to list the others
  return KDL::Segment(link.name, KDL::Joint(joint.name, KDL::Joint::None), parent_to_joint, inertia);
}

// The links below `link` (every joint taken at q = 0) as one rigid body in its frame,
// about its origin; their names appended to `names`.
KDL::RigidBodyInertia inertia_below(const std::string& source, const urdf::Link& link,
                                    std::vector<std::string>& names) {
  KDL::RigidBodyInertia sum = KDL::RigidBodyInertia::Zero();
  for (const auto& child : link.child_links) {
    if (!child || !child->parent_joint) continue;
    check_link(source, *child);
    names.push_back(child->name);
    const KDL::Frame to_child = to_kdl(child->parent_joint->parent_to_joint_origin_transform);
    sum = sum + to_child * (to_kdl(child->inertial) + inertia_below(source, *child, names));
  }
  return sum;
}

urdf::LinkConstSharedPtr named_link(const urdf::ModelInterface& robot, const std::string& name,
                                    const char* role, const std::string& source) {
  auto link = robot.getLink(name);
  if (link) return link;
  std::vector<std::string> names;
  for (const auto& [n, l] : robot.links_) names.push_back(n);
  std::string message = role + std::string(" link '") + name + "' is not a <link> of robot '" +
                        robot.getName() + "'";
  const std::string near = nearest_name(name, names);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  refuse(source, message);
}

}  // namespace

UrdfChain urdf_chain_from_text(const std::string& urdf_text, const std::string& base,
                               const std::string& tip, const std::string& source,
                               bool lump_below_tip) {
  check_urdf_text(urdf_text, source);    // before any parser: nesting, size, entities
  check_urdf_values(urdf_text, source);  // before urdfdom: the values it drops, loops
  urdf::ModelInterfaceSharedPtr robot;
  {
    CapturedLog log;
    robot = urdf::parseURDF(urdf_text);
    if (!robot) {
      refuse(source, "not a valid URDF description" +
                         (log.text().empty() ? std::string() : ": " + log.text()));
    }
  }
  check_urdf_tree(*robot, source);
  named_link(*robot, base, "base", source);
  auto link = named_link(*robot, tip, "tip", source);

  UrdfChain out;
  out.robot = robot->getName();
  out.base = base;
  out.tip = tip;
  std::vector<KDL::Segment> segments;  // tip first
  std::vector<ChainJoint> joints;      // tip first
  JointProblems problems;
  KDL::RigidBodyInertia below = KDL::RigidBodyInertia::Zero();
  if (lump_below_tip) below = inertia_below(source, *link, out.lumped_links);
  while (link->name != base) {
    if (!link->parent_joint) {
      refuse(source, "tip link '" + tip + "' is not below base link '" + base +
                         "' (walking up from the tip reached the root '" + link->name + "')");
    }
    segments.push_back(segment_of(source, *link, joints, problems));
    if (segments.size() == 1 && !out.lumped_links.empty()) {
      add_tip_inertia(segments.back(), below);  // the links below ride on the tip
    }
    link = robot->getLink(link->parent_joint->parent_link_name);
  }
  problems.refuse_if_any(source);
  if (segments.empty()) refuse(source, "base and tip are the same link '" + base + "'");
  std::reverse(joints.begin(), joints.end());
  for (auto s = segments.rbegin(); s != segments.rend(); ++s) out.chain.addSegment(*s);
  out.joints = std::move(joints);
  if (out.joints.empty()) {
    refuse(source, "the chain from '" + base + "' to '" + tip + "' has no moving joint");
  }
  return out;
}

UrdfChain urdf_chain_from_file(const std::string& path, const std::string& base,
                               const std::string& tip, bool lump_below_tip) {
  return urdf_chain_from_text(read_bounded(path, "cannot read the URDF file"), base, tip, path,
                              lump_below_tip);
}

void add_tip_inertia(KDL::Segment& tip, const KDL::RigidBodyInertia& inertia) {
  // Segment(..., f_tip, ...) keeps joint.pose(0)^-1 f_tip; getFrameToTip() gives f_tip back.
  tip = KDL::Segment(tip.getName(), tip.getJoint(), tip.getFrameToTip(),
                     tip.getInertia() + inertia);
}

void add_tip_inertia(UrdfChain& chain, const KDL::RigidBodyInertia& inertia) {
  KDL::Chain out;
  const unsigned n = chain.chain.getNrOfSegments();
  for (unsigned i = 0; i < n; ++i) {
    KDL::Segment s = chain.chain.getSegment(i);
    if (i + 1 == n) add_tip_inertia(s, inertia);
    out.addSegment(s);
  }
  chain.chain = out;
}

}  // namespace hic::model
