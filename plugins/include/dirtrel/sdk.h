// The robot SDK: write one templated dynamics function, get a complete plugin.
//
// A robot author writes a plain struct (the "model") and registers it:
//
//   struct Pendulum {
//     static constexpr const char* kName = "pendulum";
//     static constexpr int kNx = 2, kNu = 1, kNw = 1;
//     static constexpr int kNq = 1;  // x = [q; qdot] with 1 configuration (0: no such split)
//     static std::vector<std::string> StateNames() { return {"theta", "thetadot"}; }
//     static std::vector<std::string> InputNames() { return {"torque"}; }
//     static std::vector<std::string> DisturbanceNames() { return {"added_mass"}; }
//
//     double m = 1.0;   // point mass, kg
//     double lc = 0.5;  // distance of the mass from the pivot, m
//     static std::vector<dirtrel::sdk::Parameter<Pendulum>> ParameterList() {
//       return {{"m", "kg", "point mass", &Pendulum::m, dirtrel::sdk::kPositive},
//               {"lc", "m", "pivot to mass", &Pendulum::lc, dirtrel::sdk::kPositive}};
//     }
//
//     // xdot = f(x, u, w). T is double, ceres::Jet<double, n> or ceres::Jet<Jet<double, n>, n>.
//     template <typename T>
//     bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
//       using dirtrel::sdk::Constant;
//       const T mass = Constant<T>(m) + w[0];
//       ...
//       return true;
//     }
//   };
//   DIRTREL_REGISTER_ROBOT(Pendulum)
//
// What the SDK derives: RobotModel::Jacobian with ceres::Jet<double, nz> and RobotModel::Hessian
// with nested Jets, ceres::Jet<ceres::Jet<double, nz>, nz> (forward over forward), where
// nz = kNx + kNu + kNw. Derivatives are exact to rounding; no step sizes to tune.
//
// WARNING (nested Jets): Jet's constructor from a scalar is explicit, and `jet * 2.0` does not
// compile for a nested Jet. Turn every double into T first, with Constant<T>(value) (parameters,
// gravity, literals). A mistake here is a compile error when the SDK instantiates Dynamics with
// the nested type, never a wrong derivative.
//
// Analytic derivatives: give the model a member
//   bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
//                 double* jacobian) const;
// and/or
//   bool Hessian(const double* x, const double* u, const double* w, double* xdot,
//                double* jacobian, double* hessian) const;
// (layouts in robot_model.h) and the SDK calls them instead of the Jets. It pays when nz is
// large (the nested Jet costs about (nz + 1)^2 times an evaluation of f) or when f has structure
// (e.g. rigid-body algorithms) that forward mode cannot exploit. Check them with
// dirtrel_check_plugin before solving.
//
// Task-space outputs (dirtrel/robot_outputs.h), optional: give the model
//   static std::vector<dirtrel::OutputInfo> OutputList();   // {name, size, unit, description}
//   template <typename T> bool Output(int output, const T* x, T* y) const;   // y = h(x)
// and the SDK derives their Jacobians with ceres::Jet<double, nx> and their Hessians with
// nested Jets, as for the dynamics; DIRTREL_REGISTER_ROBOT exports them. Without OutputList
// the robot has no outputs.
//
// Thread safety: Dynamics must be const and free of side effects (the solver calls it from
// several threads). Parameters change only through SetParameter, never during a solve.
//
// Build a plugin with dirtrel_add_robot_plugin() (cmake/), which sets hidden visibility and
// needs only the headers of Ceres (jet.h), Eigen and Boost, not the Ceres library.
#ifndef DIRTREL_SDK_H_
#define DIRTREL_SDK_H_

#include <ceres/jet.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dirtrel/constant.h"
#include "dirtrel/plugin_exports.h"
#include "dirtrel/robot_model.h"
#include "dirtrel/robot_outputs.h"

namespace dirtrel {
namespace sdk {

// Which values a parameter admits; SetParameter rejects others with a message.
enum ParameterRule { kAnyValue, kPositive, kNonNegative };

template <class Model>
struct Parameter {
  const char* name;
  const char* unit;
  const char* description;
  double Model::*field;
  ParameterRule rule = kAnyValue;
};

namespace detail {

template <class M, class = void>
struct HasAnalyticJacobian : std::false_type {};
template <class M>
struct HasAnalyticJacobian<
    M, std::void_t<decltype(std::declval<const M&>().Jacobian(
           std::declval<const double*>(), std::declval<const double*>(),
           std::declval<const double*>(), std::declval<double*>(), std::declval<double*>()))>>
    : std::true_type {};

template <class M, class = void>
struct HasAnalyticHessian : std::false_type {};
template <class M>
struct HasAnalyticHessian<
    M, std::void_t<decltype(std::declval<const M&>().Hessian(
           std::declval<const double*>(), std::declval<const double*>(),
           std::declval<const double*>(), std::declval<double*>(), std::declval<double*>(),
           std::declval<double*>()))>> : std::true_type {};

template <class M, class = void>
struct HasOutputs : std::false_type {};
template <class M>
struct HasOutputs<M, std::void_t<decltype(M::OutputList())>> : std::true_type {};

inline bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace detail

// RobotModel implemented from a model struct (see the top of this file).
template <class Model>
class JetRobot final : public RobotModel, public RobotOutputs {
 public:
  static constexpr int kNx = Model::kNx;
  static constexpr int kNu = Model::kNu;
  static constexpr int kNw = Model::kNw;
  static constexpr int kNz = kNx + kNu + kNw;
  static_assert(kNx > 0 && kNu >= 0 && kNw >= 0, "a robot needs at least one state");
  static_assert(Model::kNq == 0 || 2 * Model::kNq == kNx, "kNq must be 0 or kNx / 2");
  using Jet1 = ceres::Jet<double, kNz>;
  using Jet2 = ceres::Jet<Jet1, kNz>;
  using StateJet1 = ceres::Jet<double, kNx>;  // outputs depend on x only
  using StateJet2 = ceres::Jet<StateJet1, kNx>;

