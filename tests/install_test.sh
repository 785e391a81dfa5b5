#!/usr/bin/env bash
# The out-of-tree plugin workflow of docs/robot_plugins.md, end to end, against a copy of dirtrel
# installed into a temporary prefix:
#
#   1. cmake --install BUILD --prefix P: programs, shipped robots, headers, package config
#   2. configure and build robots/acrobot (copied out of the repository) with
#      -DCMAKE_PREFIX_PATH=P: find_package(dirtrel) + dirtrel_add_robot_plugin()
#   3. the plugin links no Ceres and exports the two entry points
#   4. P/bin/dirtrel_check_plugin on it passes, also as the acrobot project's own ctest; a
#      small project links dirtrel::plugin_check and runs the check on a robot of its own
#   5. P/bin/dirtrel_solve solves robots/acrobot/acrobot.yaml (DIRTRAN swing-up) with
#      --robot_path, then by name through $DIRTREL_ROBOT_PATH, and --list_robots shows it
#   6. cmake --install of the acrobot into P: the installed solver finds it by name, no flags
#
# Usage: install_test.sh BUILD_DIR SOURCE_DIR [CXX_COMPILER [CMAKE [CTEST]]]
# No network; about 20 s on 2 cores (one translation unit, -j2, Release).
set -euo pipefail

build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
cxx=${3:-c++}
cmake_bin=${4:-cmake}
ctest_bin=${5:-ctest}

work=$(mktemp -d "${TMPDIR:-/tmp}/dirtrel_install_test.XXXXXX")
cleanup() { rm -rf "$work"; }
trap cleanup EXIT
prefix=$work/prefix
log=$work/log.txt
unset DIRTREL_ROBOT_PATH

step() { echo "--- $*"; }
fail() {
  echo "FAIL: $*" >&2
  if [[ -s $log ]]; then
    echo "--- output of the last command:" >&2
    tail -n 60 "$log" >&2
  fi
  exit 1
}
# run CMD...: runs it with its output in $log; fails the test if it fails.
run() { "$@" >"$log" 2>&1 || fail "exit code $? from: $*"; }
expect_in_log() { grep -qF -- "$1" "$log" || fail "expected '$1' in the output of the last command"; }
expect_file() { [[ -f $1 ]] || fail "expected the installed file $1"; }

step "install $build_dir into $prefix"
run "$cmake_bin" --install "$build_dir" --prefix "$prefix"
for f in bin/dirtrel_solve bin/dirtrel_check_plugin include/dirtrel/robot_model.h \
         include/dirtrel/sdk.h include/dirtrel/plugin_exports.h include/dirtrel/constant.h \
         include/dirtrel/plugin_check.h share/dirtrel/problems/pendulum.yaml; do
  expect_file "$prefix/$f"
done
[[ -n $(find "$prefix" -name libdirtrel_plugin_check.a) ]] ||
  fail "the derivative check's library libdirtrel_plugin_check.a was not installed"
for robot in pendulum cartpole linear; do
  expect_file "$prefix/lib/dirtrel/robots/dirtrel_robot_$robot.so"
done
config=$(find "$prefix" -name dirtrelConfig.cmake | head -n 1)
[[ -n $config ]] || fail "no dirtrelConfig.cmake under $prefix"
expect_file "$(dirname "$config")/DirtrelPlugin.cmake"
# The test plugins are not part of the product.
[[ ! -e $prefix/lib/dirtrel/robots/dirtrel_robot_wrong_derivative.so ]] ||
  fail "a test plugin was installed"

step "build the acrobot out of tree against $prefix"
# A copy outside the repository: nothing may reach back into the source tree.
cp -r "$source_dir/robots/acrobot" "$work/acrobot"
cp "$source_dir/robots/acrobot/acrobot.yaml" "$work/acrobot.yaml"
run "$cmake_bin" -S "$work/acrobot" -B "$work/build-acrobot" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
grep -q "^dirtrel_DIR:PATH=$prefix/" "$work/build-acrobot/CMakeCache.txt" ||
  fail "find_package(dirtrel) did not use the installed copy in $prefix"
run "$cmake_bin" --build "$work/build-acrobot" -j2
plugin=$work/build-acrobot/dirtrel_robot_acrobot.so
[[ -f $plugin ]] || fail "the build did not produce $plugin"

step "the plugin links no Ceres and exports the plugin ABI"
if command -v readelf >/dev/null; then
  run readelf -d "$plugin"
  if grep -qiE "NEEDED.*(ceres|glog|gflags|cholmod)" "$log"; then
    fail "the plugin links Ceres or its dependencies"
  fi
