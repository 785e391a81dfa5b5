#include "dirtrel/plugin_check.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <sstream>

#include "common/format_number.h"

namespace dirtrel {
namespace {

// Names of the components, for messages: "f[theta]", "x[theta]", "u[torque]", "w[added_mass]".
// A names vector of the wrong length (reported as a problem) falls back to indices.
class Namer {
 public:
  explicit Namer(const RobotModel& robot)
      : nx_(robot.NumStates()),
        nu_(robot.NumInputs()),
        states_(robot.StateNames()),
        inputs_(robot.InputNames()),
        disturbances_(robot.DisturbanceNames()) {}

  std::string Output(int i) const { return "f[" + Pick(states_, i) + "]"; }
  // Component j of z = [x; u; w].
  std::string Input(int j) const {
    if (j < nx_) return "x[" + Pick(states_, j) + "]";
    if (j < nx_ + nu_) return "u[" + Pick(inputs_, j - nx_) + "]";
    return "w[" + Pick(disturbances_, j - nx_ - nu_) + "]";
  }

 private:
  static std::string Pick(const std::vector<std::string>& names, int i) {
    if (i < static_cast<int>(names.size()) && !names[i].empty()) return names[i];
    return "#" + std::to_string(i);
  }
  int nx_, nu_;
  std::vector<std::string> states_, inputs_, disturbances_;
};

bool AllFinite(const std::vector<double>& v) {
  for (double e : v) {
    if (!std::isfinite(e)) return false;
  }
  return true;
}

std::string Vector(const double* v, int n) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (int i = 0; i < n; ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

// Evaluations at one point z = [x; u; w].
struct Evaluation {
  std::vector<double> f, jf, jac, hf, hjac, hess;
  bool dynamics_ok = false, jacobian_ok = false, hessian_ok = false;
};

class Checker {
 public:
  Checker(const RobotModel& robot, const RobotOutputs* outputs, PluginCheckReport* report)
      : robot_(robot),
        outputs_(outputs),
        report_(report),
        namer_(robot),
        nx_(robot.NumStates()),
        nu_(robot.NumInputs()),
        nw_(robot.NumDisturbances()),
        nz_(nx_ + nu_ + nw_) {}

  // Returns false if the dimensions are unusable (nothing else can be checked).
  bool CheckStructure() {
    const RobotModel& r = robot_;
    if (r.Name().empty()) Problem("Name() is empty");
    const int most = kMaxRobotDimension;
    if (nx_ <= 0 || nu_ < 0 || nw_ < 0 || nx_ > most || nu_ > most || nw_ > most) {
      Problem("dimensions nx = " + std::to_string(nx_) + ", nu = " + std::to_string(nu_) +
              ", nw = " + std::to_string(nw_) + " are invalid (need 0 < nx <= " +
              std::to_string(most) + ", 0 <= nu, nw <= " + std::to_string(most) + ")");
      report_->structure_problems = static_cast<int>(report_->problems.size());
      return false;
    }
    CheckCount("StateNames()", r.StateNames().size(), nx_, "nx");
    CheckCount("InputNames()", r.InputNames().size(), nu_, "nu");
    CheckCount("DisturbanceNames()", r.DisturbanceNames().size(), nw_, "nw");
    const int nq = r.NumConfigurations();
    if (nq != 0 && 2 * nq != nx_) {
      Problem("NumConfigurations() = " + std::to_string(nq) +
              " must be 0 or nx / 2 = " + std::to_string(nx_) + " / 2");
    }
    // Names end up in messages, CSV headers and problem files: each must say which one it is.
    CheckNames("StateNames()", r.StateNames());
    CheckNames("InputNames()", r.InputNames());
    CheckNames("DisturbanceNames()", r.DisturbanceNames());
    std::vector<std::string> parameter_names;
    for (const ParameterInfo& p : r.Parameters()) {
      parameter_names.push_back(p.name);
      if (!std::isfinite(p.value)) {
        Problem("parameter '" + p.name + "' has the non-finite value " + FormatNumber(p.value));
      }
    }
    CheckNames("Parameters()", parameter_names);
    if (outputs_ != nullptr) {
      output_info_ = outputs_->Outputs();
      std::vector<std::string> output_names;
      for (const OutputInfo& o : output_info_) {
        output_names.push_back(o.name);
        if (o.size <= 0) {
          Problem("output '" + o.name + "' has size " + std::to_string(o.size) +
                  "; an output needs at least one component");
        }
      }
      CheckNames("Outputs()", output_names);
      report_->outputs = static_cast<int>(output_info_.size());
    }
    report_->structure_problems = static_cast<int>(report_->problems.size());
    return OutputSizesValid();  // outputs of size <= 0 cannot be evaluated
  }

  // Every output of the robot at the state x of z (outputs depend on x only).
  void CheckOutputs(const std::vector<double>& z) {
    if (outputs_ == nullptr) return;
    const std::string where = " at x = " + Vector(z.data(), nx_);
    for (int k = 0; k < static_cast<int>(output_info_.size()); ++k) CheckOutput(k, z, where);
  }

  // All checks at z = [x; u; w].
  void CheckPoint(const std::vector<double>& z) {
    ++report_->points;
    const std::string where = " at " + Where(z);
    Evaluation e;
    if (!Evaluate(z, &e, where)) return;

    // Values and Jacobians from the three entry points agree.
    for (int i = 0; i < nx_; ++i) {
      Consistency(e.jf[i], e.f[i], "xdot " + namer_.Output(i) + " of Jacobian() vs Dynamics()",
                  where);
      Consistency(e.hf[i], e.f[i], "xdot " + namer_.Output(i) + " of Hessian() vs Dynamics()",
                  where);
    }

    // Jacobian against central differences of Dynamics; Hessian against central differences
    // of Jacobian, both along z_k, at the steps h and h / 2. An entry off by more than its
    // tolerance counts only where the two differences agree better than they agree with the
    // analytic value: next to a singularity (a sqrt near its branch point, a NaN region's
    // edge) the dynamics change on a scale below h and the differences are not to be trusted.
    auto settled = [](double analytic, double numeric_h, double numeric_half, double tolerance) {
      const double err = RelativeError(analytic, numeric_half);
      return err <= tolerance || RelativeError(numeric_h, numeric_half) <= 0.5 * err ? err : 0.0;
    };
    for (int k = 0; k < nz_; ++k) {
      const double step = 1e-6 * std::max(1.0, std::abs(z[k]));
      // Index 0: +-step; 1: +-step / 2.
      std::vector<double> fp[2], fm[2], jp[2], jm[2];
      std::vector<double> scratch(nx_);
      const std::string moved =
          " (moving " + namer_.Input(k) + " by +-" + FormatNumber(step) + ")" + where;
      bool ok = true;
      for (int half = 0; half < 2 && ok; ++half) {
        const double d = half ? 0.5 * step : step;
        std::vector<double> zp = z, zm = z;
        zp[k] += d;
        zm[k] -= d;
        fp[half].assign(nx_, 0.0);
        fm[half].assign(nx_, 0.0);
        jp[half].assign(static_cast<size_t>(nx_) * nz_, 0.0);
        jm[half].assign(jp[half].size(), 0.0);
        if (!Call(&RobotModel::Dynamics, zp, fp[half]) ||
            !Call(&RobotModel::Dynamics, zm, fm[half]) || !AllFinite(fp[half]) ||
            !AllFinite(fm[half])) {
          Problem("Dynamics() failed or returned a non-finite value next to the sample point" +
                  moved);
          ok = false;
        } else if (!CallJacobian(zp, scratch, jp[half]) || !CallJacobian(zm, scratch, jm[half]) ||
                   !AllFinite(jp[half]) || !AllFinite(jm[half])) {
          Problem("Jacobian() failed or returned a non-finite value next to the sample point" +
                  moved);
          ok = false;
        }
      }
      if (!ok) continue;
      for (int i = 0; i < nx_; ++i) {
        // The Jacobians of both entry points (Jacobian() and Hessian()) are checked against
        // the numbers, so a message says which one is wrong.
        const double numeric_h = (fp[0][i] - fm[0][i]) / (2 * step);
        const double numeric = (fp[1][i] - fm[1][i]) / step;
        const size_t ik = static_cast<size_t>(i) * nz_ + k;
        for (const bool of_hessian : {false, true}) {
          const double analytic = of_hessian ? e.hjac[ik] : e.jac[ik];
          const double err = settled(analytic, numeric_h, numeric, kPluginJacobianTolerance);
          Record(err, kPluginJacobianTolerance, &report_->max_jacobian_error,
                 &report_->worst_jacobian, [&] {
                   return "d " + namer_.Output(i) + " / d " + namer_.Input(k) +
                          (of_hessian ? " (the Jacobian of Hessian())" : "") + ": analytic " +
                          FormatNumber(analytic) + " vs numeric " + FormatNumber(numeric) + where;
                 });
        }
        for (int j = 0; j < nz_; ++j) {
          const size_t ij = static_cast<size_t>(i) * nz_ + j;
          const double numeric2_h = (jp[0][ij] - jm[0][ij]) / (2 * step);
          const double numeric2 = (jp[1][ij] - jm[1][ij]) / step;
          const double analytic2 = e.hess[ij * nz_ + k];
          const double err2 = settled(analytic2, numeric2_h, numeric2, kPluginHessianTolerance);
          Record(err2, kPluginHessianTolerance, &report_->max_hessian_error,
                 &report_->worst_hessian, [&] {
                   return "d^2 " + namer_.Output(i) + " / d " + namer_.Input(j) + " d " +
                          namer_.Input(k) + ": analytic " + FormatNumber(analytic2) +
                          " vs numeric (central differences of the Jacobian) " +
                          FormatNumber(numeric2) + where;
                 });
        }
      }
    }

    // Symmetry of the Hessian in its last two indices.
    for (int i = 0; i < nx_; ++i) {
      for (int j = 0; j < nz_; ++j) {
        for (int k = j + 1; k < nz_; ++k) {
          const double hjk = e.hess[(static_cast<size_t>(i) * nz_ + j) * nz_ + k];
          const double hkj = e.hess[(static_cast<size_t>(i) * nz_ + k) * nz_ + j];
          const double err = RelativeError(hjk, hkj);
          Record(err, kPluginConsistencyTolerance, &report_->max_symmetry_error,
                 &report_->worst_symmetry, [&] {
                   return "Hessian not symmetric: d^2 " + namer_.Output(i) + " / d " +
                          namer_.Input(j) + " d " + namer_.Input(k) + " = " + FormatNumber(hjk) +
                          " but d^2 " + namer_.Output(i) + " / d " + namer_.Input(k) + " d " +
                          namer_.Input(j) + " = " + FormatNumber(hkj) + where;
                 });
        }
      }
    }
  }

  void CheckOutput(int k, const std::vector<double>& z, const std::string& where) {
    const OutputInfo& info = output_info_[k];
    const int m = info.size;
    const size_t nj = static_cast<size_t>(m) * nx_;
    std::vector<double> y(m), jy(m), hy(m), jac(nj), hjac(nj), hess(nj * nx_);
    const double* x = z.data();
    const bool ok = outputs_->Output(k, x, y.data()) && AllFinite(y);
    const bool jok =
        outputs_->OutputJacobian(k, x, jy.data(), jac.data()) && AllFinite(jy) && AllFinite(jac);
    const bool hok = outputs_->OutputHessian(k, x, hy.data(), hjac.data(), hess.data()) &&
                     AllFinite(hy) && AllFinite(hjac) && AllFinite(hess);
    const std::string name = "output '" + info.name + "'";
    if (!ok || !jok || !hok) {
      Problem(std::string(!ok    ? "Output()"
                          : !jok ? "OutputJacobian()"
                                 : "OutputHessian()") +
              " of " + name + " returned false or a non-finite value" + where);
      return;
    }
    auto component = [&](int i) { return info.name + "[" + std::to_string(i) + "]"; };
    for (int i = 0; i < m; ++i) {
      Consistency(jy[i], y[i], "y " + component(i) + " of OutputJacobian() vs Output()", where);
      Consistency(hy[i], y[i], "y " + component(i) + " of OutputHessian() vs Output()", where);
    }
    for (int l = 0; l < nx_; ++l) {
      const double step = 1e-6 * std::max(1.0, std::abs(z[l]));
      std::vector<double> xp(z.begin(), z.begin() + nx_), xm = xp;
      xp[l] += step;
      xm[l] -= step;
      std::vector<double> yp(m), ym(m), jp(nj), jm(nj), scratch(m);
      if (!outputs_->Output(k, xp.data(), yp.data()) ||
          !outputs_->Output(k, xm.data(), ym.data()) ||
          !outputs_->OutputJacobian(k, xp.data(), scratch.data(), jp.data()) ||
          !outputs_->OutputJacobian(k, xm.data(), scratch.data(), jm.data()) || !AllFinite(yp) ||
          !AllFinite(ym) || !AllFinite(jp) || !AllFinite(jm)) {
        Problem(name + " failed or returned a non-finite value next to the sample point (moving " +
                namer_.Input(l) + " by +-" + FormatNumber(step) + ")" + where);
        continue;
      }
      for (int i = 0; i < m; ++i) {
        const double numeric = (yp[i] - ym[i]) / (2 * step);
        const size_t il = static_cast<size_t>(i) * nx_ + l;
        for (const bool of_hessian : {false, true}) {
          const double analytic = of_hessian ? hjac[il] : jac[il];
          Record(RelativeError(analytic, numeric), kPluginJacobianTolerance,
                 &report_->max_output_jacobian_error, &report_->worst_output_jacobian, [&] {
                   return "d " + component(i) + " / d " + namer_.Input(l) +
                          (of_hessian ? " (the Jacobian of OutputHessian())" : "") + ": analytic " +
                          FormatNumber(analytic) + " vs numeric " + FormatNumber(numeric) + where;
                 });
        }
        for (int j = 0; j < nx_; ++j) {
          const size_t ij = static_cast<size_t>(i) * nx_ + j;
          const double numeric2 = (jp[ij] - jm[ij]) / (2 * step);
          const double analytic2 = hess[ij * nx_ + l];
          Record(RelativeError(analytic2, numeric2), kPluginHessianTolerance,
                 &report_->max_output_hessian_error, &report_->worst_output_hessian, [&] {
                   return "d^2 " + component(i) + " / d " + namer_.Input(j) + " d " +
                          namer_.Input(l) + ": analytic " + FormatNumber(analytic2) +
                          " vs numeric (central differences of OutputJacobian()) " +
                          FormatNumber(numeric2) + where;
                 });
        }
      }
    }
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < nx_; ++j) {
        for (int l = j + 1; l < nx_; ++l) {
          const double hjl = hess[(static_cast<size_t>(i) * nx_ + j) * nx_ + l];
          const double hlj = hess[(static_cast<size_t>(i) * nx_ + l) * nx_ + j];
          Record(RelativeError(hjl, hlj), kPluginConsistencyTolerance, &report_->max_symmetry_error,
                 &report_->worst_symmetry, [&] {
                   return "output Hessian not symmetric: d^2 " + component(i) + " / d " +
                          namer_.Input(j) + " d " + namer_.Input(l) + " = " + FormatNumber(hjl) +
                          " but swapped " + FormatNumber(hlj) + where;
                 });
        }
      }
    }
  }

  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int nw() const { return nw_; }