  JetRobot() = default;
  explicit JetRobot(Model model) : model_(std::move(model)) {}

  const Model& model() const { return model_; }

  std::string Name() const override { return Model::kName; }
  int NumStates() const override { return kNx; }
  int NumInputs() const override { return kNu; }
  int NumDisturbances() const override { return kNw; }
  int NumConfigurations() const override { return Model::kNq; }
  std::vector<std::string> StateNames() const override { return Model::StateNames(); }
  std::vector<std::string> InputNames() const override { return Model::InputNames(); }
  std::vector<std::string> DisturbanceNames() const override {
    return Model::DisturbanceNames();
  }

  std::vector<ParameterInfo> Parameters() const override {
    std::vector<ParameterInfo> out;
    for (const auto& p : Model::ParameterList()) {
      out.push_back({p.name, p.unit, p.description, model_.*(p.field)});
    }
    return out;
  }

  bool SetParameter(const std::string& name, double value, std::string* error) override {
    for (const auto& p : Model::ParameterList()) {
      if (name != p.name) continue;
      if (!std::isfinite(value) || (p.rule == kPositive && !(value > 0.0)) ||
          (p.rule == kNonNegative && !(value >= 0.0))) {
        if (error) {
          *error = "parameter '" + name + "' of robot '" + Name() + "' must be " +
                   (p.rule == kPositive      ? "positive"
                    : p.rule == kNonNegative ? "non-negative"
                                             : "finite") +
                   ", got " + std::to_string(value);
        }
        return false;
      }
      model_.*(p.field) = value;
      return true;
    }
    if (error) {
      std::string known;
      for (const auto& p : Model::ParameterList()) known += std::string(" ") + p.name;
      *error = "robot '" + Name() + "' has no parameter '" + name + "'; it has:" + known;
    }
    return false;
  }

  bool Dynamics(const double* x, const double* u, const double* w,
                double* xdot) const override {
    return model_.template Dynamics<double>(x, u, w, xdot) && detail::AllFinite(xdot, kNx);
  }

  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    if constexpr (detail::HasAnalyticJacobian<Model>::value) {
      return model_.Jacobian(x, u, w, xdot, jacobian) && detail::AllFinite(xdot, kNx) &&
             detail::AllFinite(jacobian, kNx * kNz);
    } else {
      Jet1 z[kNz > 0 ? kNz : 1];
      Seed(x, u, w, z);
      Jet1 f[kNx];
      if (!model_.template Dynamics<Jet1>(z, z + kNx, z + kNx + kNu, f)) return false;
      for (int i = 0; i < kNx; ++i) {
        xdot[i] = f[i].a;
        for (int j = 0; j < kNz; ++j) jacobian[i * kNz + j] = f[i].v[j];
      }
      return detail::AllFinite(xdot, kNx) && detail::AllFinite(jacobian, kNx * kNz);
    }
  }

  bool Hessian(const double* x, const double* u, const double* w, double* xdot,
               double* jacobian, double* hessian) const override {
    if constexpr (detail::HasAnalyticHessian<Model>::value) {
      return model_.Hessian(x, u, w, xdot, jacobian, hessian) &&
             detail::AllFinite(xdot, kNx) && detail::AllFinite(jacobian, kNx * kNz) &&
             detail::AllFinite(hessian, kNx * kNz * kNz);
    } else {
      // z = z0 + e_j s_j + e_k t_k: outer lanes s (first order), inner lanes t (first order),
      // the s_j t_k coefficient of f is d^2 f / dz_j dz_k.
      std::vector<Jet2> z(kNz > 0 ? kNz : 1);
      const double* parts[3] = {x, u, w};
      const int sizes[3] = {kNx, kNu, kNw};
      int j = 0;
      for (int b = 0; b < 3; ++b) {
        for (int e = 0; e < sizes[b]; ++e, ++j) {
          z[j] = Jet2(Jet1(parts[b][e], j), j);  // value lane j inside, outer lane j
        }
      }
      std::vector<Jet2> f(kNx);
      if (!model_.template Dynamics<Jet2>(z.data(), z.data() + kNx, z.data() + kNx + kNu,
                                          f.data())) {
        return false;
      }
      for (int i = 0; i < kNx; ++i) {
        xdot[i] = f[i].a.a;
        for (int a = 0; a < kNz; ++a) {
          jacobian[i * kNz + a] = f[i].v[a].a;
          for (int c = 0; c < kNz; ++c) hessian[(i * kNz + a) * kNz + c] = f[i].v[a].v[c];
        }
      }
      return detail::AllFinite(xdot, kNx) && detail::AllFinite(jacobian, kNx * kNz) &&
             detail::AllFinite(hessian, kNx * kNz * kNz);
    }
  }

