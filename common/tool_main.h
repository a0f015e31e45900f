// The one place that maps exceptions to exit codes for every command-line tool:
// 0 ok, 1 usage or input error, 2 numerical failure.
#pragma once

#include <functional>

namespace flexstress {

/// Runs `body` and returns its exit code; an InputError prints "tool: error: ..." and gives 1,
/// a NumericalError (or anything else) prints "tool: numerical failure: ..." and gives 2.
int GuardedMain(const char* tool, const std::function<int()>& body);

}  // namespace flexstress