 private:
  using DynamicsFn = bool (RobotModel::*)(const double*, const double*, const double*,
                                          double*) const;

  static double RelativeError(double analytic, double reference) {
    const double err = std::abs(analytic - reference) / std::max(1.0, std::abs(reference));
    return std::isnan(err) ? std::numeric_limits<double>::infinity() : err;
  }

  std::string Where(const std::vector<double>& z) const {
    return "x = " + Vector(z.data(), nx_) + ", u = " + Vector(z.data() + nx_, nu_) +
           ", w = " + Vector(z.data() + nx_ + nu_, nw_);
  }

  void Problem(const std::string& message) {
    // A failed evaluation at many points would repeat itself; keep the first few.
    if (report_->problems.size() < 20) report_->problems.push_back(message);
  }

  void CheckCount(const char* what, size_t count, int expected, const char* dim) {
    if (static_cast<int>(count) != expected) {
      Problem(std::string(what) + " has " + std::to_string(count) + " entries but " + dim + " = " +
              std::to_string(expected));
    }
  }

  // Records the relative error `err` of one comparison in the check whose worst error is
  // *max (message *worst_message) and tolerance `tolerance`, and in the overall worst. The
  // message is built only when it is needed.
  void CheckNames(const char* what, const std::vector<std::string>& names) {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty())
        Problem(std::string(what) + " entry " + std::to_string(i) + " is empty");
      for (size_t j = 0; j < i; ++j) {
        if (!names[i].empty() && names[i] == names[j]) {
          Problem(std::string(what) + " has '" + names[i] + "' twice (entries " +
                  std::to_string(j) + " and " + std::to_string(i) + ")");
          break;
        }
      }
    }
  }

  template <typename Message>
  void Record(double err, double tolerance, double* max, std::string* worst_message,
              const Message& message) {
    if (std::isnan(err)) err = std::numeric_limits<double>::infinity();
    const double ratio = err / tolerance;
    const bool check_worst = err > *max;
    const bool overall_worst = ratio > report_->worst_ratio;
    if (!check_worst && !overall_worst) return;
    const std::string text = message();
    if (check_worst) {
      *max = err;
      *worst_message = text;
    }
    if (overall_worst) {
      report_->worst_ratio = ratio;
      report_->worst = text;
    }
  }

  void Consistency(double value, double reference, const std::string& what,
                   const std::string& where) {
    const double err = RelativeError(value, reference);
    Record(err, kPluginConsistencyTolerance, &report_->max_consistency_error,
           &report_->worst_consistency, [&] {
             return what + ": " + FormatNumber(value) + " vs " + FormatNumber(reference) + where;
           });
  }

  bool Call(DynamicsFn fn, const std::vector<double>& z, std::vector<double>& f) const {
    return (robot_.*fn)(z.data(), z.data() + nx_, z.data() + nx_ + nu_, f.data());
  }
  bool CallJacobian(const std::vector<double>& z, std::vector<double>& f,
                    std::vector<double>& jac) const {
    return robot_.Jacobian(z.data(), z.data() + nx_, z.data() + nx_ + nu_, f.data(), jac.data());
  }

  bool Evaluate(const std::vector<double>& z, Evaluation* e, const std::string& where) {
    const size_t nj = static_cast<size_t>(nx_) * nz_;
    e->f.assign(nx_, 0.0);
    e->jf.assign(nx_, 0.0);
    e->hf.assign(nx_, 0.0);
    e->jac.assign(nj, 0.0);
    e->hjac.assign(nj, 0.0);
    e->hess.assign(nj * nz_, 0.0);
    const double* x = z.data();
    const double* u = x + nx_;
    const double* w = u + nu_;
    e->dynamics_ok = robot_.Dynamics(x, u, w, e->f.data());
    e->jacobian_ok = robot_.Jacobian(x, u, w, e->jf.data(), e->jac.data());
    e->hessian_ok = robot_.Hessian(x, u, w, e->hf.data(), e->hjac.data(), e->hess.data());
    bool ok = true;
    if (!e->dynamics_ok || !AllFinite(e->f)) {
      // The SDK turns a non-finite xdot into `false`; the NaN or inf is still in xdot, so
      // name the output rather than report a bare false.
      std::string what = e->dynamics_ok ? "returned a non-finite xdot " + Vector(e->f.data(), nx_)
                                        : "returned false";
      for (int i = 0; i < nx_; ++i) {
        if (!std::isfinite(e->f[i])) {
          const std::string value = std::isnan(e->f[i]) ? "nan" : e->f[i] > 0 ? "inf" : "-inf";
          what = "gave a non-finite output: " + namer_.Output(i) + " = " + value +
                 " (NaN or inf in the dynamics: a sqrt, log or division outside its domain?)";
          break;
        }
      }
      Problem("Dynamics() " + what + where);
      ok = false;
    }
    if (!e->jacobian_ok || !AllFinite(e->jf) || !AllFinite(e->jac)) {
      Problem("Jacobian() " +
              std::string(e->jacobian_ok ? "returned a non-finite value" : "returned false") +
              where);
      ok = false;
    }
    if (!e->hessian_ok || !AllFinite(e->hf) || !AllFinite(e->hjac) || !AllFinite(e->hess)) {
      Problem("Hessian() " +
              std::string(e->hessian_ok ? "returned a non-finite value" : "returned false") +
              where);
      ok = false;
    }
    return ok;
  }

  // The outputs can be evaluated only when every size is positive.
  bool OutputSizesValid() const {
    for (const OutputInfo& o : output_info_) {
      if (o.size <= 0) return false;
    }
    return true;
  }

  const RobotModel& robot_;
  const RobotOutputs* outputs_;
  std::vector<OutputInfo> output_info_;
  PluginCheckReport* report_;
  Namer namer_;
  const int nx_, nu_, nw_, nz_;
};

}  // namespace

