// The stress file (schema "flexstress.stress" v3; v1 and v2 are still read) and its CSV twin:
// stress histories at named points, one block per recovery method, each point with its quantity
// (sxx for beam fibres; a component or measure of the tensor for solid points) and location;
// the run's diagnostics (equilibrium residual per body and step, MAM - MDM per point), hot
// spots and fatigue damage when asked for. Written by `flexstress-recover`.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/provenance.h"

namespace flexstress {

inline constexpr const char* kStressSchema = "flexstress.stress";
inline constexpr long kStressSchemaVersion = 3;

struct StressData {
  Eigen::VectorXd time_s;                 ///< (n_t)
  std::vector<std::string> points;        ///< (n_p) point names
  std::vector<std::string> point_bodies;  ///< (n_p) body of each point
  std::vector<std::string> point_quantities;  ///< (n_p) "sxx", "vonmises", ... (StressMeasureName)
  std::vector<std::string> methods;       ///< e.g. "mam", "mdm", "qsr"
  std::vector<Eigen::MatrixXd> stress_Pa; ///< per method, (n_t x n_p): each point's quantity

  // Version 3; empty when absent (older files, or not computed).
  std::vector<std::string> point_locations;  ///< (n_p) where each point is, in words
  std::vector<std::string> residual_bodies;  ///< bodies with an equilibrium residual
  /// (n_t x n_bodies) METHOD.md §4: each step's largest support reaction over the run's largest
  /// applied load on that body.
  Eigen::MatrixXd residual;
  /// MAM - MDM per point (when both were recovered): the largest |difference| and when.
  Eigen::VectorXd mam_mdm_max_Pa, mam_mdm_time_s;
  Eigen::VectorXd mam_range_Pa;  ///< (n_p) max - min of the MAM history, the difference's scale

  struct HotSpots {
    std::string criterion;            ///< measure scanned (StressMeasureName)
    std::string method;               ///< method scanned (mam, or qsr on a rigid trajectory)
    std::vector<std::int64_t> point;  ///< index into points of each hot spot, by rank
    Eigen::VectorXd peak_Pa, time_s;  ///< the criterion's peak (signed) and when
  } hotspots;                         ///< empty point list: no scan

  struct Fatigue {
    std::string method;               ///< histories counted
    std::string spec;                 ///< the S-N curve and options, in words
    Eigen::VectorXd damage;           ///< (n_p) Palmgren-Miner damage
    Eigen::VectorXd max_range_Pa;     ///< (n_p) largest counted range
    Eigen::VectorXd equivalent_range_Pa;  ///< (n_p) constant-amplitude range of equal damage
    Eigen::VectorXd cycles;           ///< (n_p) counted cycles (half cycles count 0.5)
  };
  std::vector<Fatigue> fatigue;       ///< per counted method
};

void WriteStressFile(const std::string& path, const StressData& d, const Provenance& p);
StressData ReadStressFile(const std::string& path);

/// CSV: first column t_s, then one column per point and method, named POINT/METHOD/QUANTITY, in Pa.
void WriteStressCsv(const std::string& path, const StressData& d);

}  // namespace flexstress
