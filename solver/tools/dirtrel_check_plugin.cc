// dirtrel_check_plugin: checks a robot plugin before the solver uses it.
//
//   dirtrel_check_plugin lib/dirtrel/robots/dirtrel_robot_acrobot.so [--samples=25] [--seed=S]
//
// Loads each plugin file given (the loader's own checks: a shared library, the two symbols,
// the ABI version), then runs the derivative check of the test suite (dirtrel/plugin_check.h):
// dimensions and names consistent, finite values, the first and second derivatives against
// central differences of the plugin's own dynamics, and prints a report with the worst error of
// each check, its tolerance and PASS or FAIL. A failed check names the output and the input,
// e.g. "d f[velocity] / d u[force]: analytic 1.5 vs numeric 1 at x = [...]".
//
// Exit codes: 0 every plugin passed; 1 a check failed; 2 bad input (no file given, a file that
// is missing or not a robot plugin, a bad flag).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gflags/gflags.h>

#include "common/join.h"
#include "dirtrel/plugin_check.h"
#include "dirtrel/robot_model.h"
#include "plugins/loader.h"

// The test suite's sample count and seed (tests/plugin_derivatives_test.cc), so that by default
// this tool checks the very points the tests check.
DEFINE_int32(samples, 25,
             "Random sample points (x, u, w); each is also checked at w = 0. Must be positive.");
DEFINE_uint32(seed, 20240611, "Seed of the sample points: the same seed, the same points.");
DEFINE_double(range, dirtrel::kPluginSampleRange,
              "Sample box: x and u entries uniform in [-range, range]. Must be finite, > 0.");
DEFINE_double(disturbance_range, dirtrel::kPluginDisturbanceRange,
              "Sample box: w entries uniform in [-range, range]. Must be finite, >= 0.");
DEFINE_string(model_file, "",
              "Hand the plugin this model file (a plugin that reads one, e.g. urdf); as `file:` "
              "in a problem file's robot: map.");
DEFINE_string(options, "",
              "Plugin options key=value,key=value (e.g. disturbance_frame=tip); as the other "
              "keys of a problem file's robot: map.");

namespace {

constexpr int kExitPass = 0;
constexpr int kExitFail = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage =
    "checks robot plugins: dimensions and names, finite values, first and second derivatives\n"
    "against central differences (the test suite's check)\n"
    "  dirtrel_check_plugin PATH... [--samples=N] [--seed=S] [--range=R] [--disturbance_range=R]\n"
    "                      [--model_file=FILE] [--options=key=value,...]\n"
    "exit codes: 0 pass, 1 a check failed, 2 bad input (missing file, not a plugin, bad flag)";

// The command line, read from the flags once, in main().
struct CheckSettings {
  int samples = 0;
  unsigned seed = 0;
  double range = 0.0, disturbance_range = 0.0;
  std::string model_file, options;  // --model_file, --options: the plugin's configuration
};

// "PASS"/"FAIL" and one row of the table of checks.
void Row(const char* check, bool pass, double error, double tolerance) {
  if (tolerance > 0) {
    std::printf("  %-38s %11.1e %11.1e   %s\n", check, error, tolerance, pass ? "PASS" : "FAIL");
  } else {
    std::printf("  %-38s %11s %11s   %s\n", check, "-", "-", pass ? "PASS" : "FAIL");
  }
}

// --model_file and --options as a RobotConfiguration. Throws PluginError on a malformed option.
dirtrel::RobotConfiguration Configuration(const std::string& model_file,
                                          const std::string& options) {
  dirtrel::RobotConfiguration c;
  c.model_file = model_file;
  std::string item;
  for (size_t begin = 0; begin <= options.size() && !options.empty();) {
    const size_t end = std::min(options.find(',', begin), options.size());
    item = options.substr(begin, end - begin);
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw dirtrel::PluginError("--options: '" + item + "' is not key=value; write e.g. "
                                 "--options=disturbance_frame=tip");
    }
    c.options[item.substr(0, eq)] = item.substr(eq + 1);
    begin = end + 1;
  }
  return c;
}

