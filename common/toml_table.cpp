// Strict TOML reading on top of toml11 3.7.
#include "common/toml_table.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/error.h"

namespace flexstress {

TomlTable TomlTable::ParseFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": file not found");
  try {
    return TomlTable(toml::parse(path), path, "");
  } catch (const toml::syntax_error& e) {
    throw InputError(path + ": TOML syntax error\n" + e.what());
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot parse: " + e.what());
  }
}

TomlTable TomlTable::ParseString(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  try {
    return TomlTable(toml::parse(in, name), name, "");
  } catch (const toml::syntax_error& e) {
    throw InputError(name + ": TOML syntax error\n" + e.what());
  }
}

TomlTable::TomlTable(toml::value value, std::string file, std::string context)
    : value_(std::move(value)), file_(std::move(file)), context_(std::move(context)) {
  if (!value_.is_table()) throw InputError(AtLocation(file_, LineOf(), "'" + context_ + "' must be a table"));
}

std::string TomlTable::Qualified(const std::string& key) const {
  if (context_.empty()) return key;
  if (key.empty()) return context_;
  return context_ + "." + key;
}

bool TomlTable::Has(const std::string& key) const { return value_.as_table().count(key) > 0; }

int TomlTable::LineOf(const std::string& key) const {
  const toml::value* v = &value_;
  if (!key.empty()) {
    auto it = value_.as_table().find(key);
    if (it == value_.as_table().end()) return static_cast<int>(value_.location().line());
    v = &it->second;
  }
  return static_cast<int>(v->location().line());
}

void TomlTable::Fail(const std::string& key, const std::string& message) const {
  throw InputError(AtLocation(file_, LineOf(key), Qualified(key) + ": " + message));
}

const toml::value& TomlTable::Find(const std::string& key) {
  auto it = value_.as_table().find(key);
  if (it == value_.as_table().end()) {
    throw InputError(AtLocation(file_, LineOf(), "missing key '" + Qualified(key) + "'"));
  }
  used_.insert(key);
  return it->second;
}

double TomlTable::ToDouble(const std::string& key, const toml::value& v) const {
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  throw InputError(AtLocation(file_, static_cast<int>(v.location().line()),
                              Qualified(key) + ": expected a number"));
}

double TomlTable::GetDouble(const std::string& key) {
  const double x = ToDouble(key, Find(key));
  if (!std::isfinite(x)) Fail(key, "must be finite");
  return x;
}

double TomlTable::GetDouble(const std::string& key, double fallback) {
  return Has(key) ? GetDouble(key) : fallback;
}

double TomlTable::GetPositive(const std::string& key) {
  const double x = GetDouble(key);
  if (!(x > 0.0)) {
    std::ostringstream out;
    out << "must be > 0, got " << x;
    Fail(key, out.str());
  }
  return x;
}

double TomlTable::GetPositive(const std::string& key, double fallback) {
  return Has(key) ? GetPositive(key) : fallback;
}

long TomlTable::GetInt(const std::string& key) {
  const toml::value& v = Find(key);
  if (!v.is_integer()) Fail(key, "expected an integer");
  return static_cast<long>(v.as_integer());
}

long TomlTable::GetInt(const std::string& key, long fallback) { return Has(key) ? GetInt(key) : fallback; }

bool TomlTable::GetBool(const std::string& key, bool fallback) {
  if (!Has(key)) return fallback;
  const toml::value& v = Find(key);
  if (!v.is_boolean()) Fail(key, "expected true or false");
  return v.as_boolean();
}

std::string TomlTable::GetString(const std::string& key) {
  const toml::value& v = Find(key);
  if (!v.is_string()) Fail(key, "expected a string");
  return v.as_string().str;
}

std::string TomlTable::GetString(const std::string& key, const std::string& fallback) {
  return Has(key) ? GetString(key) : fallback;
}

