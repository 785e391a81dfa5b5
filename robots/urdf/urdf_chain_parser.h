// URDF -> ChainModel (chain_model.h), with liburdfdom.
//
// Accepted: a kinematic tree whose moving joints (revolute, continuous = revolute without
// limits, prismatic) form one serial chain from the root link; fixed joints anywhere (their
// links are merged into the body they hang from and stay available as named frames, e.g. a
// tool frame or a payload link). The root link is fixed to the world: its frame is the world
// frame, gravity is -9.81 m/s^2 along its z axis.
//
// Read from the URDF: joint origins (xyz, rpy), axes, <dynamics damping> (viscous; friction is
// ignored), <limit effort>; link <inertial> (origin xyz rpy, mass, inertia). Not read: position
// and velocity limits, visual and collision geometry, transmissions.
//
// Throws UrdfError: a missing or unreadable file, XML that liburdfdom rejects (its message is
// included), floating, planar or mimic joints, a tree that branches into two moving joints, no
// moving joint at all, a moving body without mass or inertia (the mass matrix would be
// singular).
#ifndef DIRTREL_ROBOTS_URDF_URDF_CHAIN_PARSER_H_
#define DIRTREL_ROBOTS_URDF_URDF_CHAIN_PARSER_H_

#include <string>

#include "robots/urdf/chain_model.h"
#include "robots/urdf/urdf_error.h"

namespace dirtrel {
namespace urdf {

// Reads the URDF file at `path`.
ChainModel ParseUrdfFile(const std::string& path);

// Parses URDF text; `source` names it in messages.
ChainModel ParseUrdfString(const std::string& xml, const std::string& source);

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_URDF_CHAIN_PARSER_H_
