// The shared output loop.
#include "sim/run/output_march.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/format.h"
#include "sim/model/scene_model.h"

namespace flexstress::sim {

Eigen::VectorXd OutputTimes(double t_end_s, double output_step_s) {
  // The scene reader refuses more than kMaxOutputSteps with the keys; this guards the conversion
  // to long (undefined for 1e300 / 1e-3) for any other caller.
  const double count = std::floor(t_end_s / output_step_s + 1e-9) + 1;
  if (!(count >= 1 && count <= kMaxOutputSteps)) {
    throw InputError("t_end_s = " + FormatNumber(t_end_s) + " s with output_step_s = " + FormatNumber(output_step_s) +
                     " s gives " + FormatNumber(count, "%.3g") + " output steps; expected 1 to " +
                     FormatNumber(kMaxOutputSteps, "%.0e"));
  }
  const long n_out = static_cast<long>(count);
  Eigen::VectorXd times(n_out);
  for (long k = 0; k < n_out; ++k) times[k] = static_cast<double>(k) * output_step_s;
  return times;
}

void MarchOutputs(const Eigen::VectorXd& times, const std::vector<double>& breaks,
                  const std::function<void(double, double)>& advance, const std::function<void(double)>& restart,
                  const std::function<void(long, double)>& output) {
  // Times within rounding of each other are one time: an output k dt and a breakpoint written as
  // the same decimal differ by an ulp (26 * 0.0005 = 0.013000000000000001 against 0.013), and
  // integrating across that gap made IDA refuse ("tout too close to t0").
  auto apart = [](double later, double earlier) {
    return later - earlier > 1e-12 * std::max(1.0, std::max(std::abs(later), std::abs(earlier)));
  };
  double t_now = times.size() ? times[0] : 0.0;
  size_t next_break = 0;
  for (long k = 0; k < times.size(); ++k) {
    const double t_out = times[k];
    // Cross every breakpoint before this output (or at it, up to rounding): stop exactly on it,
    // then restart.
    while (next_break < breaks.size() && !apart(breaks[next_break], t_out)) {
      const double tb = breaks[next_break++];
      if (apart(tb, t_now)) {
        advance(tb, tb);
        t_now = tb;
      }
      restart(tb);
      t_now = std::max(t_now, tb);
    }
    if (apart(t_out, t_now)) {
      // After the last breakpoint the stop time is the end of the run: SUNDIALS 6.4 keeps a stop
      // time that was reached across IDAReInit, and an old one behind t makes IDASolve refuse.
      const double stop = next_break < breaks.size() ? breaks[next_break] : breaks.empty() ? 0.0 : times[times.size() - 1];
      advance(t_out, stop);
      t_now = t_out;
    }
    output(k, t_out);
  }
}

}  // namespace flexstress::sim
