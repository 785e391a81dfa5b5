// Test support: a task-space output with closed-form value and derivatives, written by hand
// (no Jets), for the tests of the output bridge and of the residuals on outputs:
//
//   nx = 4,  output "probe" (m = 3):
//   h(x) = [x0 + x1^2,  sin(x2) x3,  x0 x1 x2]
//
// ProbeValue and ProbeJacobian give the same in Eigen, for expected values.
#ifndef DIRTREL_TESTS_SUPPORT_PROBE_OUTPUTS_H_
#define DIRTREL_TESTS_SUPPORT_PROBE_OUTPUTS_H_

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "dirtrel/robot_outputs.h"
#include "solver/dynamics/output_bridge.h"

namespace dirtrel {
namespace testing {

constexpr int kProbeNx = 4;
constexpr int kProbeSize = 3;

inline Eigen::Vector3d ProbeValue(const Eigen::VectorXd& x) {
  return {x[0] + x[1] * x[1], std::sin(x[2]) * x[3], x[0] * x[1] * x[2]};
}

inline Eigen::MatrixXd ProbeJacobian(const Eigen::VectorXd& x) {
  Eigen::MatrixXd J(3, 4);
  J << 1, 2 * x[1], 0, 0,                           //
      0, 0, std::cos(x[2]) * x[3], std::sin(x[2]),  //
      x[1] * x[2], x[0] * x[2], x[0] * x[1], 0;
  return J;
}

class ProbeOutputs : public RobotOutputs {
 public:
  std::vector<OutputInfo> Outputs() const override {
    return {{"probe", kProbeSize, "m", "closed-form test output"}};
  }
  bool Output(int output, const double* x, double* y) const override {
    if (output != 0) return false;
    const Eigen::Vector3d v = ProbeValue(Eigen::Map<const Eigen::VectorXd>(x, kProbeNx));
    for (int i = 0; i < 3; ++i) y[i] = v[i];
    return true;
  }
  bool OutputJacobian(int output, const double* x, double* y, double* jacobian) const override {
    if (!Output(output, x, y)) return false;
    const Eigen::MatrixXd J = ProbeJacobian(Eigen::Map<const Eigen::VectorXd>(x, kProbeNx));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) jacobian[i * 4 + j] = J(i, j);
    }
    return true;
  }
  bool OutputHessian(int output, const double* x, double* y, double* jacobian,
                     double* hessian) const override {
    if (!OutputJacobian(output, x, y, jacobian)) return false;
    for (int k = 0; k < 3 * 4 * 4; ++k) hessian[k] = 0.0;
    auto set = [hessian](int i, int j, int l, double v) {
      hessian[(i * 4 + j) * 4 + l] = v;
      hessian[(i * 4 + l) * 4 + j] = v;
    };
    set(0, 1, 1, 2.0);
    set(1, 2, 2, -std::sin(x[2]) * x[3]);
    set(1, 2, 3, std::cos(x[2]));
    set(2, 0, 1, x[2]);
    set(2, 0, 2, x[1]);
    set(2, 1, 2, x[0]);
    return true;
  }
};

inline OutputFunction ProbeFunction() {
  static const auto outputs = std::make_shared<const ProbeOutputs>();
  return OutputFunction{outputs, 0, kProbeSize, kProbeNx, "probe"};
}

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_PROBE_OUTPUTS_H_
