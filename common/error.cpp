// Error helpers: location prefixes and value checks written so that NaN fails.
#include "common/error.h"

#include <cmath>
#include <sstream>

namespace flexstress {

std::string AtLocation(const std::string& file, int line, const std::string& message) {
  std::ostringstream out;
  out << file;
  if (line > 0) out << ":" << line;
  out << ": " << message;
  return out.str();
}

void RequirePositive(double value, const std::string& what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream out;
    out << what << " must be a finite number > 0, got " << value;
    throw InputError(out.str());
  }
}

void RequireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) {
    std::ostringstream out;
    out << what << " must be finite, got " << value;
    throw InputError(out.str());
  }
}

}  // namespace flexstress
