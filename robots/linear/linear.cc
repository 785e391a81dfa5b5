// Linear test system x' = A x + B u + G w, for known-answer tests (written against the raw
// RobotModel ABI with analytic derivatives, to show a plugin that does not use the Jet SDK).
//
// Parameters, applied in the order given:
//   nx, nu, nw     dimensions, at most kMaxRobotDimension (resizing keeps the overlapping
//                  entries, new entries are 0)
//   nq             configuration count: 0, or nx / 2 when x = [q; qdot]
//   A[i,j], B[i,j], G[i,j]   matrix entries (0-based indices)
// Default: the double integrator, A = [0 1; 0 0], B = G = [0; 1], nq = 1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "dirtrel/plugin_exports.h"
#include "dirtrel/robot_model.h"

namespace dirtrel_robots {

class LinearSystem final : public dirtrel::RobotModel {
 public:
  LinearSystem() {
    Resize(2, 1, 1);
    a_[1] = 1.0;     // A[0,1]
    b_[1] = 1.0;     // B[1,0]
    g_[1] = 1.0;     // G[1,0]
    nq_ = 1;
  }

  std::string Name() const override { return "linear"; }
  int NumStates() const override { return nx_; }
  int NumInputs() const override { return nu_; }
  int NumDisturbances() const override { return nw_; }
  int NumConfigurations() const override { return nq_; }

  std::vector<std::string> StateNames() const override { return Names("x", nx_); }
  std::vector<std::string> InputNames() const override { return Names("u", nu_); }
  std::vector<std::string> DisturbanceNames() const override { return Names("w", nw_); }

  std::vector<dirtrel::ParameterInfo> Parameters() const override {
    std::vector<dirtrel::ParameterInfo> out = {
        {"nx", "1", "number of states", double(nx_)},
        {"nu", "1", "number of inputs", double(nu_)},
        {"nw", "1", "number of disturbances", double(nw_)},
        {"nq", "1", "number of configurations (0 or nx/2)", double(nq_)}};
    AppendMatrix("A", "1/s", a_, nx_, nx_, &out);
    AppendMatrix("B", "input units", b_, nx_, nu_, &out);
    AppendMatrix("G", "disturbance units", g_, nx_, nw_, &out);
    return out;
  }

  bool SetParameter(const std::string& name, double value, std::string* error) override {
    if (!std::isfinite(value)) return Fail(error, "parameter '" + name + "' must be finite");
    if (name == "nx" || name == "nu" || name == "nw" || name == "nq") {
      // At most kMaxRobotDimension, checked before the cast and before A, B, G are resized.
      if (value != std::floor(value) || value < (name == "nx" ? 1 : 0) ||
          value > dirtrel::kMaxRobotDimension) {
        return Fail(error, "parameter '" + name + "' of robot 'linear' must be a " +
                               (name == "nx" ? "positive" : "non-negative") +
                               " integer of at most " +
                               std::to_string(dirtrel::kMaxRobotDimension));
      }
      const int n = static_cast<int>(value);
      if (name == "nq") {
        if (n != 0 && 2 * n != nx_) {
          return Fail(error, "parameter 'nq' of robot 'linear' must be 0 or nx/2 = " +
                                 std::to_string(nx_ / 2.0));
        }
        nq_ = n;
        return true;
      }
      Resize(name == "nx" ? n : nx_, name == "nu" ? n : nu_, name == "nw" ? n : nw_);
      if (nq_ != 0 && 2 * nq_ != nx_) nq_ = 0;
      return true;
    }
    char matrix = 0;
    int i = -1, j = -1;
    char tail = 0;
    if (std::sscanf(name.c_str(), "%c[%d,%d]%c", &matrix, &i, &j, &tail) == 3 &&
        (matrix == 'A' || matrix == 'B' || matrix == 'G')) {
      const int cols = matrix == 'A' ? nx_ : (matrix == 'B' ? nu_ : nw_);
      std::vector<double>& m = matrix == 'A' ? a_ : (matrix == 'B' ? b_ : g_);
      if (i < 0 || i >= nx_ || j < 0 || j >= cols) {
        return Fail(error, "parameter '" + name + "' of robot 'linear' is out of range: " +
                               std::string(1, matrix) + " is " + std::to_string(nx_) + " x " +
                               std::to_string(cols) + " (set nx, nu, nw first)");
      }
      m[i * cols + j] = value;
      return true;
    }
    return Fail(error, "robot 'linear' has no parameter '" + name +
                           "'; it has nx, nu, nw, nq and the entries A[i,j], B[i,j], G[i,j]");
  }

