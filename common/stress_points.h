// Stress points (TOML, docs/input-formats.md): named locations where recover evaluates stress:
// fibres of beam elements (the normal stress, on modal and nodal-beam bodies alike), and on solid
// bodies mesh nodes, element integration points or coordinates, with the stress component or
// measure to report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/toml_table.h"

namespace flexstress {

/// Where a point is.
enum class PointKind {
  kBeamFibre,              ///< `element`, `xi` and a fibre of a beam element
  kSolidNode,              ///< `node` of a solid mesh (the nodal stress, averaged over its elements)
  kSolidIntegrationPoint,  ///< `element` and `ip` (1-based, CalculiX numbering) of a solid element
  kSolidCoordinates,       ///< `at_m`: body-frame coordinates inside a solid element
};

/// What a solid point reports (docs/input-formats.md): a Voigt component of the stress tensor
/// (body frame) or a scalar measure of it.
enum class StressMeasure {
  kSxx, kSyy, kSzz, kSxy, kSyz, kSzx,
  kVonMises,
  kSignedVonMises,  ///< von Mises with the sign of the principal stress of largest magnitude
  kMaxPrincipal, kMinPrincipal,
  kTresca,          ///< Tresca equivalent stress, s1 - s3 (what yield by shear compares to the yield stress)
  kMaxShear,        ///< maximum shear stress, (s1 - s3) / 2
};
const char* StressMeasureName(StressMeasure m);  ///< "sxx", ..., "vonmises", "signed_vonmises", ...
/// The measure named `name`. @throws InputError listing the names.
StressMeasure ParseMeasure(const std::string& name);

struct StressPoint {
  std::string name;
  std::string body;
  PointKind kind = PointKind::kBeamFibre;
  std::int64_t element_id = 0;
  double xi = 0;          ///< position along the element, 0 at its first node, 1 at its second
  std::string fibre;      ///< "top", "bottom", "+z", "-z" or "" (explicit y_m, z_m)
  double y_m = 0;         ///< fibre offset along local y (resolved from `fibre` and the section)
  double z_m = 0;
  bool explicit_offset = false;
  std::int64_t node_id = -1;    ///< solid node
  int ip = 0;                   ///< solid integration point, 1-based
  Eigen::Vector3d at_m = Eigen::Vector3d::Zero();  ///< solid coordinates, body frame
  StressMeasure measure = StressMeasure::kSxx;     ///< beams: sxx; solids: `component`, default vonmises
  int line = 0;           ///< line in the points file, for messages

  bool on_solid() const { return kind != PointKind::kBeamFibre; }
};

/// `overrides` (--set) edit the file's keys first. @throws InputError naming the file, line and key.
std::vector<StressPoint> LoadStressPoints(const std::string& path, const std::vector<TomlOverride>& overrides = {});

}  // namespace flexstress
