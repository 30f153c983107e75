#include "deltaseek/kernels/assert.h"

#include <vector>

#include <gtest/gtest.h>

// DS_ASSERT as the build has it: on in the sanitizer builds (DELTASEEK_ASSERTS=1, the
// asan preset), compiled out in Release. assert_off_test.cpp checks the compiled-out form
// in every build.
namespace deltaseek {
namespace {

constexpr bool kAssertsOn =
#if defined(DELTASEEK_ASSERTS) && DELTASEEK_ASSERTS
    true;
#else
    false;
#endif

int checked_read(const std::vector<int>& buffer, int index) noexcept {
    DS_ASSERT(0 <= index && index < static_cast<int>(buffer.size()),
              "index inside the buffer");
    return index < static_cast<int>(buffer.size()) ? buffer[index] : -1;
}

// A failing assert in one iteration of an OpenMP loop, as in count_visible's team.
int read_in_team(const std::vector<int>& buffer, int reads) {
    int sum = 0;
#pragma omp parallel for num_threads(2) reduction(+ : sum)
    for (int i = 0; i < reads; ++i) sum += checked_read(buffer, i);
    return sum;
}

TEST(DsAssertTest, AHoldingInvariantPasses) {
    const std::vector<int> buffer = {4, 5, 6};
    EXPECT_EQ(checked_read(buffer, 2), 6);
    EXPECT_EQ(read_in_team(buffer, 3), 15);
}

TEST(DsAssertDeathTest, AbortsWithFileLineConditionAndMessage) {
    if (!kAssertsOn) {
        GTEST_SKIP() << "DS_ASSERT is compiled out in this build; DELTASEEK_SANITIZE=ON "
                        "(the asan preset) defines DELTASEEK_ASSERTS=1";
    }
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::vector<int> buffer = {4, 5, 6};
    EXPECT_DEATH(checked_read(buffer, 3),
                 "assert_test\\.cpp:[0-9]+: DS_ASSERT\\(0 <= index && index < "
                 "static_cast<int>\\(buffer\\.size\\(\\)\\)\\) failed: index inside the "
                 "buffer");
}

TEST(DsAssertDeathTest, AbortsInsideAnOpenMpRegion) {
    if (!kAssertsOn) {
        GTEST_SKIP() << "DS_ASSERT is compiled out in this build; DELTASEEK_SANITIZE=ON "
                        "(the asan preset) defines DELTASEEK_ASSERTS=1";
    }
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::vector<int> buffer = {4, 5, 6};
    EXPECT_DEATH(read_in_team(buffer, 8), "failed: index inside the buffer");
}

}  // namespace
}  // namespace deltaseek
