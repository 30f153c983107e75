// deltaseek-mpi's wire form of sweep parts (tools/deltaseek-mpi/part_codec.h): what
// rank 0 decodes is what the rank encoded, and a malformed array is refused.
#include "part_codec.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace deltaseek::cli {
namespace {

std::vector<SweepPart> two_parts() {
    SweepPart chassis;
    chassis.sensor = Sensor::kChassis;
    chassis.first_base = 4;
    chassis.end_base = 9;
    chassis.poses = 5;
    chassis.admissible = {3, 0};
    chassis.best = {{7, 54}, {0, 0}};
    chassis.stats = {270, 41, 41, 2};
    SweepPart wrist = chassis;
    wrist.sensor = Sensor::kWrist;
    wrist.poses = 25;
    wrist.admissible = {11, 1};
    wrist.best = {{18, 54}, {3, 27}};
    wrist.stats = {1350, 300, 299, 12};
    return {chassis, wrist};
}

TEST(MpiPartCodec, RoundTripKeepsEveryField) {
    const std::vector<SweepPart> parts = two_parts();
    const std::vector<std::int64_t> data = encode_parts(parts);
    // Worked out by hand: the count, then per part 9 fields and 3 x 2 per change.
    ASSERT_EQ(data.size(), 1u + 2u * (9u + 6u));
    EXPECT_EQ(data[0], 2);
    EXPECT_EQ(
        (std::vector<std::int64_t>(data.begin() + 1, data.begin() + 16)),
        (std::vector<std::int64_t>{0, 4, 9, 5, 270, 41, 41, 2, 2, 3, 0, 7, 0, 54, 0}));
    const std::vector<SweepPart> back = decode_parts(data);
    ASSERT_EQ(back.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) {
        EXPECT_EQ(back[p].sensor, parts[p].sensor);
        EXPECT_EQ(back[p].first_base, parts[p].first_base);
        EXPECT_EQ(back[p].end_base, parts[p].end_base);
        EXPECT_EQ(back[p].poses, parts[p].poses);
        EXPECT_EQ(back[p].admissible, parts[p].admissible);
        EXPECT_EQ(back[p].best, parts[p].best);
        EXPECT_EQ(back[p].stats.candidate_samples, parts[p].stats.candidate_samples);
        EXPECT_EQ(back[p].stats.surviving_samples, parts[p].stats.surviving_samples);
        EXPECT_EQ(back[p].stats.rays, parts[p].stats.rays);
        EXPECT_EQ(back[p].stats.rejected_targets, parts[p].stats.rejected_targets);
    }
    EXPECT_TRUE(decode_parts(encode_parts({})).empty());
}

TEST(MpiPartCodec, MalformedArraysAreRefused) {
    const std::vector<std::int64_t> data = encode_parts(two_parts());
    std::vector<std::int64_t> shorter(data.begin(), data.end() - 1);
    EXPECT_THROW(decode_parts(shorter), std::invalid_argument);
    std::vector<std::int64_t> longer = data;
    longer.push_back(0);
    EXPECT_THROW(decode_parts(longer), std::invalid_argument);
    std::vector<std::int64_t> sensor = data;
    sensor[1] = 7;
    EXPECT_THROW(decode_parts(sensor), std::invalid_argument);
    std::vector<std::int64_t> count = data;
    count[0] = 1000;
    EXPECT_THROW(decode_parts(count), std::invalid_argument);
    std::vector<std::int64_t> changes = data;
    changes[9] = -1;
    EXPECT_THROW(decode_parts(changes), std::invalid_argument);
    std::vector<std::int64_t> samples = data;
    samples[12] = std::int64_t{1} << 40;  // a best visible count beyond int
    EXPECT_THROW(decode_parts(samples), std::invalid_argument);
    EXPECT_THROW(decode_parts({}), std::invalid_argument);
}

}  // namespace
}  // namespace deltaseek::cli