  bool Dynamics(const double* x, const double* u, const double* w,
                double* xdot) const override {
    for (int i = 0; i < nx_; ++i) {
      double s = 0.0;
      for (int j = 0; j < nx_; ++j) s += a_[i * nx_ + j] * x[j];
      for (int j = 0; j < nu_; ++j) s += b_[i * nu_ + j] * u[j];
      for (int j = 0; j < nw_; ++j) s += g_[i * nw_ + j] * w[j];
      xdot[i] = s;
    }
    return true;
  }

  bool Jacobian(const double* x, const double* u, const double* w, double* xdot,
                double* jacobian) const override {
    Dynamics(x, u, w, xdot);
    const int nz = nx_ + nu_ + nw_;
    for (int i = 0; i < nx_; ++i) {
      double* row = jacobian + i * nz;
      for (int j = 0; j < nx_; ++j) row[j] = a_[i * nx_ + j];
      for (int j = 0; j < nu_; ++j) row[nx_ + j] = b_[i * nu_ + j];
      for (int j = 0; j < nw_; ++j) row[nx_ + nu_ + j] = g_[i * nw_ + j];
    }
    return true;
  }

  bool Hessian(const double* x, const double* u, const double* w, double* xdot,
               double* jacobian, double* hessian) const override {
    Jacobian(x, u, w, xdot, jacobian);
    const int nz = nx_ + nu_ + nw_;
    for (int k = 0; k < nx_ * nz * nz; ++k) hessian[k] = 0.0;  // f is linear
    return true;
  }

 private:
  static bool Fail(std::string* error, const std::string& message) {
    if (error) *error = message;
    return false;
  }

  static std::vector<std::string> Names(const char* prefix, int n) {
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i) out.push_back(prefix + std::to_string(i));
    return out;
  }

  static void AppendMatrix(const char* name, const char* unit, const std::vector<double>& m,
                           int rows, int cols, std::vector<dirtrel::ParameterInfo>* out) {
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        out->push_back({std::string(name) + "[" + std::to_string(i) + "," +
                            std::to_string(j) + "]",
                        unit, std::string("entry of ") + name, m[i * cols + j]});
      }
    }
  }

  static std::vector<double> Resized(const std::vector<double>& m, int old_rows, int old_cols,
                                     int rows, int cols) {
    std::vector<double> out(static_cast<size_t>(rows) * cols, 0.0);
    for (int i = 0; i < std::min(rows, old_rows); ++i) {
      for (int j = 0; j < std::min(cols, old_cols); ++j) out[i * cols + j] = m[i * old_cols + j];
    }
    return out;
  }

  void Resize(int nx, int nu, int nw) {
    a_ = Resized(a_, nx_, nx_, nx, nx);
    b_ = Resized(b_, nx_, nu_, nx, nu);
    g_ = Resized(g_, nx_, nw_, nx, nw);
    nx_ = nx;
    nu_ = nu;
    nw_ = nw;
  }

  int nx_ = 0, nu_ = 0, nw_ = 0, nq_ = 0;
  std::vector<double> a_, b_, g_;  // row-major nx x nx, nx x nu, nx x nw
};

std::unique_ptr<dirtrel::RobotModel> CreateLinearSystem() {
  return std::make_unique<LinearSystem>();
}

}  // namespace dirtrel_robots

DIRTREL_EXPORT_ROBOT(dirtrel_robots::CreateLinearSystem)
