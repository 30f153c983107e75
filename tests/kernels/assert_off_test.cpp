// This translation unit compiles DS_ASSERT out whatever the build defines, as Release
// does: before any include, so the header sees DELTASEEK_ASSERTS=0.
#undef DELTASEEK_ASSERTS
#define DELTASEEK_ASSERTS 0
#include "deltaseek/kernels/assert.h"

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

TEST(DsAssertTest, CompiledOutNeitherEvaluatesNorAborts) {
    int evaluated = 0;
    DS_ASSERT(++evaluated > 0, "a side effect that must not run");
    DS_ASSERT(++evaluated < 0, "false, and compiled out: no abort");
    EXPECT_EQ(evaluated, 0);
}

}  // namespace
}  // namespace deltaseek
