// Rainflow counting and fatigue damage (recover/rainflow.h, recover/fatigue.h, docs/fatigue.md).
// References: the worked example of ASTM E1049-85 (2017) Fig. 6, hand counts by the §5.4.4 rules
// (derived in the comments), and the closed-form Palmgren-Miner sum of a constant-amplitude
// history on a Basquin curve. Ranges and means of the counting tests are exact in binary (small
// integers and halves), so they are compared to 1e-12, which any miscount exceeds by far; damage
// sums are compared to 1e-12 relative, a few hundred ulps of a product of pow() of exact ratios.
#include "recover/fatigue.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "recover/rainflow.h"
#include "tests/support/test_support.h"

namespace flexstress::recover {
namespace {

constexpr double kExact = 1e-12;

std::vector<RainflowCycle> Count(const std::vector<double>& history) {
  return RainflowCount(history.data(), static_cast<long>(history.size()));
}

/// Sum of the counts of the cycles whose range is within tol of range_Pa.
double CountOfRange(const std::vector<RainflowCycle>& cycles, double range_Pa, double tol) {
  double n = 0;
  for (const auto& c : cycles) {
    if (std::abs(c.range_Pa - range_Pa) <= tol) n += c.count;
  }
  return n;
}

double TotalCount(const std::vector<RainflowCycle>& cycles) {
  double n = 0;
  for (const auto& c : cycles) n += c.count;
  return n;
}

void ExpectCycle(const RainflowCycle& c, double range, double mean, double count, long first, long last) {
  EXPECT_NEAR(c.range_Pa, range, kExact);
  EXPECT_NEAR(c.mean_Pa, mean, kExact);
  EXPECT_EQ(c.count, count);
  EXPECT_EQ(c.first_index, first);
  EXPECT_EQ(c.last_index, last);
}

// ASTM E1049 Fig. 6 (points A..I). By the §5.4.4 rules, S = A:
//   A B C: X=|B-C|=4 >= Y=|A-B|=3, Y holds S: half A-B (3), S = B
//   B C D: X=8 >= Y=4, Y holds S: half B-C (4), S = C
//   C D E F: X < Y twice; G: X=|F-G|=7 >= Y=|E-F|=4, no S: full E-F (4);
//   then C D G: X=9 >= Y=8, Y holds S: half C-D (8), S = D
//   D G H I: X < Y; residue D-G (9), G-H (8), H-I (6) as halves.
// The standard's table: range 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5; 4.0 cycles in all.
const std::vector<double> kAstmFig6 = {-2, 1, -3, 5, -1, 3, -4, 4, -2};

TEST(Rainflow, AstmE1049Figure6) {
  const auto cycles = Count(kAstmFig6);
  EXPECT_NEAR(CountOfRange(cycles, 3, kExact), 0.5, kExact);
  EXPECT_NEAR(CountOfRange(cycles, 4, kExact), 1.5, kExact);
  EXPECT_NEAR(CountOfRange(cycles, 6, kExact), 0.5, kExact);
  EXPECT_NEAR(CountOfRange(cycles, 8, kExact), 1.0, kExact);
  EXPECT_NEAR(CountOfRange(cycles, 9, kExact), 0.5, kExact);
  EXPECT_NEAR(TotalCount(cycles), 4.0, kExact);  // nothing else was counted
  // In counting order, with the means (A+B)/2 etc. and the indices of the pairs.
  ASSERT_EQ(cycles.size(), 7u);
  ExpectCycle(cycles[0], 3, -0.5, 0.5, 0, 1);  // A-B
  ExpectCycle(cycles[1], 4, -1.0, 0.5, 1, 2);  // B-C
  ExpectCycle(cycles[2], 4, 1.0, 1.0, 4, 5);   // E-F, the one full cycle
  ExpectCycle(cycles[3], 8, 1.0, 0.5, 2, 3);   // C-D
  ExpectCycle(cycles[4], 9, 0.5, 0.5, 3, 6);   // D-G
  ExpectCycle(cycles[5], 8, 0.0, 0.5, 6, 7);   // G-H
  ExpectCycle(cycles[6], 6, 1.0, 0.5, 7, 8);   // H-I
}

TEST(Rainflow, ReversalsMergePlateausAndDropRampPoints) {
  // Ramp points (0.5, 2) go, plateaus keep their first point, first and last values stay.
  const std::vector<double> h = {0, 0, 0.5, 1, 1, 1, 2, 3, 2, 2, 5, 5};
  std::vector<double> values;
  std::vector<long> indices;
  Reversals(h.data(), static_cast<long>(h.size()), values, indices);
  EXPECT_EQ(values, (std::vector<double>{0, 3, 2, 5}));
  EXPECT_EQ(indices, (std::vector<long>{0, 7, 8, 10}));

  // Fig. 6 with every point doubled and a midpoint on every ramp counts the same cycles,
  // with indices into the longer history: point j of Fig. 6 is at 3 j.
  std::vector<double> padded;
  for (size_t j = 0; j < kAstmFig6.size(); ++j) {
    padded.push_back(kAstmFig6[j]);
    padded.push_back(kAstmFig6[j]);
    if (j + 1 < kAstmFig6.size()) padded.push_back(0.5 * (kAstmFig6[j] + kAstmFig6[j + 1]));
  }
  const auto plain = Count(kAstmFig6);
  const auto cycles = Count(padded);
  ASSERT_EQ(cycles.size(), plain.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    ExpectCycle(cycles[k], plain[k].range_Pa, plain[k].mean_Pa, plain[k].count, 3 * plain[k].first_index,
                3 * plain[k].last_index);
  }
}

TEST(Rainflow, SmallCycleInsideLargeOne) {
  // 0 10 4 6: X < Y twice; 0: X=|6-0|=6 >= Y=|4-6|=2 without S: full 4-6; then 0 10 0: X=10 >= Y=10,
  // Y holds S: half 0-10; residue 10-0 half. One cycle of 2 and one (two halves) of 10.
  const auto cycles = Count({0, 10, 4, 6, 0});
  ASSERT_EQ(cycles.size(), 3u);
  ExpectCycle(cycles[0], 2, 5, 1.0, 2, 3);
  ExpectCycle(cycles[1], 10, 5, 0.5, 0, 1);
  ExpectCycle(cycles[2], 10, 5, 0.5, 1, 4);
}

TEST(Rainflow, EqualRangesCloseACycle) {
  // Rule 3b counts Y when X >= Y, ties included. 0 10 3 6 3: X=3 >= Y=3: full 3-6 (points 2, 3);
  // 0 10 3 10: X=7 >= Y=7: full 10-3 (1, 4); 0 10 0: X=10 >= Y=10 with S: half (0, 5); residue
  // (5, 6). Counting only X > Y gives the same histogram from other points: (3, 4), (2, 5), (0, 1),
  // (1, 6).
  const auto cycles = Count({0, 10, 3, 6, 3, 10, 0});
  ASSERT_EQ(cycles.size(), 4u);
  ExpectCycle(cycles[0], 3, 4.5, 1.0, 2, 3);
  ExpectCycle(cycles[1], 7, 6.5, 1.0, 1, 4);
  ExpectCycle(cycles[2], 10, 5, 0.5, 0, 5);
  ExpectCycle(cycles[3], 10, 5, 0.5, 5, 6);
}

TEST(Rainflow, MonotoneConstantAndShortHistories) {
  const auto rising = Count({-1, 0, 2, 2, 3.5, 7});
  ASSERT_EQ(rising.size(), 1u);
  ExpectCycle(rising[0], 8, 3, 0.5, 0, 5);
  const auto falling = Count({4, 1, 1, -2, -2});
  ASSERT_EQ(falling.size(), 1u);
  ExpectCycle(falling[0], 6, 1, 0.5, 0, 3);  // the final plateau is represented by its first point

  EXPECT_TRUE(Count({7, 7, 7, 7}).empty());
  EXPECT_TRUE(Count({7}).empty());
  EXPECT_TRUE(Count({}).empty());
  std::vector<double> values{1};
  std::vector<long> indices{1};
  const std::vector<double> constant = {7, 7, 7};
  Reversals(constant.data(), 3, values, indices);
  EXPECT_EQ(values, std::vector<double>{7});
  EXPECT_EQ(indices, std::vector<long>{0});
}

TEST(Rainflow, NonFiniteValueIsRefused) {
  const std::vector<double> h = {0, 1, std::numeric_limits<double>::quiet_NaN(), 2};
  try {
    Count(h);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()), "rainflow: stress history value 2 is nan, not finite");
  }
}

