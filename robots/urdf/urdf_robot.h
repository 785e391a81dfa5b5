// The URDF robot: a serial-chain arm read from a URDF file, as a RobotModel.
//
//   x = [q; qd] (n joints),  u = joint efforts tau (N m, or N for prismatic joints),
//   w = a world-frame force at the origin of the disturbance frame (N, 3 components),
//
//   xdot = [qd;  M(q)^{-1} (u + J(q)^T w - b qd - C(q, qd) qd - g(q))]
//
// with M, C, g of the chain (rigid_body_dynamics.h), b the URDF joint damping and J the
// disturbance frame's translational Jacobian in the world frame.
//
// Parameters (SetParameter):
//   payload_mass  kg      mass of the payload link (default: the URDF's). Its centre of mass
//                         stays; its rotational inertia scales with the mass (same shape). A
//                         payload link without <inertial> becomes a point mass at its origin.
//   g             m/s^2   gravitational acceleration, along -z of the root link.
// Options (RobotConfiguration::options):
//   disturbance_frame  a link name (fixed links included): where w acts. Required.
//   payload_link       a link name: whose mass payload_mass is. Default: disturbance_frame.
//
// Outputs (RobotOutputs), two per frame f (every link, fixed links included), in frame order:
//   <f>.position  the origin of f in the world frame (m)
//   <f>.velocity  its linear velocity J_f(q) qd in the world frame (m/s)
//
// The URDF's effort limits are not applied: the robot ABI has no input bounds. EffortLimits()
// returns them; write them into the problem file's constraints.input_bounds.
//
// Derivatives are exact: the dynamics are templated on the scalar and differentiated with
// chunked Jets (chunked_derivatives.h), since nx, nu come from the file at run time.
#ifndef DIRTREL_ROBOTS_URDF_URDF_ROBOT_H_
#define DIRTREL_ROBOTS_URDF_URDF_ROBOT_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/robot_configuration.h"
#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"
#include "robots/urdf/chain_model.h"
#include "robots/urdf/urdf_error.h"

namespace dirtrel {
namespace urdf {

class UrdfRobot final : public RobotModel, public RobotOutputs {
 public:
  // Reads configuration.model_file and applies the options above. Throws UrdfError.
  static std::unique_ptr<UrdfRobot> Create(const RobotConfiguration& configuration);
  // The same from a parsed chain; `source` names it in messages. Throws UrdfError.
  static std::unique_ptr<UrdfRobot> FromChain(ChainModel chain, const std::string& source,
                                              const std::map<std::string, std::string>& options);

  const ChainModel& chain() const { return chain_; }
  const Frame& disturbance_frame() const { return chain_.frames[disturbance_frame_]; }
  std::vector<double> EffortLimits() const;  // per joint, 0 where the URDF gives none

  std::string Name() const override { return "urdf"; }
  int NumStates() const override { return 2 * chain_.NumJoints(); }
  int NumInputs() const override { return chain_.NumJoints(); }
  int NumDisturbances() const override { return 3; }
  int NumConfigurations() const override { return chain_.NumJoints(); }
  std::vector<std::string> StateNames() const override;
  std::vector<std::string> InputNames() const override;
  std::vector<std::string> DisturbanceNames() const override;
  std::vector<ParameterInfo> Parameters() const override;
  bool SetParameter(const std::string& name, double value, std::string* error) override;

  bool Dynamics(const double* x, const double* u, const double* w, double* xdot) const override;
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override;
  bool Hessian(const double* x, const double* u, const double* w, double* xdot, double* jacobian,
               double* hessian) const override;

  std::vector<OutputInfo> Outputs() const override;
  bool Output(int output, const double* x, double* y) const override;
  bool OutputJacobian(int output, const double* x, double* y, double* jacobian) const override;
  bool OutputHessian(int output, const double* x, double* y, double* jacobian,
                     double* hessian) const override;

 private:
  // f on z = [x; u; w] for any scalar (double, Jets).
  template <typename T>
  bool Evaluate(const T* z, T* xdot) const;
  // xdot and d xdot / dz at z = [x; u; w] through the derivative of inverse dynamics
  // (urdf_robot.cc).
  bool ImplicitJacobian(const std::vector<double>& z, double* xdot, double* jacobian) const;
  // Output `output` (0 <= output < 2 * frames) at x, for any scalar.
  template <typename T>
  bool EvaluateOutput(int output, const T* x, T* y) const;
  bool IsOutput(int output) const {
    return output >= 0 && output < 2 * static_cast<int>(chain_.frames.size());
  }

  UrdfRobot(ChainModel chain, int disturbance_frame, int payload_frame);
  // bodies[b] = sum of the inertias of b's frames, the payload's scaled to payload_mass_.
  void UpdateBodies();
  std::vector<double> Stack(const double* x, const double* u, const double* w) const;

  ChainModel chain_;
  int disturbance_frame_;  // index into chain_.frames
  int payload_frame_;      // index into chain_.frames
  double payload_mass_;    // kg
  // Changes with every parameter change: the key of Jacobian()'s memo (jacobian_memo.h).
  std::uint64_t version_;
};

}  // namespace urdf
}  // namespace dirtrel

#endif  // DIRTREL_ROBOTS_URDF_URDF_ROBOT_H_
