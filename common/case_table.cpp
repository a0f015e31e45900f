// Case tables in HDF5 files.
#include "common/case_table.h"

#include <cmath>

#include "common/format.h"
#include "common/h5_file.h"

namespace flexstress {

void WriteCaseTable(H5Writer& w, const std::string& path, const std::string& labels_path, const std::vector<LoadCase>& cases) {
  const long n = static_cast<long>(cases.size());
  Eigen::MatrixXd table(n, 6);
  std::vector<std::string> labels;
  for (long c = 0; c < n; ++c) {
    const LoadCase& lc = cases[static_cast<size_t>(c)];
    table.row(c) << static_cast<int>(lc.kind), lc.mode, lc.j, lc.k, static_cast<double>(lc.node_id), lc.component;
    labels.push_back(lc.Label());
  }
  w.Matrix(path, table, "");
  w.Attr(path, "columns", "kind, mode, j, k, node_id, component (see docs/file-formats.md)");
  w.Strings(labels_path, labels);
}

std::vector<LoadCase> ReadCaseTable(const H5Reader& r, const std::string& path, int n_modes) {
  const Eigen::MatrixXd table = r.Matrix(path, -1, 6);
  std::vector<LoadCase> cases;
  for (long c = 0; c < table.rows(); ++c) {
    auto fail = [&](const std::string& what) { r.Fail(path, "row " + std::to_string(c) + ": " + what); };
    static const char* const kColumns[6] = {"kind", "mode", "j", "k", "node_id", "component"};
    for (int k = 0; k < 6; ++k) {
      if (table(c, k) != std::round(table(c, k))) fail("entries must be integers");
      // Before any conversion to int (undefined beyond its range): an index column is far smaller,
      // a node id an integer a double holds exactly.
      const double limit = k == 4 ? 9007199254740992.0 : 2147483647.0;
      if (!(std::abs(table(c, k)) <= limit)) {
        fail(std::string(kColumns[k]) + " = " + FormatNumber(table(c, k)) + " is out of range");
      }
    }
    LoadCase lc;
    const int kind = static_cast<int>(table(c, 0));
    if (kind < 0 || kind > kLastCaseKind) fail("unknown case kind " + std::to_string(kind));
    lc.kind = static_cast<CaseKind>(kind);
    lc.mode = static_cast<int>(table(c, 1));
    lc.j = static_cast<int>(table(c, 2));
    lc.k = static_cast<int>(table(c, 3));
    lc.node_id = static_cast<std::int64_t>(table(c, 4));
    lc.component = static_cast<int>(table(c, 5));
    switch (lc.kind) {
      case CaseKind::kRigid:
        if (lc.j < 0 || lc.j > 11) fail("rigid term " + std::to_string(lc.j) + " is not one of 0..11");
        break;
      case CaseKind::kDeformation:
        if (lc.j < 0 || lc.j > 2 || lc.k < 0 || lc.k > 2) fail("direction and component must be 0..2");
        [[fallthrough]];
      case CaseKind::kDeformationInPlane:
      case CaseKind::kDeformationCross:
      case CaseKind::kDeformationFixed:
      case CaseKind::kDeformationOutOfPlane:
        if (lc.mode < 0 || lc.mode >= n_modes) {
          fail("mode index " + std::to_string(lc.mode) + " outside the " + std::to_string(n_modes) + " modes");
        }
        break;
      case CaseKind::kNodalForce:
      case CaseKind::kNodalMoment:
        if (lc.component < 0 || lc.component > 2) fail("component " + std::to_string(lc.component) + " is not 0..2");
        break;
    }
    cases.push_back(lc);
  }
  return cases;
}

}  // namespace flexstress
