// A serial chain of rigid bodies: what the URDF plugin's dynamics run on (plain doubles).
//
// The chain has n moving joints, each revolute or prismatic, and n + 1 bodies: body 0 is the
// root, fixed to the world (its frame is the world frame), and body i (1 <= i <= n) moves with
// joint i. Fixed joints do not appear: the links they attach are merged into the body they hang
// from (their inertia added to it, their frame kept as a named Frame of that body).
//
// Conventions (those of URDF): joint i's frame sits in body i-1's frame at `origin_position`,
// rotated by `origin_rotation`; body i's frame is joint i's frame moved by q_i about (revolute)
// or along (prismatic) the unit `axis` given in the joint frame. Inertias are about the centre
// of mass, in body axes.
#ifndef DIRTREL_ROBOTS_URDF_CHAIN_MODEL_H_
#define DIRTREL_ROBOTS_URDF_CHAIN_MODEL_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dirtrel {
namespace urdf {

enum class JointType { kRevolute, kPrismatic };

struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  Eigen::Vector3d origin_position = Eigen::Vector3d::Zero();  // in the parent body frame, m
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  double damping = 0.0;  // viscous, N m s / rad (revolute) or N s / m (prismatic)
  double effort = 0.0;   // |torque| or |force| limit from the URDF, 0 if none given
};

// Mass properties of one rigid body (or of several merged ones).
struct BodyInertia {
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // centre of mass, body frame, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the com, body axes, kg m^2

  // The sum of two bodies expressed in the same frame (parallel axis theorem).
  BodyInertia operator+(const BodyInertia& other) const;
  // This body seen from a frame in which its own frame sits at `position` rotated by
  // `rotation` (com -> R com + p, inertia -> R I R^T).
  BodyInertia Transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position) const;
};

// A named frame (a URDF link) rigidly attached to a chain body. The body's inertia is the sum
// of the inertias of its frames.
struct Frame {
  std::string name;
  int body = 0;                                            // 0 .. n
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // in the body frame, m
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // frame axes in body axes
  BodyInertia inertia;  // the link's own mass properties, in the body frame (part of the body's)
};

struct ChainModel {
  std::vector<ChainJoint> joints;   // n; joint i-1 in C++ indexing moves body i
  std::vector<BodyInertia> bodies;  // n + 1; bodies[0] is the root (never moves)
  std::vector<Frame> frames;        // every link of the source, merged or not
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // world frame, m / s^2

  int NumJoints() const { return static_cast<int>(joints.size()); }
  // Names of every frame, comma-separated (for messages).
  std::string FrameNames() const;
};

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_CHAIN_MODEL_H_
