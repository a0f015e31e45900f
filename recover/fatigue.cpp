// Palmgren-Miner damage on a Basquin S-N curve, with the Goodman correction, and the [fatigue]
// table reader.
#include "recover/fatigue.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.h"

namespace flexstress::recover {

FatigueSpec ParseFatigueSpec(TomlTable& table) {
  FatigueSpec spec;
  spec.reference_range_Pa = table.GetPositive("sn_reference_range_Pa");
  spec.reference_cycles = table.GetPositive("sn_reference_cycles");
  spec.slope = table.GetPositive("sn_slope");
  spec.cutoff_range_Pa = table.GetDouble("sn_cutoff_range_Pa", 0.0);
  if (!(spec.cutoff_range_Pa >= 0)) {
    std::ostringstream out;
    out << "must be >= 0 (0: no cutoff), got " << spec.cutoff_range_Pa;
    table.Fail("sn_cutoff_range_Pa", out.str());
  }
  const std::string mean = table.GetChoice("mean_stress", {"none", "goodman"}, "none");
  spec.mean_correction = mean == "goodman" ? MeanStressCorrection::kGoodman : MeanStressCorrection::kNone;
  // Accepted with "none" too, so that switching mean_stress by --set needs no other edit.
  spec.ultimate_strength_Pa = table.GetPositive("ultimate_strength_Pa", 0.0);
  if (spec.mean_correction == MeanStressCorrection::kGoodman && spec.ultimate_strength_Pa == 0) {
    table.Fail("ultimate_strength_Pa", "required when mean_stress = \"goodman\" (the Goodman line ends at S_u)");
  }
  spec.repeats = table.GetPositive("repeats", 1.0);
  table.RejectUnknownKeys();
  return spec;
}

FatigueResult AssessFatigue(const std::vector<RainflowCycle>& cycles, const FatigueSpec& spec) {
  assert(spec.enabled() && spec.reference_range_Pa > 0 && spec.slope > 0 && spec.cutoff_range_Pa >= 0 &&
         spec.repeats > 0);
  assert(spec.mean_correction == MeanStressCorrection::kNone || spec.ultimate_strength_Pa > 0);
  FatigueResult r;
  double damage_pass = 0;
  double n_counted = 0;
  for (const RainflowCycle& c : cycles) {
    assert(c.count == 1.0 || c.count == 0.5);
    (c.count == 1.0 ? r.n_cycles_full : r.n_cycles_half) += 1;
    n_counted += c.count;
    r.max_range_Pa = std::max(r.max_range_Pa, c.range_Pa);

    double range_Pa = c.range_Pa;
    if (spec.mean_correction == MeanStressCorrection::kGoodman && c.mean_Pa > 0) {
      const double Su = spec.ultimate_strength_Pa;
      if (!(c.mean_Pa < Su)) {
        std::ostringstream out;
        out << "fatigue: the cycle between history points " << c.first_index << " and " << c.last_index
            << " has mean stress " << c.mean_Pa << " Pa >= ultimate_strength_Pa " << Su
            << " Pa: the Goodman correction gives infinite damage";
        throw NumericalError(out.str());
      }
      range_Pa /= 1.0 - c.mean_Pa / Su;
    }
    if (range_Pa < spec.cutoff_range_Pa) continue;
    // count / N(dS) with N(dS) = n_ref (ds_ref / dS)^m.
    damage_pass += c.count * std::pow(range_Pa / spec.reference_range_Pa, spec.slope) / spec.reference_cycles;
  }
  r.damage = spec.repeats * damage_pass;
  r.life_repeats = damage_pass > 0 ? 1.0 / damage_pass : std::numeric_limits<double>::infinity();
  if (n_counted > 0) {
    r.equivalent_range_Pa =
        spec.reference_range_Pa * std::pow(damage_pass * spec.reference_cycles / n_counted, 1.0 / spec.slope);
  }
  return r;
}

}  // namespace flexstress::recover