// A sine from 0 over k whole periods has the reversals 0, P, V, P, ..., P, V, 0 (2k + 2 points).
// Under §5.4.4 every range equals the one before it (X >= Y) and the stack never holds more than
// three points, so Y always contains S: rule 5 counts each as a half cycle. Reading the point j
// (j = 2..2k) counts one half: 0-P (range A), then 2k - 2 halves of 2A; the last 0 closes nothing
// (A < 2A) and the residue P-V, V-0 gives a half of 2A and a half of A. So: no full cycles,
// 2k + 1 halves, k - 1/2 cycles of range 2A and two halves of range A, k + 1/2 in all. (The
// four-point method would say k - 1 full cycles and a residue half of 2A: the same histogram.)
TEST(Rainflow, SampledSineOverWholePeriods) {
  const int k = 7, per_period = 24;
  const double A = 150e6;
  const double pi = std::acos(-1.0);
  // Exactly periodic samples (the phase reduced modulo one period), so that all peaks are equal
  // and the X >= Y ties are exact.
  std::vector<double> periodic, plain;
  for (int j = 0; j <= k * per_period; ++j) {
    periodic.push_back(A * std::sin(2 * pi * (j % per_period) / per_period));
    plain.push_back(A * std::sin(2 * pi * j / per_period));
  }
  const auto cycles = Count(periodic);
  FatigueSpec spec;  // any S-N curve, for the counts of the result
  spec.reference_range_Pa = 100e6;
  spec.reference_cycles = 2e6;
  spec.slope = 3;
  const FatigueResult r = AssessFatigue(cycles, spec);
  EXPECT_EQ(r.n_cycles_full, 0);
  EXPECT_EQ(r.n_cycles_half, 2 * k + 1);
  const double tol = 1e-9 * A;  // sin() of the samples, including the peak at 90 degrees, to ~1e-16
  EXPECT_NEAR(CountOfRange(cycles, 2 * A, tol), k - 0.5, kExact);
  EXPECT_NEAR(CountOfRange(cycles, A, tol), 1.0, kExact);
  EXPECT_NEAR(TotalCount(cycles), k + 0.5, kExact);
  EXPECT_NEAR(cycles.front().mean_Pa, 0.5 * A, tol);
  EXPECT_NEAR(cycles.back().mean_Pa, -0.5 * A, tol);
  // Unreduced phase: peaks differ in the last bits, which may split halves into full cycles
  // differently, but not the histogram (the total count is (reversals - 1) / 2 for any history).
  const auto noisy = Count(plain);
  EXPECT_NEAR(CountOfRange(noisy, 2 * A, tol), k - 0.5, kExact);
  EXPECT_NEAR(CountOfRange(noisy, A, tol), 1.0, kExact);
  EXPECT_NEAR(TotalCount(noisy), k + 0.5, kExact);
}

