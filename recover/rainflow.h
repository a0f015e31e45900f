// Rainflow cycle counting of a stress history (ASTM E1049-85 (2017) §5.4.4), the first step of the
// fatigue assessment (recover/fatigue.h, docs/fatigue.md).
#pragma once

#include <vector>

namespace flexstress::recover {

/// One counted cycle: the range between two reversals of the history, counted once or as half.
struct RainflowCycle {
  double range_Pa;   ///< |S(last_index) - S(first_index)| >= 0
  double mean_Pa;    ///< (S(first_index) + S(last_index)) / 2
  double count;      ///< 1.0 full cycle, 0.5 half cycle
  long first_index;  ///< index into the original history of the earlier reversal of the pair
  long last_index;   ///< ... and of the later one (first_index < last_index)
};

/// Peaks and valleys (reversals) of `history` (n values): drops points that are not turning
/// points, merges plateaus (exactly equal neighbours) into their first point, keeps the first
/// and the last value. `values` and `indices` (into `history`) are cleared and filled alongside;
/// successive values differ and alternate in direction. A constant history gives one point, an
/// empty one none. A history that ends on a plateau ends with the plateau's first point.
/// @throws NumericalError for a value that is not finite (naming its index).
void Reversals(const double* history, long n, std::vector<double>& values, std::vector<long>& indices);

/// ASTM E1049-85 (reapproved 2017) §5.4.4 rainflow counting on `history` (n values, any sampling:
/// Reversals is applied first): the three-point stack method, whose histogram equals the
/// four-point method's with the residue counted as half cycles. A range Y that contains the
/// starting point is counted as a half cycle when it closes (rule 5), and the ranges left at the
/// end as half cycles (rule 6). Cycles come in the order they are counted.
/// @throws NumericalError for a value that is not finite.
std::vector<RainflowCycle> RainflowCount(const double* history, long n);

}  // namespace flexstress::recover
