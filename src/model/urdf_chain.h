#pragma once
// A serial chain read from a URDF description (urdfdom) and converted to an Orocos KDL chain,
// from a base link to a tip link. The conversion is ours (kdl_parser would pull ROS 1 into
// the build) and follows KDL's segment convention: a segment is the URDF joint that carries a
// link plus that link, its joint expressed in the parent link's frame, its tip frame the
// child link's frame and its inertia in the child link's frame about the link origin.
//
// Supported subset (docs/serial-chain.md): <joint type="revolute|continuous|prismatic|fixed">
// with <origin>, <axis>, <limit lower upper effort velocity>, <dynamics damping friction>;
// <link> with <inertial> (<origin>, <mass>, <inertia>). Refused, with the element named:
// floating and planar joints, <mimic>, negative damping or friction, a tip that is not below
// the base. Visual and collision geometry are ignored (not refused): the
// contact geometry is the scenario's. Links below the tip are lumped into it (see below).
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/segment.hpp>

namespace hic::model {

// One moving joint of the chain, in chain order (base to tip), with its URDF data.
struct ChainJoint {
  enum class Type { Revolute, Prismatic };
  std::string name;
  Type type = Type::Revolute;
  bool limited = false;          // revolute and prismatic; continuous joints are not
  double lower = 0.0;            // rad or m
  double upper = 0.0;            // rad or m
  double effort = 0.0;           // N m or N; 0: no effort limit given
  double velocity = 0.0;         // rad/s or m/s; 0: none given
  double damping = 0.0;          // N m s/rad or N s/m, viscous, tau = -damping qd
  double friction = 0.0;         // N m or N, Coulomb, |tau| <= friction (plants/joint_friction.h)
};

struct UrdfChain {
  std::string robot;  // the <robot name>
  std::string base;   // link names
  std::string tip;
  KDL::Chain chain;   // fixed joints kept as KDL::Joint::None segments
  std::vector<ChainJoint> joints;  // the moving joints only, in KDL's joint order
  // The links below the tip (its descendants), lumped into the tip link's inertia with every
  // joint among them at q = 0; empty when none or when not lumped.
  std::vector<std::string> lumped_links;
};

// Parses `urdf_text` and extracts the chain base -> tip. `source` names the text in errors
// (a file path). Throws hic::InputError naming the URDF element or link at fault (every joint
// with the same fault in one message). lump_below_tip: the links below the tip (a hand, a
// sensor flange) ride on it as one rigid body, their joints at q = 0; false: dropped.
UrdfChain urdf_chain_from_text(const std::string& urdf_text, const std::string& base,
                               const std::string& tip, const std::string& source,
                               bool lump_below_tip = true);

// The same from a file; throws hic::InputError when it cannot be read.
UrdfChain urdf_chain_from_file(const std::string& path, const std::string& base,
                               const std::string& tip, bool lump_below_tip = true);

// Adds a rigid body (in the tip link's frame, KDL's form: about the frame's origin) to the
// chain's last segment, the tip link: a payload, or the links below the tip.
void add_tip_inertia(UrdfChain& chain, const KDL::RigidBodyInertia& inertia);
void add_tip_inertia(KDL::Segment& tip, const KDL::RigidBodyInertia& inertia);

}  // namespace hic::model
