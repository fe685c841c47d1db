// Slow variant of continuation_test.cpp (source, criterion and tolerance in continuation.hpp):
// Fr 0.22..0.32 in both directions, 100..600 encounter periods per point, through the hysteresis.
#include "continuation.hpp"

TEST(HprContinuationSlow, FrozenBoxBothDirections) {
  capsize::hpr_test::compare_continuation({0.2, 1.3, 0.04, 0.3, {0.22, 0.24, 0.26, 0.28, 0.30, 0.32}}, true, 100, 600);
}
