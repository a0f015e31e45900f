// The external trajectory CSV layout (one body per file), so trajectories from other simulators
// enter `flexstress-recover`, and the rates such trajectories may leave out (wd, ad, add), derived
// in time for both readers. Layout in docs/file-formats.md §6.
#pragma once

#include <string>

#include "common/trajectory_file.h"

namespace flexstress {

inline constexpr const char* kTrajectoryCsvMagic = "flexstress-trajectory-csv";
inline constexpr long kTrajectoryCsvVersion = 1;

/// Reads one body's trajectory. Columns wd_x..wd_z, ad_1..ad_m or add_1..add_m may be left out
/// (all of a group, not some): they are then derived (DeriveMissingRates, with a warning).
/// @throws InputError naming the file, line and column (a missing column by its name).
TrajectoryData ReadTrajectoryCsv(const std::string& path);

/// Fills the rates a trajectory file left out, by differentiation in time (common/smooth_derivative.h):
/// `derive_wd`: wd = d/dt w; `derive_ad`: ad = d/dt a; `derive_add`: add = d/dt ad when ad was given,
/// else d2/dt2 a. Prints one warning line on stderr (shown also with -q), e.g.
/// "flexstress-recover: warning: t.csv: body 'coupler': columns ad_1..ad_2, add_1..add_2 absent: ..."
/// naming what was derived, how, and the expected error at the body's highest frequency.
/// `missing` names the layout's objects ("columns" or "datasets"). `body` must hold (n_t x 3) w
/// and (n_t x m) a (and ad when only add is derived); wd, ad, add are replaced.
/// @throws InputError naming `file` and the body if the time steps do not allow it (fewer than 3,
///   not strictly increasing).
void DeriveMissingRates(const Eigen::VectorXd& time_s, const std::string& file, const std::string& missing, bool derive_wd,
                        bool derive_ad, bool derive_add, BodyTrajectory* body);

/// Writes one body of `t` in the CSV layout (for tests and for exporting).
void WriteTrajectoryCsv(const std::string& path, const TrajectoryData& t, const std::string& body);

}  // namespace flexstress
