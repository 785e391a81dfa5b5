// VariableBlocksInResidualOrder: the column order of the projected LM must follow the problem,
// not the heap (parameter_order.h).
#include "solver/optimizer/parameter_order.h"

#include <array>
#include <memory>

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

namespace dirtrel {
namespace {

// r = a - b, for two scalar blocks.
struct Difference {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = a[0] - b[0];
    return true;
  }
};

std::unique_ptr<ceres::CostFunction> DifferenceCost() {
  return std::make_unique<ceres::AutoDiffCostFunction<Difference, 1, 1, 1>>(new Difference);
}

TEST(ParameterOrderTest, FollowsTheResidualsNotTheAddresses) {
  // values[3] has the highest address, values[0] the lowest; the residuals use them from the
  // top down, so address order (GetParameterBlocks) is the reverse of residual order.
  std::array<double, 4> values{0.0, 1.0, 2.0, 3.0};
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(options);
  std::array<std::unique_ptr<ceres::CostFunction>, 3> costs;
  for (int k = 0; k < 3; ++k) {
    costs[size_t(k)] = DifferenceCost();
    problem.AddResidualBlock(costs[size_t(k)].get(), nullptr, &values[size_t(3 - k)],
                             &values[size_t(2 - k)]);
  }
  problem.SetParameterBlockConstant(&values[1]);

  // (Ceres 2.1's GetParameterBlocks gives values[0], [1], [2], [3] here: the address order.)
  const std::vector<double*> order = VariableBlocksInResidualOrder(problem);
  // First use: values[3] and [2] (residual 0), [1] (residual 1, constant: left out), [0].
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0], &values[3]);
  EXPECT_EQ(order[1], &values[2]);
  EXPECT_EQ(order[2], &values[0]);
}

}  // namespace
}  // namespace dirtrel
