// Fatigue damage of a stress history: rainflow cycles (recover/rainflow.h), a Basquin S-N curve on
// stress ranges, an optional Goodman mean-stress correction and the Palmgren-Miner sum
// (docs/fatigue.md).
#pragma once

#include <vector>

#include "common/toml_table.h"
#include "recover/rainflow.h"

namespace flexstress::recover {

enum class MeanStressCorrection { kNone, kGoodman };

/// The S-N curve and options of a [fatigue] table. Plain data: ParseFatigueSpec checks it.
struct FatigueSpec {
  // Basquin S-N curve on stress ranges: N(dS) = n_ref * (ds_ref / dS)^slope (cycles to failure at range dS).
  double reference_range_Pa = 0;  ///< ds_ref, > 0
  double reference_cycles = 0;    ///< n_ref, cycles to failure at ds_ref, > 0
  double slope = 0;               ///< Basquin exponent m, > 0 (3 for welded steel details)
  double cutoff_range_Pa = 0;     ///< (equivalent zero-mean) ranges below this do no damage (0: none)
  MeanStressCorrection mean_correction = MeanStressCorrection::kNone;
  double ultimate_strength_Pa = 0;  ///< S_u, > 0; needed for Goodman
  double repeats = 1;               ///< the history is repeated this many times (damage scales linearly), > 0
  bool enabled() const { return reference_cycles > 0; }
};

/// Reads a [fatigue] table: sn_reference_range_Pa, sn_reference_cycles, sn_slope (numbers > 0),
/// sn_cutoff_range_Pa (optional, >= 0, default 0), mean_stress = "none" | "goodman" (optional,
/// default "none"), ultimate_strength_Pa (> 0; required for "goodman", accepted otherwise),
/// repeats (optional, > 0, default 1).
/// @throws InputError naming the file, line and key: a missing or unknown key, a value out of range.
FatigueSpec ParseFatigueSpec(TomlTable& table);

/// Damage of one stress history. Counts, ranges and life are per single pass of the history;
/// only `damage` includes the repeats.
struct FatigueResult {
  double damage = 0;             ///< Palmgren-Miner sum over the cycles, times repeats
  double life_repeats = 0;       ///< passes of the history to failure: 1 / (damage of one pass); inf if 0
  double max_range_Pa = 0;       ///< largest counted range, before any mean-stress correction
  long n_cycles_full = 0;        ///< cycles counted with count 1.0
  long n_cycles_half = 0;        ///< cycles counted with count 0.5
  /// The constant-amplitude (zero-mean) range that does the damage of one pass in sum(count)
  /// cycles on the Basquin curve without cutoff: ds_ref (D_pass n_ref / sum(count))^(1/slope);
  /// 0 without cycles.
  double equivalent_range_Pa = 0;
};

/// The Palmgren-Miner damage of `cycles` (from RainflowCount) on the S-N curve of `spec`.
/// Goodman (when selected): each cycle's range becomes the zero-mean range dS / (1 - S_m / S_u)
/// for a tensile mean S_m > 0; a compressive mean gets no credit (dS unchanged: conservative).
/// The cutoff applies to the corrected range. `spec` must satisfy ParseFatigueSpec's checks (asserted).
/// @throws NumericalError for a cycle whose mean is >= S_u under Goodman (infinite damage), with the value.
FatigueResult AssessFatigue(const std::vector<RainflowCycle>& cycles, const FatigueSpec& spec);

}  // namespace flexstress::recover
