// The parallel element loop: results scattered in element order whatever the threads, and an
// exception from the element work rethrown as the one of the lowest element, after the batches
// before it were scattered and none after.
#include "fem/element_batches.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace flexstress::fem {
namespace {

TEST(ElementBatches, ScatterInElementOrder) {
  std::vector<int> order;
  ForEachElementBatch<long>(
      1000, [](int e) { return 3L * e; }, [&](int e, long v) {
        ASSERT_EQ(v, 3L * e);
        order.push_back(e);
      });
  ASSERT_EQ(order.size(), 1000u);
  for (int e = 0; e < 1000; ++e) EXPECT_EQ(order[static_cast<size_t>(e)], e);
}

TEST(ElementBatches, LowestFailingElementIsReported) {
  int scattered = 0;
  try {
    ForEachElementBatch<int>(
        1000,
        [](int e) {
          if (e == 700 || e == 300 || e == 301) throw std::runtime_error("element " + std::to_string(e));
          return e;
        },
        [&](int, int) { ++scattered; });
    FAIL() << "no exception";
  } catch (const std::runtime_error& err) {
    EXPECT_STREQ(err.what(), "element 300");
  }
  EXPECT_EQ(scattered, 256);  // the first batch (elements 0-255); the one holding 300 is not scattered
}

}  // namespace
}  // namespace flexstress::fem
