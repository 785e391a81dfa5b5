// Rigid-body dynamics of a serial chain (chain_model.h), templated on the scalar so that
// ceres::Jets give exact first and second derivatives.
//
//   M(q) qdd + C(q, qd) qd + g(q) = tau
//
// Every quantity is in world coordinates (the root body's frame); body i has rotation R_i,
// origin o_i and joint axis z_i (world) after ForwardKinematics. The algorithms:
//
// InverseDynamics, recursive Newton-Euler (Craig, Introduction to Robotics, ch. 6; Featherstone,
// Rigid Body Dynamics Algorithms, ch. 5). Gravity enters as a base acceleration a_0 = -g.
//   outward, d = o_i - o_{i-1}:
//     revolute   w_i = w_{i-1} + z qd_i,  wd_i = wd_{i-1} + z qdd_i + w_{i-1} x z qd_i
//                a_i = a_{i-1} + wd_{i-1} x d + w_{i-1} x (w_{i-1} x d)
//     prismatic  w_i = w_{i-1},  wd_i = wd_{i-1}
//                a_i = a_{i-1} + wd_{i-1} x d + w_{i-1} x (w_{i-1} x d)
//                      + 2 w_{i-1} x z qd_i + z qdd_i
//     com c_i, r = c_i - o_i:  ac_i = a_i + wd_i x r + w_i x (w_i x r)
//     F_i = m_i ac_i,  N_i = I_i wd_i + w_i x (I_i w_i),  I_i = R_i Ibody_i R_i^T
//   inward:
//     f_i = F_i + f_{i+1},  n_i = N_i + r x F_i + n_{i+1} + (o_{i+1} - o_i) x f_{i+1}
//     tau_i = z . n_i (revolute) or z . f_i (prismatic)
//
// MassMatrix, composite rigid bodies (Featherstone ch. 6), spatial quantities at the world
// origin: body k has mass m, first moment h = m c and rotational inertia about the origin
// I_O = I_k + m (|c|^2 1 - c c^T); the composite C_j sums bodies j..n. Joint j's motion is
// S_j = (z_j, o_j x z_j) (revolute) or (0, z_j) (prismatic), its composite's force
// F = (I_O w + h x v, m v - h x w) for (w, v) = S_j, and M_ij = M_ji = S_i . F for i <= j.
//
// ForwardDynamics: qdd = M^{-1} (tau - InverseDynamics(q, qd, 0)), by Cholesky.
// FrameForceTorques: a world-frame force w at the origin p of a frame on body b adds
// J(q)^T w, (J^T w)_j = (z_j x (p - o_j)) . w (revolute) or z_j . w (prismatic) for j <= b.
// FrameVelocity: that point's velocity J(q) qd.
#ifndef DIRTREL_ROBOTS_URDF_RIGID_BODY_DYNAMICS_H_
#define DIRTREL_ROBOTS_URDF_RIGID_BODY_DYNAMICS_H_

#include <vector>

#include "dirtrel/constant.h"
#include "robots/urdf/chain_model.h"
#include "robots/urdf/cholesky_solve.h"
#include "robots/urdf/vec3.h"

namespace dirtrel {
namespace urdf {

// World-frame pose of every body at one configuration q. Index i = body i (0 = root);
// axis[i] is joint i's axis (axis[0] unused).
template <typename T>
struct ChainPose {
  std::vector<Mat3<T>> rotation;
  std::vector<Vec3<T>> origin;
  std::vector<Vec3<T>> axis;

