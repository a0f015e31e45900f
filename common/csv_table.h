// Numeric CSV tables with '#' header lines ("# key: value"), as used for load histories and
// external trajectories. Every error names the file, the line and the column.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexstress {

struct CsvTable {
  std::string file;
  std::vector<std::string> columns;          ///< header names
  Eigen::MatrixXd values;                    ///< (n_rows x n_columns)
  std::vector<std::pair<std::string, std::string>> meta;  ///< "# key: value" lines in order

  /// Column index by name, or -1.
  int Column(const std::string& name) const;
  /// Column index by name. @throws InputError naming the file and the missing column.
  int RequireColumn(const std::string& name) const;
  /// Value of the first meta line with this key, or `fallback`.
  std::string Meta(const std::string& key, const std::string& fallback = "") const;
  bool HasMeta(const std::string& key) const;
};

/// Reads a comma-separated table: '#' lines are metadata, the first other line the header,
/// then rows of numbers. Rejects NaN/Inf, ragged rows and non-numbers. @throws InputError.
CsvTable ReadCsvTable(const std::string& path);

}  // namespace flexstress