// Checks one plugin file and prints its report. Returns an exit code.
int CheckOne(const std::string& path, const CheckSettings& settings) {
  std::printf("dirtrel_check_plugin: %s\n", path.c_str());
  const std::shared_ptr<dirtrel::RobotModel> robot =
      dirtrel::LoadRobotFromFile(path, Configuration(settings.model_file, settings.options));
  const dirtrel::RobotModel& r = *robot;
  std::printf("  robot          %s (robot ABI version %d)\n", r.Name().c_str(),
              dirtrel::kRobotAbiVersion);
  std::printf("  dimensions     nx = %d, nu = %d, nw = %d, nq = %d\n", r.NumStates(), r.NumInputs(),
              r.NumDisturbances(), r.NumConfigurations());
  std::printf("  states         %s\n", dirtrel::Join(r.StateNames(), "(none)").c_str());
  std::printf("  inputs         %s\n", dirtrel::Join(r.InputNames(), "(none)").c_str());
  std::printf("  disturbances   %s\n", dirtrel::Join(r.DisturbanceNames(), "(none)").c_str());
  const std::vector<dirtrel::ParameterInfo> parameters = r.Parameters();
  std::printf("  parameters%s\n", parameters.empty() ? "     (none)" : "");
  for (const auto& p : parameters) {
    std::printf("    %-10s = %-10.6g %-8s %s\n", p.name.c_str(), p.value, p.unit.c_str(),
                p.description.c_str());
  }

  const std::shared_ptr<const dirtrel::RobotOutputs> outputs = dirtrel::RobotOutputsOf(robot);
  std::vector<std::string> output_names;
  if (outputs) {
    for (const auto& o : outputs->Outputs()) {
      output_names.push_back(o.name + " (" + std::to_string(o.size) + ", " + o.unit + ")");
    }
  }
  std::printf("  outputs        %s\n", dirtrel::Join(output_names, "(none)").c_str());

  const dirtrel::PluginCheckReport report =
      dirtrel::CheckPluginDerivatives(r, outputs.get(), settings.samples, settings.seed,
                                      settings.range, settings.disturbance_range);
  std::printf(
      "  sample points  %d: %d random (x, u, w) with seed %u, each also at w = 0;\n"
      "                 x, u entries in [-%g, %g], w entries in [-%g, %g]\n",
      report.points, settings.samples, settings.seed, settings.range, settings.range,
      settings.disturbance_range, settings.disturbance_range);
  std::printf("\n  %-38s %11s %11s   %s\n", "check", "worst error", "tolerance", "result");
  const int structure = report.structure_problems;
  const int evaluation = static_cast<int>(report.problems.size()) - structure;
  Row("structure (dimensions, names)", structure == 0, 0, 0);
  Row("evaluation (returns true, finite)", evaluation == 0, 0, 0);
  using dirtrel::kPluginConsistencyTolerance;
  using dirtrel::kPluginHessianTolerance;
  using dirtrel::kPluginJacobianTolerance;
  Row(report.outputs > 0 ? "xdot, y of every entry point agree"
                         : "xdot of Jacobian(), Hessian() = f",
      report.consistency_ok(), report.max_consistency_error, kPluginConsistencyTolerance);
  Row("Jacobian vs central differences", report.jacobian_ok(), report.max_jacobian_error,
      kPluginJacobianTolerance);
  Row("Hessian vs central differences", report.hessian_ok(), report.max_hessian_error,
      kPluginHessianTolerance);
  Row("Hessian symmetry", report.symmetry_ok(), report.max_symmetry_error,
      kPluginConsistencyTolerance);
  if (report.outputs > 0) {
    Row("output Jacobian vs central differences", report.output_jacobian_ok(),
        report.max_output_jacobian_error, kPluginJacobianTolerance);
    Row("output Hessian vs central differences", report.output_hessian_ok(),
        report.max_output_hessian_error, kPluginHessianTolerance);
  }
  std::printf("  (errors are relative: |analytic - reference| / max(1, |reference|))\n");

  if (report.ok()) {
    std::printf("PASS: %s (%s)\n\n", r.Name().c_str(), path.c_str());
    return kExitPass;
  }
  std::printf("\n");
  for (const auto& p : report.problems) std::printf("  problem: %s\n", p.c_str());
  struct Failed {
    bool failed;
    const char* check;
    const std::string& worst;
  };
  const Failed failed[] = {
      {!report.consistency_ok(), "values", report.worst_consistency},
      {!report.jacobian_ok(), "Jacobian", report.worst_jacobian},
      {!report.hessian_ok(), "Hessian", report.worst_hessian},
      {!report.symmetry_ok(), "symmetry", report.worst_symmetry},
      {!report.output_jacobian_ok(), "output Jacobian", report.worst_output_jacobian},
      {!report.output_hessian_ok(), "output Hessian", report.worst_output_hessian},
  };
  for (const Failed& f : failed) {
    if (f.failed) std::printf("  worst %s error: %s\n", f.check, f.worst.c_str());
  }
  // The advice follows what failed: structure, evaluation (false or NaN/inf), or derivatives.
  const bool derivatives_failed = !report.consistency_ok() || !report.jacobian_ok() ||
                                  !report.hessian_ok() || !report.symmetry_ok() ||
                                  !report.output_jacobian_ok() || !report.output_hessian_ok();
  std::string advice;
  if (structure > 0) {
    advice =
        "Fix the dimensions and names reported above (kNx, kNu, kNw, kNq and the name "
        "lists), rebuild, and run this check again";
  } else if (evaluation > 0 && !derivatives_failed) {
    // Narrowing the sample box needs no rebuild.
    advice =
        "Fix Dynamics() where it returns false or NaN/inf (the points above), rebuild, and "
        "run this check again; or, if those points lie outside where the robot is used, run "
        "it again with a narrower sample box (--range and --disturbance_range)";
  } else {
    advice = "Fix the derivative named above (or delete the analytic Jacobian/Hessian and let "
             "the SDK derive it with Jets)";
    if (evaluation > 0) advice += ", and Dynamics() where it returns false or NaN/inf (above)";
    advice += ", rebuild, and run this check again";
  }
  std::printf("FAIL: %s (%s). %s.\n\n", r.Name().c_str(), path.c_str(), advice.c_str());
  return kExitFail;
}