std::string TomlTable::GetChoice(const std::string& key, const std::vector<std::string>& allowed,
                                 const std::string& fallback) {
  if (!Has(key) && !fallback.empty()) return fallback;
  const std::string s = GetString(key);
  for (const auto& a : allowed) {
    if (s == a) return s;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("'" + a + "'");
  Fail(key, "'" + s + "' is not one of " + list);
}

std::vector<double> TomlTable::GetDoubles(const std::string& key, int size) {
  const toml::value& v = Find(key);
  if (!v.is_array()) Fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& x : v.as_array()) {
    out.push_back(ToDouble(key, x));
    if (!std::isfinite(out.back())) Fail(key, "entries must be finite");
  }
  if (size >= 0 && static_cast<int>(out.size()) != size) {
    Fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(out.size()));
  }
  return out;
}

std::vector<double> TomlTable::GetNumberOrArray(const std::string& key) {
  if (Has(key) && !value_.as_table().at(key).is_array()) return {GetDouble(key)};
  return GetDoubles(key);
}

std::vector<long> TomlTable::GetInts(const std::string& key) {
  const toml::value& v = Find(key);
  if (!v.is_array()) Fail(key, "expected an array of integers");
  std::vector<long> out;
  for (const auto& x : v.as_array()) {
    if (!x.is_integer()) Fail(key, "expected an array of integers");
    out.push_back(static_cast<long>(x.as_integer()));
  }
  return out;
}

std::vector<std::string> TomlTable::GetStrings(const std::string& key) {
  const toml::value& v = Find(key);
  if (!v.is_array()) Fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& x : v.as_array()) {
    if (!x.is_string()) Fail(key, "expected an array of strings");
    out.push_back(x.as_string().str);
  }
  return out;
}

std::vector<std::vector<double>> TomlTable::GetRows(const std::string& key, int row_size) {
  const toml::value& v = Find(key);
  if (!v.is_array()) Fail(key, "expected an array of arrays");
  std::vector<std::vector<double>> rows;
  for (const auto& row : v.as_array()) {
    const int line = static_cast<int>(row.location().line());
    if (!row.is_array()) throw InputError(AtLocation(file_, line, Qualified(key) + ": each entry must be an array"));
    std::vector<double> r;
    for (const auto& x : row.as_array()) r.push_back(ToDouble(key, x));
    if (row_size >= 0 && static_cast<int>(r.size()) != row_size) {
      throw InputError(AtLocation(file_, line, Qualified(key) + ": row " + std::to_string(rows.size() + 1) +
                                                   " has " + std::to_string(r.size()) + " entries, expected " +
                                                   std::to_string(row_size)));
    }
    for (double x : r) {
      if (!std::isfinite(x)) throw InputError(AtLocation(file_, line, Qualified(key) + ": entries must be finite"));
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

TomlTable TomlTable::GetTable(const std::string& key) {
  const toml::value& v = Find(key);
  if (!v.is_table()) Fail(key, "expected a table");
  return TomlTable(v, file_, Qualified(key));
}

std::vector<TomlTable> TomlTable::GetTableArray(const std::string& key) {
  std::vector<TomlTable> out;
  if (!Has(key)) return out;
  const toml::value& v = Find(key);
  if (!v.is_array()) Fail(key, "expected an array of tables ([[" + key + "]])");
  int index = 0;
  for (const auto& t : v.as_array()) {
    ++index;
    if (!t.is_table()) Fail(key, "expected an array of tables ([[" + key + "]])");
    out.emplace_back(t, file_, Qualified(key) + "[" + std::to_string(index) + "]");
  }
  return out;
}

void TomlTable::RejectUnknownKeys() const {
  for (const auto& [key, v] : value_.as_table()) {
    if (used_.count(key) == 0) {
      throw InputError(AtLocation(file_, static_cast<int>(v.location().line()),
                                  "unknown key '" + Qualified(key) + "'"));
    }
  }
}

}  // namespace flexstress
