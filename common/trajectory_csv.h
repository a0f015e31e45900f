// The external trajectory CSV layout (one body per file), so trajectories from other simulators
// enter `flexstress-recover`. Layout in docs/file-formats.md.
#pragma once

#include <string>

#include "common/trajectory_file.h"

namespace flexstress {

inline constexpr const char* kTrajectoryCsvMagic = "flexstress-trajectory-csv";
inline constexpr long kTrajectoryCsvVersion = 1;

/// Reads one body's trajectory. @throws InputError naming the file, line and column.
TrajectoryData ReadTrajectoryCsv(const std::string& path);

/// Writes one body of `t` in the CSV layout (for tests and for exporting).
void WriteTrajectoryCsv(const std::string& path, const TrajectoryData& t, const std::string& body);

}  // namespace flexstress