// Flags are set one by one through gflags::SetCommandLineOption, which reports an unknown flag
// or a bad value instead of exiting with gflags' own exit code 1 (which means "fail" here).
bool ParseArguments(int argc, char** argv, std::vector<std::string>* paths, bool* help) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() < 2 || arg[0] != '-') {
      paths->push_back(arg);
      continue;
    }
    const std::string flag = arg.substr(arg.find_first_not_of('-'));
    if (flag == "help" || flag == "h" || flag == "helpshort") {
      *help = true;
      continue;
    }
    const size_t eq = flag.find('=');
    const std::string name = flag.substr(0, eq);
    if (eq == std::string::npos) {
      std::fprintf(stderr, "error: flag '%s' needs a value: --%s=VALUE\n", arg.c_str(),
                   name.c_str());
      return false;
    }
    if (gflags::SetCommandLineOption(name.c_str(), flag.substr(eq + 1).c_str()).empty()) {
      std::fprintf(stderr,
                   "error: unknown flag or bad value '%s'. Flags: --samples=N, --seed=S, "
                   "--range=R, --disturbance_range=R, --model_file=FILE, --options=k=v,...\n",
                   arg.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(kUsage);
  std::vector<std::string> paths;
  bool help = false;
  if (!ParseArguments(argc, argv, &paths, &help)) return kExitBadInput;
  if (help) {
    std::printf("%s\n  --samples=N  %s (default 25)\n  --seed=S     %s (default 20240611)\n"
                "  --range=R    %s (default %g)\n  --disturbance_range=R  %s (default %g)\n",
                kUsage, "random sample points, each also at w = 0", "seed of the sample points",
                "x, u entries in [-R, R]", dirtrel::kPluginSampleRange,
                "w entries in [-R, R]", dirtrel::kPluginDisturbanceRange);
    return kExitPass;
  }
  if (paths.empty()) {
    std::fprintf(stderr, "error: no plugin file given.\n%s\n", kUsage);
    return kExitBadInput;
  }
  if (FLAGS_samples <= 0) {
    std::fprintf(stderr, "error: --samples=%d must be positive\n", FLAGS_samples);
    return kExitBadInput;
  }
  if (!std::isfinite(FLAGS_range) || !(FLAGS_range > 0.0) ||
      !std::isfinite(FLAGS_disturbance_range) || !(FLAGS_disturbance_range >= 0.0)) {
    std::fprintf(stderr, "error: --range=%g must be finite and > 0, --disturbance_range=%g finite "
                 "and >= 0\n", FLAGS_range, FLAGS_disturbance_range);
    return kExitBadInput;
  }
  CheckSettings settings;
  settings.samples = FLAGS_samples;
  settings.seed = FLAGS_seed;
  settings.range = FLAGS_range;
  settings.disturbance_range = FLAGS_disturbance_range;
  settings.model_file = FLAGS_model_file;
  settings.options = FLAGS_options;
  int exit_code = kExitPass;
  for (const auto& path : paths) {
    int code;
    try {
      code = CheckOne(path, settings);
    } catch (const dirtrel::PluginError& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "error: %s\n", e.what());
      code = kExitBadInput;
    }
    // Bad input outranks a failed check: the report of a file that did not load is missing.
    if (code == kExitBadInput || (code == kExitFail && exit_code == kExitPass)) exit_code = code;
  }
  return exit_code;
}
