// Stress-point weights on element-end resultants.
#include "recover/point_weights.h"

#include "common/error.h"

namespace flexstress::recover {

Eigen::MatrixXd PointWeights(const ElementTable& elements, std::vector<StressPoint>& points, const std::string& points_file,
                             const std::string& body_kind) {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(static_cast<long>(points.size()), elements.size() * 2L * kNumResultants);
  for (size_t k = 0; k < points.size(); ++k) {
    StressPoint& p = points[k];
    if (p.kind != PointKind::kBeamFibre) {
      throw InputError(AtLocation(points_file, p.line, "point '" + p.name + "': " + body_kind + " '" + p.body +
                                                          "' is a beam: a point on it is a fibre (element, xi, fibre); "
                                                          "node, ip, at_m and component are for solid bodies"));
    }
    const int e = elements.Index(p.element_id);
    if (e < 0) {
      throw InputError(AtLocation(points_file, p.line, "point '" + p.name + "': " + body_kind + " '" + p.body + "' has no element " +
                                                          std::to_string(p.element_id)));
    }
    const auto sec = elements.section.row(e);
    if (!p.explicit_offset) {
      p.y_m = p.fibre == "top" ? sec[kYExtreme] : p.fibre == "bottom" ? -sec[kYExtreme] : 0.0;
      p.z_m = p.fibre == "+z" ? sec[kZExtreme] : p.fibre == "-z" ? -sec[kZExtreme] : 0.0;
    }
    for (int end = 0; end < 2; ++end) {
      const double w = end == 0 ? 1.0 - p.xi : p.xi;
      const long row = static_cast<long>(k);
      G(row, ResultantRow(e, end, kN)) += w / sec[kA];
      G(row, ResultantRow(e, end, kMz)) += -w * p.y_m / sec[kIz];
      G(row, ResultantRow(e, end, kMy)) += -w * p.z_m / sec[kIy];
    }
  }
  return G;
}

}  // namespace flexstress::recover
