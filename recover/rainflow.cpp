// Rainflow counting by the ASTM E1049 §5.4.4 rules, on a stack of reversals.
#include "recover/rainflow.h"

#include <cassert>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace flexstress::recover {

void Reversals(const double* history, long n, std::vector<double>& values, std::vector<long>& indices) {
  assert(n >= 0 && (n == 0 || history != nullptr));
  values.clear();
  indices.clear();
  for (long i = 0; i < n; ++i) {
    if (!std::isfinite(history[i])) {
      std::ostringstream out;
      out << "rainflow: stress history value " << i << " is " << history[i] << ", not finite";
      throw NumericalError(out.str());
    }
  }
  if (n == 0) return;
  values.push_back(history[0]);
  indices.push_back(0);
  int direction = 0;  // sign of the last segment; 0 until the history first moves
  for (long i = 1; i < n; ++i) {
    const double x = history[i];
    if (x == values.back()) continue;  // plateau: the first point of it stands for all
    const int d = x > values.back() ? 1 : -1;
    if (d == direction) {
      // Still rising (falling): the stored point was not a turning point.
      values.back() = x;
      indices.back() = i;
    } else {
      values.push_back(x);
      indices.push_back(i);
      direction = d;
    }
  }
}

std::vector<RainflowCycle> RainflowCount(const double* history, long n) {
  std::vector<double> v;
  std::vector<long> index;
  Reversals(history, n, v, index);

  std::vector<RainflowCycle> cycles;
  auto count = [&](long a, long b, double c) {
    cycles.push_back({std::abs(v[b] - v[a]), 0.5 * (v[a] + v[b]), c, index[a], index[b]});
  };
  // Positions (into v) of the reversals not yet discarded; the first one is the starting point S.
  std::vector<long> stack;
  for (long k = 0; k < static_cast<long>(v.size()); ++k) {
    stack.push_back(k);
    while (stack.size() >= 3) {
      const size_t m = stack.size();
      const double x = std::abs(v[stack[m - 1]] - v[stack[m - 2]]);  // the newest range
      const double y = std::abs(v[stack[m - 2]] - v[stack[m - 3]]);  // the range before it
      if (x < y) break;
      if (m == 3) {
        // Y contains S (rule 5): half a cycle, and S moves to Y's second point.
        count(stack[0], stack[1], 0.5);
        stack.erase(stack.begin());
      } else {
        // Rule 4: Y is a closed loop inside larger ranges.
        count(stack[m - 3], stack[m - 2], 1.0);
        stack.erase(stack.end() - 3, stack.end() - 1);
      }
    }
  }
  // Rule 6: the residue, each range once as a half cycle.
  for (size_t j = 1; j < stack.size(); ++j) count(stack[j - 1], stack[j], 0.5);
  return cycles;
}

}  // namespace flexstress::recover
