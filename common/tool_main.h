// The one place that maps exceptions to exit codes for every command-line tool:
// 0 ok, 1 usage or input error, 2 numerical failure.
#pragma once

#include <functional>

namespace flexstress {

/// Runs `body` and returns its exit code; an InputError prints "tool: error: ..." and gives 1,
/// a NumericalError (or anything else) prints "tool: numerical failure: ..." and gives 2.
int GuardedMain(const char* tool, const std::function<int()>& body);

/// Called first in main: re-executes the tool once with glibc's malloc asking for transparent huge
/// pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, read only at process start). On the VMs this runs
/// on, the first touch of fresh memory costs ~14 us per 4 KiB page; 2 MiB pages cut that 20 to 30
/// times, and a 100k-dof solid's fea run 1.2 times (docs/solid-elements.md §5). Nothing happens when the
/// kernel offers no huge pages on request, when the setting is already there, under valgrind, or
/// with FLEXSTRESS_HUGEPAGES=0; a failed exec carries on with small pages.
void RequestHugePages(char** argv);

}  // namespace flexstress