std::string PluginCheckReport::Summary() const {
  std::ostringstream s;
  s << "robot '" << robot << "': " << (ok() ? "OK" : "FAILED") << " at " << points
    << " points; max relative errors: Jacobian " << max_jacobian_error << " (tolerance "
    << kPluginJacobianTolerance << "), Hessian " << max_hessian_error << " (tolerance "
    << kPluginHessianTolerance << "), symmetry " << max_symmetry_error << ", consistency "
    << max_consistency_error << " (tolerance " << kPluginConsistencyTolerance << ")";
  if (outputs > 0) {
    s << "; " << outputs << " outputs: Jacobian " << max_output_jacobian_error << ", Hessian "
      << max_output_hessian_error;
  }
  if (!worst.empty()) s << "\n  worst: " << worst;
  for (const auto& p : problems) s << "\n  problem: " << p;
  return s.str();
}

PluginCheckReport CheckPluginDerivatives(const RobotModel& robot, int samples, unsigned seed,
                                         double range, double disturbance_range) {
  return CheckPluginDerivatives(robot, nullptr, samples, seed, range, disturbance_range);
}

PluginCheckReport CheckPluginDerivatives(const RobotModel& robot, const RobotOutputs* outputs,
                                         int samples, unsigned seed, double range,
                                         double disturbance_range) {
  PluginCheckReport report;
  report.robot = robot.Name();
  Checker checker(robot, outputs, &report);
  if (!checker.CheckStructure()) return report;
  const int nx = checker.nx(), nu = checker.nu(), nw = checker.nw();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> entry(-range, range);
  std::uniform_real_distribution<double> disturbance(-disturbance_range, disturbance_range);
  for (int s = 0; s < samples; ++s) {
    std::vector<double> z(nx + nu + nw);
    for (int j = 0; j < nx + nu + nw; ++j) z[j] = j < nx + nu ? entry(rng) : disturbance(rng);
    checker.CheckPoint(z);
    checker.CheckOutputs(z);
    std::fill(z.begin() + nx + nu, z.end(), 0.0);
    checker.CheckPoint(z);
  }
  if (samples <= 0) report.problems.push_back("no sample points requested");
  return report;
}

PluginCheckReport CheckPluginDerivativesAt(const RobotModel& robot,
                                           const std::vector<std::vector<double>>& points) {
  PluginCheckReport report;
  report.robot = robot.Name();
  Checker checker(robot, nullptr, &report);  // the dynamics only
  if (!checker.CheckStructure()) return report;
  const size_t nz = static_cast<size_t>(checker.nx() + checker.nu() + checker.nw());
  for (size_t p = 0; p < points.size(); ++p) {
    if (points[p].size() != nz) {
      report.problems.push_back("point " + std::to_string(p) + " has " +
                                std::to_string(points[p].size()) +
                                " entries, not nx + nu + nw = " + std::to_string(nz));
      continue;
    }
    checker.CheckPoint(points[p]);
  }
  if (points.empty()) report.problems.push_back("no points given");
  return report;
}

}  // namespace dirtrel
