#include "robots/urdf/chain_model.h"

#include <string>
#include <vector>

#include "common/join.h"

namespace dirtrel {
namespace urdf {

// m = m1 + m2, c = (m1 c1 + m2 c2) / m,
// I = sum_k I_k + m_k (|d_k|^2 1 - d_k d_k^T),  d_k = c_k - c.
BodyInertia BodyInertia::operator+(const BodyInertia& other) const {
  BodyInertia sum;
  sum.mass = mass + other.mass;
  if (sum.mass <= 0.0) return sum;
  sum.com = (mass * com + other.mass * other.com) / sum.mass;
  sum.inertia = inertia + other.inertia;
  for (const BodyInertia* b : {this, &other}) {
    const Eigen::Vector3d d = b->com - sum.com;
    sum.inertia += b->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return sum;
}

BodyInertia BodyInertia::Transformed(const Eigen::Matrix3d& rotation,
                                     const Eigen::Vector3d& position) const {
  BodyInertia out;
  out.mass = mass;
  out.com = rotation * com + position;
  out.inertia = rotation * inertia * rotation.transpose();
  return out;
}

std::string ChainModel::FrameNames() const {
  std::vector<std::string> names;
  for (const Frame& f : frames) names.push_back(f.name);
  return Join(names);
}

}  // namespace urdf
}  // namespace dirtrel
