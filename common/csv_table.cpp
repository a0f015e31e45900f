// CSV table reading.
#include "common/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace flexstress {

int CsvTable::Column(const std::string& name) const {
  for (size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == name) return static_cast<int>(k);
  }
  return -1;
}

int CsvTable::RequireColumn(const std::string& name) const {
  const int c = Column(name);
  if (c < 0) throw InputError(file + ": missing column '" + name + "'");
  return c;
}

std::string CsvTable::Meta(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : meta) {
    if (k == key) return v;
  }
  return fallback;
}

bool CsvTable::HasMeta(const std::string& key) const {
  for (const auto& kv : meta) {
    if (kv.first == key) return true;
  }
  return false;
}

CsvTable ReadCsvTable(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": file not found");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  CsvTable t;
  t.file = path;
  std::vector<std::vector<double>> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = Trim(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      const std::string body = Trim(s.substr(1));
      const auto colon = body.find(':');
      if (colon != std::string::npos) t.meta.emplace_back(Trim(body.substr(0, colon)), Trim(body.substr(colon + 1)));
      continue;
    }
    const auto cells = SplitCommas(s);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw InputError(AtLocation(path, line_no, "expected " + std::to_string(t.columns.size()) +
                                                     " columns, got " + std::to_string(cells.size())));
    }
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end == nullptr || *end != '\0') {
        throw InputError(AtLocation(path, line_no, "column '" + t.columns[c] + "': '" + cells[c] + "' is not a number"));
      }
      if (!std::isfinite(v)) {
        throw InputError(AtLocation(path, line_no, "column '" + t.columns[c] + "': value " + cells[c] +
                                                       " is not finite (NaN or Inf)"));
      }
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw InputError(path + ": no header line");
  if (rows.empty()) throw InputError(path + ": no data rows");
  t.values.resize(static_cast<long>(rows.size()), static_cast<long>(t.columns.size()));
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < t.columns.size(); ++c) t.values(static_cast<long>(r), static_cast<long>(c)) = rows[r][c];
  }
  return t;
}

}  // namespace flexstress
