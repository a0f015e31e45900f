// Stress point parsing.
#include "common/stress_points.h"

#include <algorithm>
#include <iterator>
#include <set>

#include "common/error.h"
#include "common/toml_table.h"

namespace flexstress {
namespace {

const char* const kMeasureNames[] = {"sxx", "syy", "szz", "sxy", "syz", "szx", "vonmises", "signed_vonmises",
                                     "max_principal", "min_principal", "tresca", "max_shear"};

}  // namespace

const char* StressMeasureName(StressMeasure m) { return kMeasureNames[static_cast<int>(m)]; }

StressMeasure ParseMeasure(const std::string& name) {
  std::string all;
  for (size_t k = 0; k < std::size(kMeasureNames); ++k) {
    if (name == kMeasureNames[k]) return static_cast<StressMeasure>(k);
    all += (k ? ", " : "") + std::string(kMeasureNames[k]);
  }
  throw InputError("--criterion: unknown measure '" + name + "' (expected one of " + all + ")");
}

std::vector<StressPoint> LoadStressPoints(const std::string& path, const std::vector<TomlOverride>& overrides) {
  TomlTable root = TomlTable::ParseFile(path, overrides);
  std::vector<StressPoint> points;
  std::set<std::string> names;
  for (auto& t : root.GetTableArray("points")) {
    StressPoint p;
    p.line = t.LineOf();
    p.name = t.GetString("name");
    if (p.name.empty() || p.name.find_first_of("/,") != std::string::npos) {
      t.Fail("name", "must be non-empty and contain no '/' or ','");
    }
    if (!names.insert(p.name).second) t.Fail("name", "point '" + p.name + "' defined twice");
    p.body = t.GetString("body");
    const bool solid = t.Has("node") || t.Has("ip") || t.Has("at_m") || t.Has("component");
    if (!solid) {
      p.element_id = t.GetInt("element");
      p.xi = t.GetDouble("xi", 0.5);
      if (!(p.xi >= 0.0 && p.xi <= 1.0)) t.Fail("xi", "must lie in [0, 1]");
      if (t.Has("fibre") == (t.Has("y_m") || t.Has("z_m"))) {
        t.Fail("", "give either fibre = 'top' | 'bottom' | '+z' | '-z', or explicit y_m and z_m (a beam point), or "
                   "node, element and ip, or at_m (a solid point)");
      }
      if (t.Has("fibre")) {
        p.fibre = t.GetChoice("fibre", {"top", "bottom", "+z", "-z"});
      } else {
        p.explicit_offset = true;
        p.y_m = t.GetDouble("y_m", 0.0);
        p.z_m = t.GetDouble("z_m", 0.0);
      }
    } else {
      const int given = (t.Has("node") ? 1 : 0) + (t.Has("ip") ? 1 : 0) + (t.Has("at_m") ? 1 : 0);
      if (given != 1 || (t.Has("ip") != t.Has("element"))) {
        t.Fail("", "a solid point is one of: node = ID; element = ID with ip = K; at_m = [x, y, z]");
      }
      if (t.Has("node")) {
        p.kind = PointKind::kSolidNode;
        p.node_id = t.GetInt("node");
      } else if (t.Has("ip")) {
        p.kind = PointKind::kSolidIntegrationPoint;
        p.element_id = t.GetInt("element");
        p.ip = static_cast<int>(t.GetInt("ip"));
        if (p.ip < 1) t.Fail("ip", "integration points are numbered from 1");
      } else {
        p.kind = PointKind::kSolidCoordinates;
        const auto v = t.GetDoubles("at_m", 3);
        p.at_m = Eigen::Vector3d(v[0], v[1], v[2]);
      }
      std::vector<std::string> names(std::begin(kMeasureNames), std::end(kMeasureNames));
      const std::string measure = t.GetChoice("component", names, "vonmises");
      p.measure = static_cast<StressMeasure>(std::find(names.begin(), names.end(), measure) - names.begin());
    }
    t.RejectUnknownKeys();
    points.push_back(p);
  }
  root.RejectUnknownKeys();
  if (points.empty()) throw InputError(path + ": no [[points]]");
  return points;
}

}  // namespace flexstress