  std::vector<OutputInfo> Outputs() const override {
    if constexpr (detail::HasOutputs<Model>::value) {
      return Model::OutputList();
    } else {
      return {};
    }
  }

  bool Output(int output, const double* x, double* y) const override {
    if constexpr (detail::HasOutputs<Model>::value) {
      const int m = OutputSize(output);
      return m > 0 && model_.template Output<double>(output, x, y) && detail::AllFinite(y, m);
    } else {
      return false;
    }
  }

  // d h / d x by Jet<double, nx>: lane j is x_j.
  bool OutputJacobian(int output, const double* x, double* y, double* jacobian) const override {
    if constexpr (detail::HasOutputs<Model>::value) {
      const int m = OutputSize(output);
      if (m <= 0) return false;
      StateJet1 z[kNx];
      for (int j = 0; j < kNx; ++j) z[j] = StateJet1(x[j], j);
      std::vector<StateJet1> h(m);
      if (!model_.template Output<StateJet1>(output, z, h.data())) return false;
      for (int i = 0; i < m; ++i) {
        y[i] = h[i].a;
        for (int j = 0; j < kNx; ++j) jacobian[i * kNx + j] = h[i].v[j];
      }
      return detail::AllFinite(y, m) && detail::AllFinite(jacobian, m * kNx);
    } else {
      return false;
    }
  }

  // d^2 h / d x_j d x_l by nested Jets, seeded as in Hessian() above.
  bool OutputHessian(int output, const double* x, double* y, double* jacobian,
                     double* hessian) const override {
    if constexpr (detail::HasOutputs<Model>::value) {
      const int m = OutputSize(output);
      if (m <= 0) return false;
      std::vector<StateJet2> z(kNx);
      for (int j = 0; j < kNx; ++j) z[j] = StateJet2(StateJet1(x[j], j), j);
      std::vector<StateJet2> h(m);
      if (!model_.template Output<StateJet2>(output, z.data(), h.data())) return false;
      for (int i = 0; i < m; ++i) {
        y[i] = h[i].a.a;
        for (int a = 0; a < kNx; ++a) {
          jacobian[i * kNx + a] = h[i].v[a].a;
          for (int c = 0; c < kNx; ++c) hessian[(i * kNx + a) * kNx + c] = h[i].v[a].v[c];
        }
      }
      return detail::AllFinite(y, m) && detail::AllFinite(jacobian, m * kNx) &&
             detail::AllFinite(hessian, m * kNx * kNx);
    } else {
      return false;
    }
  }

 private:
  // Components of output `output`, or 0 when there is no such output.
  static int OutputSize(int output) {
    if constexpr (detail::HasOutputs<Model>::value) {
      static const std::vector<OutputInfo> list = Model::OutputList();  // static: no parameters
      return output >= 0 && output < static_cast<int>(list.size()) ? list[output].size : 0;
    } else {
      return 0;
    }
  }

  static void Seed(const double* x, const double* u, const double* w, Jet1* z) {
    for (int i = 0; i < kNx; ++i) z[i] = Jet1(x[i], i);
    for (int i = 0; i < kNu; ++i) z[kNx + i] = Jet1(u[i], kNx + i);
    for (int i = 0; i < kNw; ++i) z[kNx + kNu + i] = Jet1(w[i], kNx + kNu + i);
  }

  Model model_;
};

}  // namespace sdk
}  // namespace dirtrel

// Registers `Model` (see the top of this file) as this plugin's robot, with its outputs (none
// without OutputList). Once per plugin, at namespace scope (outside any namespace).
#define DIRTREL_REGISTER_ROBOT(Model)                           \
  namespace dirtrel_registered_robot {                          \
  std::unique_ptr<::dirtrel::RobotModel> Create() {             \
    return std::make_unique<::dirtrel::sdk::JetRobot<Model>>(); \
  }                                                             \
  }                                                             \
  DIRTREL_EXPORT_ROBOT(dirtrel_registered_robot::Create)        \
  DIRTREL_EXPORT_ROBOT_OUTPUTS()

#endif  // DIRTREL_SDK_H_