// --- Damage ---

// An S-N curve like Eurocode 3's detail category 100: 100 MPa at 2e6 cycles, slope 3.
FatigueSpec Curve() {
  FatigueSpec spec;
  spec.reference_range_Pa = 100e6;
  spec.reference_cycles = 2e6;
  spec.slope = 3;
  return spec;
}

// k periods of a triangle wave between mean - amplitude and mean + amplitude, from a peak to a
// peak, with three ramp points per half period (exact in binary). Its reversals P V P ... P
// tie at every step (as in SampledSineOverWholePeriods), giving 2k halves: k cycles of 2 amplitude.
std::vector<double> Triangle(int k, double mean_Pa, double amplitude_Pa) {
  std::vector<double> h;
  const double ramp[] = {1.0, 0.5, 0.0, -0.5};
  for (int p = 0; p < 2 * k; ++p) {
    const double sign = p % 2 == 0 ? 1.0 : -1.0;
    for (double f : ramp) h.push_back(mean_Pa + sign * f * amplitude_Pa);
  }
  h.push_back(mean_Pa + amplitude_Pa);
  return h;
}

double ClosedFormDamage(double n, double range_Pa, const FatigueSpec& s) {
  return n / (s.reference_cycles * std::pow(s.reference_range_Pa / range_Pa, s.slope));
}

