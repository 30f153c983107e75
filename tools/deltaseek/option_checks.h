#pragma once

#include <string>

#include <deltaseek/tiled_sweep.h>
#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// Coordinates beyond this many metres from the origin are input errors.
inline constexpr double kCoordinateLimit = 1e6;

// The checks of every numeric command-line value. Each reads the text as given, so a
// value that is not a number, not finite or out of range becomes one line:
//   --spacing: must be a positive finite number, got 'nan'
//   --spacing: must be at least 0.01, got '1e-300'
// Bounds print as the shortest readable number (1e+06, not DBL_MAX's 309 digits).

// A finite number in [lo, hi].
CLI::Validator finite_in_range(double lo, double hi);
// A positive finite number in [min, max] (min > 0 is a sanity floor, e.g. 0.01 m).
CLI::Validator positive_in_range(double min, double max);
// A whole number in [lo, hi].
CLI::Validator whole_in_range(long long lo, long long hi);

// --shard K/N (sweep, compare): 1 <= K <= N <= kMaxShards, as the Share of index K - 1;
// InputError "--shard: must be K/N with 1 <= K <= N <= 1000000, got '5/4'" otherwise.
inline constexpr int kMaxShards = 1000000;
Share shard_named(const std::string& text);

// `value` with up to 6 significant digits: 0.01, 1000, 1e+06.
std::string readable_number(double value);

}  // namespace deltaseek::cli
