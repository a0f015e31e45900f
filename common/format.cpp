// Number formatting.
#include "common/format.h"

#include <cstdio>

namespace flexstress {

std::string FormatNumber(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace flexstress
