#include "robots/urdf/urdf_chain_parser.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <sstream>
#include <vector>

#include "robots/urdf/cholesky_solve.h"
#include "robots/urdf/rigid_body_dynamics.h"

namespace dirtrel {
namespace urdf {
namespace {

// Collects liburdfdom's error messages (it logs them through console_bridge and returns null)
// so that they can go into the exception.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      messages_ += (messages_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

Eigen::Matrix3d RotationOf(const ::urdf::Pose& pose) {
  const ::urdf::Rotation& r = pose.rotation;
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

Eigen::Vector3d PositionOf(const ::urdf::Pose& pose) {
  return Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
}

// The link's own inertia in its link frame.
BodyInertia LinkInertia(const ::urdf::Link& link) {
  BodyInertia b;
  if (!link.inertial) return b;
  const ::urdf::Inertial& in = *link.inertial;
  b.mass = in.mass;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d R = RotationOf(in.origin);
  b.com = PositionOf(in.origin);
  b.inertia = R * I * R.transpose();
  return b;
}

const char* TypeName(int type) {
  switch (type) {
    case ::urdf::Joint::REVOLUTE:
      return "revolute";
    case ::urdf::Joint::CONTINUOUS:
      return "continuous";
    case ::urdf::Joint::PRISMATIC:
      return "prismatic";
    case ::urdf::Joint::FLOATING:
      return "floating";
    case ::urdf::Joint::PLANAR:
      return "planar";
    case ::urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// Walks the link tree from the root, numbering a new body at every moving joint.
class ChainBuilder {
 public:
  explicit ChainBuilder(std::string source) : source_(std::move(source)) {}

  ChainModel Build(const ::urdf::ModelInterface& urdf) {
    const ::urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!root) throw UrdfError(source_ + ": the URDF has no root link");
    model_.bodies.emplace_back();
    moving_child_.push_back("");
    Visit(*root, 0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    if (model_.joints.empty()) {
      throw UrdfError(source_ +
                      ": no revolute, continuous or prismatic joint; the robot "
                      "must have at least one moving joint");
    }
    CheckMassMatrix();
    return std::move(model_);
  }

 private:
  // `link` is rigidly attached to body `body`, its frame at (rotation, position) in the body's.
  void Visit(const ::urdf::Link& link, int body, const Eigen::Matrix3d& rotation,
             const Eigen::Vector3d& position) {
    Frame frame;
    frame.name = link.name;
    frame.body = body;
    frame.position = position;
    frame.rotation = rotation;
    frame.inertia = LinkInertia(link).Transformed(rotation, position);
    model_.frames.push_back(frame);
    model_.bodies[body] = model_.bodies[body] + frame.inertia;

    for (const ::urdf::JointSharedPtr& joint : link.child_joints) {
      const ::urdf::LinkConstSharedPtr child = FindChild(link, joint->child_link_name);
      const Eigen::Matrix3d joint_rotation =
          rotation * RotationOf(joint->parent_to_joint_origin_transform);
      const Eigen::Vector3d joint_position =
          position + rotation * PositionOf(joint->parent_to_joint_origin_transform);
      if (joint->mimic) {
        throw UrdfError(source_ + ": joint '" + joint->name + "' mimics joint '" +
                        joint->mimic->joint_name +
                        "'; mimic joints are not supported. Remove "
                        "the <mimic> element (the joint becomes independent) or make it fixed.");
      }
      switch (joint->type) {
        case ::urdf::Joint::FIXED:
          Visit(*child, body, joint_rotation, joint_position);
          break;
        case ::urdf::Joint::REVOLUTE:
        case ::urdf::Joint::CONTINUOUS:
        case ::urdf::Joint::PRISMATIC:
          AddJoint(*joint, body, joint_rotation, joint_position);
          Visit(*child, model_.NumJoints(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
          break;
        default:
          throw UrdfError(
              source_ + ": joint '" + joint->name + "' is " + TypeName(joint->type) +
              "; only revolute, continuous, prismatic and fixed joints are supported (the robot "
              "is a serial chain fixed to the world). A floating base or planar joint must be "
              "replaced: fix the base to the world with a fixed joint, or write a planar joint "
              "as two prismatic joints and a revolute one through massless links.");
      }
    }
  }

  ::urdf::LinkConstSharedPtr FindChild(const ::urdf::Link& link, const std::string& name) {
    for (const ::urdf::LinkSharedPtr& child : link.child_links) {
      if (child->name == name) return child;
    }
    throw UrdfError(source_ + ": link '" + link.name + "' has no child link '" + name + "'");
  }

  void AddJoint(const ::urdf::Joint& joint, int body, const Eigen::Matrix3d& rotation,
                const Eigen::Vector3d& position) {
    if (!moving_child_[body].empty()) {
      throw UrdfError(source_ + ": the moving joints do not form a serial chain: joints '" +
                      moving_child_[body] + "' and '" + joint.name + "' both move relative to " +
                      "link '" + FirstLinkOf(body) + "' (or links fixed to it). Keep one " +
                      "branch, or make the other branch's joints fixed.");
    }
    moving_child_[body] = joint.name;
    moving_child_.push_back("");
    ChainJoint j;
    j.name = joint.name;
    j.type = joint.type == ::urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    j.origin_position = position;
    j.origin_rotation = rotation;
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 0.0)) {
      throw UrdfError(source_ + ": joint '" + joint.name +
                      "' has a zero axis; give "
                      "<axis xyz=\"0 0 1\"/> or another non-zero direction");
    }
    j.axis = axis.normalized();
    if (joint.dynamics) j.damping = joint.dynamics->damping;
    if (joint.limits) j.effort = joint.limits->effort;
    if (j.damping < 0.0) {
      throw UrdfError(source_ + ": joint '" + joint.name + "' has negative damping " +
                      std::to_string(j.damping) + "; damping must be >= 0");
    }
    model_.joints.push_back(j);
    model_.bodies.emplace_back();
  }

  std::string FirstLinkOf(int body) const {
    for (const Frame& f : model_.frames) {
      if (f.body == body) return f.name;
    }
    return "?";
  }

  // M(0) must be positive definite: every moving body carries mass (prismatic) or inertia about
  // its axis (revolute), its own or that of the bodies beyond it.
  void CheckMassMatrix() const {
    const int n = model_.NumJoints();
    const std::vector<double> q(n, 0.0), b(n, 0.0);
    const std::vector<double> M = MassMatrix(model_, ForwardKinematics(model_, q.data()));
    std::vector<double> x(n);
    if (!CholeskySolve(n, M, b.data(), x.data())) {
      std::string joints;
      for (int i = 0; i < n; ++i) {
        if (!(M[i * n + i] > 0.0)) joints += (joints.empty() ? "" : ", ") + model_.joints[i].name;
      }
      throw UrdfError(
          source_ + ": the mass matrix is singular" +
          (joints.empty() ? std::string() : " (no inertia beyond joint(s) " + joints + ")") +
          ": a link moved by a joint has no <inertial> with positive mass and "
          "inertia. Give the moving links an <inertial> element.");
    }
  }

  std::string source_;
  ChainModel model_;
  std::vector<std::string> moving_child_;  // per body: the name of its moving child joint
};

}  // namespace

ChainModel ParseUrdfString(const std::string& xml, const std::string& source) {
  ::urdf::ModelInterfaceSharedPtr urdf;
  std::string log;
  {
    CapturedLog capture;
    urdf = ::urdf::parseURDF(xml);
    log = capture.messages();
  }
  if (!urdf) {
    throw UrdfError(
        source +
        ": not a valid URDF (liburdfdom: " + (log.empty() ? std::string("no message") : log) +
        "). Check the file with check_urdf, or compare it with data/robots/two_link.urdf.");
  }
  return ChainBuilder(source).Build(*urdf);
}

ChainModel ParseUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw UrdfError("URDF file '" + path +
                    "' cannot be read (missing, or no permission). A "
                    "relative path in a problem file is relative to the problem file's "
                    "directory.");
  }
  std::stringstream text;
  text << in.rdbuf();
  return ParseUrdfString(text.str(), path);
}

}  // namespace urdf
}  // namespace dirtrel
