// The stress file (schema "flexstress.stress" v1) and its CSV twin: normal stress histories at
// named points, one block per recovery method. Written by `flexstress-recover`.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/provenance.h"

namespace flexstress {

inline constexpr const char* kStressSchema = "flexstress.stress";
inline constexpr long kStressSchemaVersion = 1;

struct StressData {
  Eigen::VectorXd time_s;                 ///< (n_t)
  std::vector<std::string> points;        ///< (n_p) point names
  std::vector<std::string> point_bodies;  ///< (n_p) body of each point
  std::vector<std::string> methods;       ///< e.g. "mam", "mdm", "qsr"
  std::vector<Eigen::MatrixXd> sxx_Pa;    ///< per method, (n_t x n_p) normal stress
};

void WriteStressFile(const std::string& path, const StressData& d, const Provenance& p);
StressData ReadStressFile(const std::string& path);

/// CSV: first column t_s, then one column per point and method, named POINT/METHOD/sxx, in Pa.
void WriteStressCsv(const std::string& path, const StressData& d);

}  // namespace flexstress
