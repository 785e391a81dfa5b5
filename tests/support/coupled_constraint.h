// Test support: a nonlinear, coupled constraint of three variables with a dense Jacobian, for
// the penalty decorators' chain-rule tests:
//
//   g(x) = [x0 x1 - 0.5;  1.5 - x0^2 - 0.3 x2;  exp(x1 / 2) - x2]
#ifndef DIRTREL_TESTS_SUPPORT_COUPLED_CONSTRAINT_H_
#define DIRTREL_TESTS_SUPPORT_COUPLED_CONSTRAINT_H_

#include <cmath>
#include <vector>

#include "dirtrel/constant.h"

namespace dirtrel {
namespace testing_support {

class CoupledConstraint {
 public:
  std::vector<int> ParameterBlockSizes() const { return {3}; }
  int NumResiduals() const { return 3; }
  template <typename T>
  bool operator()(T const* const* p, T* g) const {
    using sdk::Constant;
    using std::exp;
    const T* x = p[0];
    g[0] = x[0] * x[1] - Constant<T>(0.5);
    g[1] = Constant<T>(1.5) - x[0] * x[0] - Constant<T>(0.3) * x[2];
    g[2] = exp(Constant<T>(0.5) * x[1]) - x[2];
    return true;
  }
};

}  // namespace testing_support
}  // namespace dirtrel

#endif  // DIRTREL_TESTS_SUPPORT_COUPLED_CONSTRAINT_H_