TEST(Fatigue, ConstantAmplitudeAgainstClosedForm) {
  const int k = 40;
  const double dS = 160e6;
  const FatigueSpec spec = Curve();
  const auto cycles = Count(Triangle(k, 0, dS / 2));
  const FatigueResult r = AssessFatigue(cycles, spec);
  const double D = ClosedFormDamage(k, dS, spec);  // 40 / (2e6 (100/160)^3) = 8.192e-5
  EXPECT_NEAR(r.damage, D, kExact * D);
  EXPECT_NEAR(r.life_repeats, 1 / D, kExact / D);
  EXPECT_NEAR(r.equivalent_range_Pa, dS, kExact * dS);
  EXPECT_EQ(r.max_range_Pa, dS);
  EXPECT_EQ(r.n_cycles_full, 0);
  EXPECT_EQ(r.n_cycles_half, 2 * k);

  FatigueSpec repeated = spec;
  repeated.repeats = 3600;  // damage scales, the life in passes does not
  const FatigueResult rr = AssessFatigue(cycles, repeated);
  EXPECT_NEAR(rr.damage, 3600 * D, kExact * 3600 * D);
  EXPECT_NEAR(rr.life_repeats, 1 / D, kExact / D);

  FatigueSpec cut = spec;
  cut.cutoff_range_Pa = dS;  // a range at the cutoff still counts
  EXPECT_NEAR(AssessFatigue(cycles, cut).damage, D, kExact * D);
  cut.cutoff_range_Pa = 1.01 * dS;  // all ranges below it: no damage
  const FatigueResult rc = AssessFatigue(cycles, cut);
  EXPECT_EQ(rc.damage, 0.0);
  EXPECT_EQ(rc.life_repeats, std::numeric_limits<double>::infinity());
  EXPECT_EQ(rc.equivalent_range_Pa, 0.0);
  EXPECT_EQ(rc.max_range_Pa, dS);  // still counted, only harmless
}

TEST(Fatigue, VariableAmplitudeSumOverAstmExample) {
  // Fig. 6 in units of 10 MPa: sum count dS^3 = 0.5 27 + 1.5 64 + 0.5 216 + 1.0 512 + 0.5 729 = 1094
  // (in (10 MPa)^3) over 4.0 counted cycles.
  std::vector<double> h;
  for (double x : kAstmFig6) h.push_back(10e6 * x);
  const FatigueSpec spec = Curve();
  const FatigueResult r = AssessFatigue(Count(h), spec);
  const double D = 1094 * std::pow(10e6 / spec.reference_range_Pa, 3) / spec.reference_cycles;
  EXPECT_NEAR(r.damage, D, kExact * D);
  const double equivalent = 10e6 * std::cbrt(1094 / 4.0);
  EXPECT_NEAR(r.equivalent_range_Pa, equivalent, kExact * equivalent);
  EXPECT_EQ(r.max_range_Pa, 90e6);
  EXPECT_EQ(r.n_cycles_full, 1);
  EXPECT_EQ(r.n_cycles_half, 6);
}

TEST(Fatigue, GoodmanAgainstClosedForm) {
  const int k = 10;
  const double dS = 120e6, Su = 800e6, Sm = 200e6;
  FatigueSpec spec = Curve();
  spec.mean_correction = MeanStressCorrection::kGoodman;
  spec.ultimate_strength_Pa = Su;

  // Tensile mean: dS / (1 - 200/800) = 160 MPa.
  const double dS_eq = dS / (1 - Sm / Su);
  const FatigueResult r = AssessFatigue(Count(Triangle(k, Sm, dS / 2)), spec);
  const double D = ClosedFormDamage(k, dS_eq, spec);
  EXPECT_NEAR(r.damage, D, kExact * D);
  EXPECT_NEAR(r.equivalent_range_Pa, dS_eq, kExact * dS_eq);
  EXPECT_EQ(r.max_range_Pa, dS);  // the counted range, not the corrected one

  // Compressive mean: no credit, the zero-mean damage.
  const double D0 = ClosedFormDamage(k, dS, spec);
  EXPECT_NEAR(AssessFatigue(Count(Triangle(k, -Sm, dS / 2)), spec).damage, D0, kExact * D0);
  // Without the correction the mean does nothing.
  FatigueSpec plain = spec;
  plain.mean_correction = MeanStressCorrection::kNone;
  EXPECT_NEAR(AssessFatigue(Count(Triangle(k, Sm, dS / 2)), plain).damage, D0, kExact * D0);

  // The cutoff acts on the corrected range: 150 MPa stops the 120 MPa range at zero mean but not
  // its 160 MPa equivalent at 200 MPa mean.
  spec.cutoff_range_Pa = 150e6;
  EXPECT_NEAR(AssessFatigue(Count(Triangle(k, Sm, dS / 2)), spec).damage, D, kExact * D);
  EXPECT_EQ(AssessFatigue(Count(Triangle(k, 0, dS / 2)), spec).damage, 0.0);

  // A mean at S_u: infinite damage.
  try {
    AssessFatigue(Count(Triangle(k, Su, dS / 2)), spec);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()),
              "fatigue: the cycle between history points 0 and 4 has mean stress 8e+08 Pa >= "
              "ultimate_strength_Pa 8e+08 Pa: the Goodman correction gives infinite damage");
  }
}