fi
if command -v nm >/dev/null; then
  run nm -D --defined-only "$plugin"
  expect_in_log dirtrel_create_robot
  expect_in_log dirtrel_robot_abi_version
fi

step "dirtrel_check_plugin on the acrobot"
run "$prefix/bin/dirtrel_check_plugin" "$plugin"
expect_in_log "robot          acrobot (robot ABI version 1)"
expect_in_log "nx = 4, nu = 1, nw = 1, nq = 2"
expect_in_log "PASS: acrobot"
step "the acrobot project's own test (dirtrel::dirtrel_check_plugin)"
(cd "$work/build-acrobot" && run "$ctest_bin" --output-on-failure)
expect_in_log "100% tests passed"

step "a robot author's own test linking dirtrel::plugin_check (dirtrel/plugin_check.h)"
mkdir -p "$work/own-test"
cat >"$work/own-test/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(own_check LANGUAGES CXX)
find_package(dirtrel 0.1 REQUIRED)
add_executable(own_check own_check.cc)
target_compile_features(own_check PRIVATE cxx_std_17)
target_link_libraries(own_check PRIVATE dirtrel::plugin_check)
CMAKE
cat >"$work/own-test/own_check.cc" <<'CC'
// A damped point mass, x = [p, v], through the SDK and the installed derivative check.
#include <cstdio>
#include <string>
#include <vector>

#include "dirtrel/plugin_check.h"
#include "dirtrel/sdk.h"

struct Mass {
  static constexpr const char* kName = "mass";
  static constexpr int kNx = 2, kNu = 1, kNw = 1, kNq = 1;
  static std::vector<std::string> StateNames() { return {"p", "v"}; }
  static std::vector<std::string> InputNames() { return {"force"}; }
  static std::vector<std::string> DisturbanceNames() { return {"push"}; }
  static std::vector<dirtrel::sdk::Parameter<Mass>> ParameterList() { return {}; }
  template <typename T>
  bool Dynamics(const T* x, const T* u, const T* w, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0] + w[0] - dirtrel::sdk::Constant<T>(0.1) * x[1] * x[1];
    return true;
  }
};

int main() {
  dirtrel::sdk::JetRobot<Mass> robot;
  const dirtrel::PluginCheckReport report = dirtrel::CheckPluginDerivatives(robot, 5, 1);
  std::printf("%s\n", report.Summary().c_str());
  return report.ok() ? 0 : 1;
}
CC
run "$cmake_bin" -S "$work/own-test" -B "$work/build-own-test" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
run "$cmake_bin" --build "$work/build-own-test" -j2
run "$work/build-own-test/own_check"
expect_in_log "robot 'mass': OK at 10 points"

step "solve the acrobot swing-up with --robot_path"
run "$prefix/bin/dirtrel_solve" --problem="$work/acrobot.yaml" --robot_path="$plugin" \
  --out="$work/out-path" --noplot
expect_in_log "dirtrel_solve: acrobot (nx 4, nu 1, nw 1), dirtran, midpoint"
expect_in_log "summary: converged"
grep -q '"converged": true' "$work/out-path/solution.json" || fail "solution.json: not converged"
grep -q '"robot": "acrobot"' "$work/out-path/solution.json" || fail "solution.json: robot"

step "solve it by name through \$DIRTREL_ROBOT_PATH"
DIRTREL_ROBOT_PATH="$work/build-acrobot" run "$prefix/bin/dirtrel_solve" \
  --problem="$work/acrobot.yaml" --out="$work/out-env" --noplot
expect_in_log "summary: converged"

step "--list_robots of the installed solver"
DIRTREL_ROBOT_PATH="$work/build-acrobot" run "$prefix/bin/dirtrel_solve" --list_robots
expect_in_log "acrobot (nx 4, nu 1, nw 1)"
expect_in_log "  file          $plugin"
expect_in_log "  states        theta1, theta2, theta1dot, theta2dot"
expect_in_log "    I2         = 1.33       kg m^2"
expect_in_log "pendulum (nx 2, nu 1, nw 1)"
expect_in_log "  file          $prefix/lib/dirtrel/robots/dirtrel_robot_pendulum.so"

step "install the acrobot next to the shipped robots; solve by name without flags"
run "$cmake_bin" --install "$work/build-acrobot" --prefix "$prefix"
expect_file "$prefix/lib/dirtrel/robots/dirtrel_robot_acrobot.so"
run "$prefix/bin/dirtrel_solve" --problem="$work/acrobot.yaml" --out="$work/out-installed" \
  --noplot
expect_in_log "summary: converged"

echo "PASS: install, out-of-tree acrobot, check, solve"
