// A RobotModel that forwards every call to another one: tests derive from it and override only
// what they change (count calls, corrupt an entry).
#ifndef DIRTREL_TESTS_SUPPORT_FORWARDING_ROBOT_H_
#define DIRTREL_TESTS_SUPPORT_FORWARDING_ROBOT_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dirtrel/robot_model.h"

namespace dirtrel {
namespace testing {

class ForwardingRobot : public RobotModel {
 public:
  explicit ForwardingRobot(std::shared_ptr<RobotModel> inner) : inner_(std::move(inner)) {}

  std::string Name() const override { return inner_->Name(); }
  int NumStates() const override { return inner_->NumStates(); }
  int NumInputs() const override { return inner_->NumInputs(); }
  int NumDisturbances() const override { return inner_->NumDisturbances(); }
  int NumConfigurations() const override { return inner_->NumConfigurations(); }
  std::vector<std::string> StateNames() const override { return inner_->StateNames(); }
  std::vector<std::string> InputNames() const override { return inner_->InputNames(); }
  std::vector<std::string> DisturbanceNames() const override { return inner_->DisturbanceNames(); }
  std::vector<ParameterInfo> Parameters() const override { return inner_->Parameters(); }
  bool SetParameter(const std::string& name, double value, std::string* error) override {
    return inner_->SetParameter(name, value, error);
  }
  bool Dynamics(const double* x, const double* u, const double* w, double* xdot) const override {
    return inner_->Dynamics(x, u, w, xdot);
  }
  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    return inner_->Jacobian(x, u, w, xdot, jacobian);
  }
  bool Hessian(const double* x, const double* u, const double* w, double* xdot, double* jacobian,
               double* hessian) const override {
    return inner_->Hessian(x, u, w, xdot, jacobian, hessian);
  }

 private:
  std::shared_ptr<RobotModel> inner_;
};

}  // namespace testing
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_FORWARDING_ROBOT_H_