  // A point given in body `body`'s frame, in world coordinates.
  Vec3<T> Point(int body, const Eigen::Vector3d& p) const {
    return origin[body] + rotation[body] * Lift<T>(p);
  }
};

//   revolute   R_i = R_{i-1} R0_i Rot(axis, q_i),  o_i = o_{i-1} + R_{i-1} p0_i
//   prismatic  R_i = R_{i-1} R0_i,                 o_i = o_{i-1} + R_{i-1} (p0_i + R0_i axis q_i)
//   z_i = R_{i-1} R0_i axis
template <typename T>
ChainPose<T> ForwardKinematics(const ChainModel& model, const T* q) {
  const int n = model.NumJoints();
  ChainPose<T> pose;
  pose.rotation.assign(n + 1, Mat3<T>::Identity());
  pose.origin.assign(n + 1, Vec3<T>::Zero());
  pose.axis.assign(n + 1, Vec3<T>::Zero());
  for (int i = 1; i <= n; ++i) {
    const ChainJoint& joint = model.joints[i - 1];
    const Mat3<T> joint_frame = pose.rotation[i - 1] * Lift<T>(joint.origin_rotation);
    pose.axis[i] = joint_frame * Lift<T>(joint.axis);
    pose.origin[i] = pose.origin[i - 1] + pose.rotation[i - 1] * Lift<T>(joint.origin_position);
    if (joint.type == JointType::kRevolute) {
      pose.rotation[i] = joint_frame * AxisAngle(joint.axis, q[i - 1]);
    } else {
      pose.rotation[i] = joint_frame;
      pose.origin[i] = pose.origin[i] + q[i - 1] * pose.axis[i];
    }
  }
  return pose;
}

// tau = M(q) qdd + C(q, qd) qd - (generalised force of `gravity`); with gravity = the model's,
// that is M qdd + C qd + g(q). See the top of this file.
template <typename T>
void InverseDynamics(const ChainModel& model, const ChainPose<T>& pose, const T* qd, const T* qdd,
                     const Eigen::Vector3d& gravity, T* tau) {
  const int n = model.NumJoints();
  std::vector<Vec3<T>> force(n + 2, Vec3<T>::Zero()), moment(n + 2, Vec3<T>::Zero());
  std::vector<Vec3<T>> com(n + 1);
  Vec3<T> w = Vec3<T>::Zero(), wd = Vec3<T>::Zero();
  Vec3<T> a = Lift<T>(Eigen::Vector3d(-gravity));
  for (int i = 1; i <= n; ++i) {
    const Vec3<T>& z = pose.axis[i];
    const Vec3<T> d = pose.origin[i] - pose.origin[i - 1];
    a = a + Cross(wd, d) + Cross(w, Cross(w, d));
    if (model.joints[i - 1].type == JointType::kRevolute) {
      wd = wd + qdd[i - 1] * z + qd[i - 1] * Cross(w, z);
      w = w + qd[i - 1] * z;
    } else {
      a = a + (sdk::Constant<T>(2.0) * qd[i - 1]) * Cross(w, z) + qdd[i - 1] * z;
    }
    const BodyInertia& body = model.bodies[i];
    com[i] = pose.Point(i, body.com);
    const Vec3<T> r = com[i] - pose.origin[i];
    const Vec3<T> ac = a + Cross(wd, r) + Cross(w, Cross(w, r));
    const Mat3<T> inertia = pose.rotation[i] * Lift<T>(body.inertia) * pose.rotation[i].Transpose();
    force[i] = sdk::Constant<T>(body.mass) * ac;
    moment[i] = inertia * wd + Cross(w, inertia * w) + Cross(r, force[i]);
  }
  for (int i = n; i >= 1; --i) {
    if (i < n) {
      force[i] = force[i] + force[i + 1];
      moment[i] =
          moment[i] + moment[i + 1] + Cross(pose.origin[i + 1] - pose.origin[i], force[i + 1]);
    }
    tau[i - 1] = model.joints[i - 1].type == JointType::kRevolute ? Dot(pose.axis[i], moment[i])
                                                                  : Dot(pose.axis[i], force[i]);
  }
}

// M(q), n x n row-major, by composite rigid bodies (top of this file).
template <typename T>
std::vector<T> MassMatrix(const ChainModel& model, const ChainPose<T>& pose) {
  const int n = model.NumJoints();
  std::vector<T> M(n * n, sdk::Constant<T>(0.0));
  T mass = sdk::Constant<T>(0.0);
  Vec3<T> h = Vec3<T>::Zero();
  Mat3<T> inertia_origin = sdk::Constant<T>(0.0) * Mat3<T>::Identity();
  for (int j = n; j >= 1; --j) {
    const BodyInertia& body = model.bodies[j];
    const T m = sdk::Constant<T>(body.mass);
    const Vec3<T> c = pose.Point(j, body.com);
    Mat3<T> I = pose.rotation[j] * Lift<T>(body.inertia) * pose.rotation[j].Transpose();
    const T c2 = Dot(c, c);
    for (int r = 0; r < 3; ++r) {
      for (int s = 0; s < 3; ++s) {
        I.m[r][s] = I.m[r][s] + m * ((r == s ? c2 : sdk::Constant<T>(0.0)) - c[r] * c[s]);
      }
    }
    mass = mass + m;
    h = h + m * c;
    inertia_origin = inertia_origin + I;

    const bool revolute = model.joints[j - 1].type == JointType::kRevolute;
    const Vec3<T>& z = pose.axis[j];
    const Vec3<T> sw = revolute ? z : Vec3<T>::Zero();
    const Vec3<T> sv = revolute ? Cross(pose.origin[j], z) : z;
    const Vec3<T> moment = inertia_origin * sw + Cross(h, sv);
    const Vec3<T> force = mass * sv - Cross(h, sw);
    for (int i = 1; i <= j; ++i) {
      const bool rev_i = model.joints[i - 1].type == JointType::kRevolute;
      const Vec3<T>& zi = pose.axis[i];
      const T mij =
          rev_i ? Dot(zi, moment) + Dot(Cross(pose.origin[i], zi), force) : Dot(zi, force);
      M[(i - 1) * n + (j - 1)] = mij;
      M[(j - 1) * n + (i - 1)] = mij;
    }
  }
  return M;
}

// Column j of the translational Jacobian of the world point p (fixed to a body that joint j
// moves): z_j x (p - o_j) for a revolute joint, z_j for a prismatic one.
template <typename T>
Vec3<T> PointJacobianColumn(const ChainModel& model, const ChainPose<T>& pose, int j,
                            const Vec3<T>& p) {
  const Vec3<T>& z = pose.axis[j];
  return model.joints[j - 1].type == JointType::kRevolute ? Cross(z, p - pose.origin[j]) : z;
}

// J(q)^T w for a world-frame force w at the origin of `frame` (top of this file), added to tau.
template <typename T>
void AddFrameForceTorques(const ChainModel& model, const ChainPose<T>& pose, const Frame& frame,
                          const T* w, T* tau) {
  const Vec3<T> p = pose.Point(frame.body, frame.position);
  const Vec3<T> force = {{w[0], w[1], w[2]}};
  for (int j = 1; j <= frame.body; ++j) {
    tau[j - 1] = tau[j - 1] + Dot(PointJacobianColumn(model, pose, j, p), force);
  }
}

// The world-frame linear velocity of the origin of `frame`, J(q) qd.
template <typename T>
Vec3<T> FrameVelocity(const ChainModel& model, const ChainPose<T>& pose, const Frame& frame,
                      const T* qd) {
  const Vec3<T> p = pose.Point(frame.body, frame.position);
  Vec3<T> v = Vec3<T>::Zero();
  for (int j = 1; j <= frame.body; ++j) v = v + qd[j - 1] * PointJacobianColumn(model, pose, j, p);
  return v;
}

// qdd = M(q)^{-1} (tau - C(q, qd) qd - g(q)). Returns false if M is not positive definite.
template <typename T>
bool ForwardDynamics(const ChainModel& model, const ChainPose<T>& pose, const T* qd, const T* tau,
                     T* qdd) {
  const int n = model.NumJoints();
  const std::vector<T> zero(n, sdk::Constant<T>(0.0));
  std::vector<T> rhs(n);
  InverseDynamics(model, pose, qd, zero.data(), model.gravity, rhs.data());
  for (int i = 0; i < n; ++i) rhs[i] = tau[i] - rhs[i];
  return CholeskySolve(n, MassMatrix(model, pose), rhs.data(), qdd);
}

// V(q) = -sum_i m_i gravity . c_i (zero at the world origin).
template <typename T>
T PotentialEnergy(const ChainModel& model, const ChainPose<T>& pose) {
  T v = sdk::Constant<T>(0.0);
  for (int i = 1; i <= model.NumJoints(); ++i) {
    const BodyInertia& body = model.bodies[i];
    v = v - sdk::Constant<T>(body.mass) * Dot(Lift<T>(model.gravity), pose.Point(i, body.com));
  }
  return v;
}

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_RIGID_BODY_DYNAMICS_H_
