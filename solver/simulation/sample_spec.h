// SampleSpec: the parameter that dirtrel_simulate's sample mode draws per run
// (--sample_parameter=name:lo:hi, e.g. m:0.8:1.2), each run's value uniform in [lo, hi]
// (sample_mode.h).
//
//   SampleSpec spec = ParseSampleSpec("m:0.8:1.2", /*samples=*/25);   // spec.hi == 1.2
#ifndef DIRTREL_SOLVER_SIMULATION_SAMPLE_SPEC_H_
#define DIRTREL_SOLVER_SIMULATION_SAMPLE_SPEC_H_

#include <string>

namespace dirtrel {

// A parameter drawn uniformly per funnel sample, name:lo:hi.
struct SampleSpec {
  std::string parameter;  // empty: no parameter is sampled
  double lo = 0.0, hi = 0.0;
};

// `text` is name:lo:hi (e.g. m:0.8:1.2) or "" (no parameter sampled); `samples` is the sample
// count it goes with. @throws InputError for samples < 0, a malformed text, a bound that is not
// a finite number, hi < lo, or a sampled parameter without samples.
SampleSpec ParseSampleSpec(const std::string& text, int samples);

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_SIMULATION_SAMPLE_SPEC_H_