// --- [fatigue] table ---

FatigueSpec Parse(const std::string& text) {
  TomlTable table = TomlTable::ParseString(text, "points.toml").GetTable("fatigue");
  return ParseFatigueSpec(table);
}

std::string ErrorOfParse(const std::string& text) {
  return testing::ErrorOf([&] { Parse(text); });
}

const std::string kRequired =
    "[fatigue]\n"
    "sn_reference_range_Pa = 100e6\n"
    "sn_reference_cycles = 2e6\n"
    "sn_slope = 3\n";

TEST(Fatigue, ParsesTable) {
  const FatigueSpec s = Parse(kRequired +
                              "sn_cutoff_range_Pa = 40e6\n"
                              "mean_stress = \"goodman\"\n"
                              "ultimate_strength_Pa = 500e6\n"
                              "repeats = 3600\n");
  EXPECT_EQ(s.reference_range_Pa, 100e6);
  EXPECT_EQ(s.reference_cycles, 2e6);
  EXPECT_EQ(s.slope, 3.0);
  EXPECT_EQ(s.cutoff_range_Pa, 40e6);
  EXPECT_EQ(s.mean_correction, MeanStressCorrection::kGoodman);
  EXPECT_EQ(s.ultimate_strength_Pa, 500e6);
  EXPECT_EQ(s.repeats, 3600.0);
  EXPECT_TRUE(s.enabled());

  const FatigueSpec d = Parse(kRequired);  // the defaults
  EXPECT_EQ(d.cutoff_range_Pa, 0.0);
  EXPECT_EQ(d.mean_correction, MeanStressCorrection::kNone);
  EXPECT_EQ(d.ultimate_strength_Pa, 0.0);
  EXPECT_EQ(d.repeats, 1.0);
  EXPECT_FALSE(FatigueSpec{}.enabled());
}

TEST(Fatigue, TableErrorsNameKeyAndReason) {
  EXPECT_EQ(ErrorOfParse("[fatigue]\nsn_reference_range_Pa = 100e6\nsn_slope = 3\n"),
            "points.toml:1: missing key 'fatigue.sn_reference_cycles'");
  EXPECT_EQ(ErrorOfParse(kRequired + "sn_slop = 5\n"), "points.toml:5: unknown key 'fatigue.sn_slop'");
  EXPECT_EQ(ErrorOfParse(kRequired + "mean_stress = \"goodman\"\n"),
            "points.toml:1: fatigue.ultimate_strength_Pa: required when mean_stress = \"goodman\" "
            "(the Goodman line ends at S_u)");
  EXPECT_EQ(ErrorOfParse("[fatigue]\nsn_reference_range_Pa = 100e6\nsn_reference_cycles = 2e6\nsn_slope = -3\n"),
            "points.toml:4: fatigue.sn_slope: must be > 0, got -3");
  EXPECT_EQ(ErrorOfParse(kRequired + "sn_cutoff_range_Pa = -1e6\n"),
            "points.toml:5: fatigue.sn_cutoff_range_Pa: must be >= 0 (0: no cutoff), got -1e+06");
  EXPECT_EQ(ErrorOfParse(kRequired + "mean_stress = \"gerber\"\n"),
            "points.toml:5: fatigue.mean_stress: 'gerber' is not one of 'none', 'goodman'");
  EXPECT_EQ(ErrorOfParse(kRequired + "repeats = 0\n"), "points.toml:5: fatigue.repeats: must be > 0, got 0");
}

}  // namespace
}  // namespace flexstress::recover
