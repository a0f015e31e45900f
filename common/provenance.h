// How a file was made: tool, version, effective options and the run summary, stored as root
// attributes of every output file (so every file says how it was made).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace flexstress {

class H5Writer;

struct Provenance {
  std::string tool;     ///< e.g. "flexstress-fea modes"
  std::string options;  ///< effective options, one "key = value" per line
  /// Summary figures ("n_modes" -> "8"), written as attributes `summary.<key>`.
  std::vector<std::pair<std::string, std::string>> summary;
};

/// Writes schema name/version and the provenance as attributes of "/".
void WriteHeader(H5Writer& w, const std::string& schema, long version, const Provenance& p);

/// FNV-1a 64-bit hash as 16 hex digits, over raw bytes (used for fingerprints and model hashes).
std::string HashBytes(const void* data, std::size_t size, std::string seed = "");

}  // namespace flexstress
