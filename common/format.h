// Numbers in messages and summary attributes.
#pragma once

#include <string>

namespace flexstress {

/// printf-style formatting of one number, e.g. FormatNumber(v, "%.3g").
std::string FormatNumber(double v, const char* format = "%.6g");

}  // namespace flexstress
