#pragma once

// SweepParts as flat int64 arrays, the form in which the MPI ranks send them to rank 0.
#include <cstdint>
#include <span>
#include <vector>

#include <deltaseek/deltaseek.h>

namespace deltaseek::cli {

// [part count, then per part: sensor, first_base, end_base, poses, the four
// VisibilityStats fields, change count n, admissible[n], best visible[n], best total[n]].
std::vector<std::int64_t> encode_parts(const std::vector<SweepPart>& parts);

// The parts encode_parts() wrote. Throws std::invalid_argument for an array that is
// not one (wrong length, a count out of range, an unknown sensor).
std::vector<SweepPart> decode_parts(std::span<const std::int64_t> data);

}  // namespace deltaseek::cli
