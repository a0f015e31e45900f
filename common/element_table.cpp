// Element tables in HDF5 files.
#include "common/element_table.h"

#include "common/h5_file.h"
#include "common/id_index.h"

namespace flexstress {

int ElementTable::Index(std::int64_t id) const { return IndexOfId(ids, id); }

void WriteElementTable(H5Writer& w, const std::string& group, const ElementTable& t) {
  w.Ints(group + "/element_ids", t.ids);
  w.Matrix(group + "/section", t.section, "");
  w.Attr(group + "/section", "columns", "E_Pa, A_m2, Iy_m4, Iz_m4, y_extreme_m, z_extreme_m");
  if (t.length_m.size()) w.Vector(group + "/element_length_m", t.length_m, "m");
  if (!t.end_node_ids.empty()) w.Ints(group + "/element_end_node_ids", t.end_node_ids);
}

ElementTable ReadElementTable(const H5Reader& r, const std::string& group, bool lengths_required) {
  ElementTable t;
  t.ids = r.Ints(group + "/element_ids");
  const long n = static_cast<long>(t.ids.size());
  t.section = r.Matrix(group + "/section", n, kNumSectionColumns);
  for (long e = 0; e < n; ++e) {
    for (int c : {kE, kA, kIy, kIz}) {
      if (!(t.section(e, c) > 0)) {
        r.Fail(group + "/section", "row " + std::to_string(e) + " (element " + std::to_string(t.ids[static_cast<size_t>(e)]) +
                                       "): E, A, Iy and Iz must be > 0");
      }
    }
  }
  if (lengths_required || r.Exists(group + "/element_length_m")) t.length_m = r.Vector(group + "/element_length_m", n);
  if (r.Exists(group + "/element_end_node_ids")) t.end_node_ids = r.Ints(group + "/element_end_node_ids", 2 * n);
  return t;
}

}  // namespace flexstress
