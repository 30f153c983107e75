#pragma once

// The work limits of the commands that grow with the candidate grid (poses, paths,
// study): each estimates its work from the candidate positions, which are cheap to
// generate, and refuses at once, in one line with the estimate, when a limit is
// passed, before anything that grows with the work is allocated. The rates and
// sizes below are measured; docs/limits.md gives the commands that measured them.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// --max-pairs: pairs of candidate positions (paths, study: one drivable/straight-line
// ratio of 8 bytes each is kept until the SD is taken).
inline constexpr std::int64_t kDefaultMaxPairs = 50'000'000;       // paths
inline constexpr std::int64_t kDefaultStudyMaxPairs = 20'000'000;  // study
// --max-poses: base poses (positions x yaws).
inline constexpr std::int64_t kDefaultPosesMaxPoses = 1'000'000;  // poses --json
inline constexpr std::int64_t kDefaultStudyMaxPoses = 100'000;    // study (holds them)

// Measured (docs/limits.md, Release, 2 threads, the 2-core machine idle): `paths` costs a
// distance field per source position over the whole occupancy grid, and then a lookup and
// a ratio per pair; its time is fields x cells / kMeasuredFieldCellsPerSecond + pairs /
// kMeasuredPairsPerSecond.
inline constexpr double kMeasuredFieldCellsPerSecond = 3.6e8;
inline constexpr double kMeasuredPairsPerSecond = 9.4e7;
// Bytes per pair held by the path statistics (the ratios, until the SD is taken).
inline constexpr double kBytesPerPair = 8.0;
// `poses --json`: camera poses written per second, and bytes of JSON per pose.
inline constexpr double kMeasuredJsonPosesPerSecond = 5.6e5;
inline constexpr double kJsonBytesPerPose = 325.0;
// `study`: base poses per second (capability sweeps, planner visibility) and bytes
// held per base pose (every camera pose, its counts and visibility columns).
inline constexpr double kMeasuredStudyBasePosesPerSecond = 4.4e4;
inline constexpr double kStudyBytesPerBasePose = 5'100.0;

// --max-pairs N and --max-poses N, default the value `max_*` holds. `when` starts
// the help text ("with --json, ").
void add_max_pairs_option(CLI::App& command, std::int64_t& max_pairs);
void add_max_poses_option(CLI::App& command, std::int64_t& max_poses,
                          const std::string& when = "");

// "3.8e11", "1,770": counts for a person (grouped digits up to 1e7).
std::string count_text(double count);
// "9.4e7", "4.4e4", "7": a measured rate, two significant digits.
std::string rate_text(double value);
// "2.9 TB", "410 MB".
std::string bytes_text(double bytes);
// "~41 h", "~3 min", "~12 s", "<1 s".
std::string hours_text(double seconds);

// Throws InputError("deltaseek COMMAND", ...) naming the estimate and the limit when
// positions make more pairs than max_pairs. `grid_cells` is the occupancy grid's cell
// count (the cost of one distance field).
void require_pairs_within(const std::string& command, std::int64_t positions,
                          double grid_cells, std::int64_t max_pairs);
// Throws InputError("deltaseek COMMAND", ...) when base_poses > max_poses. `what`
// is the estimate's parenthesis ("50,400,000 camera poses, about 16 GB of JSON, ...").
void require_poses_within(const std::string& command, std::int64_t positions,
                          std::int64_t base_poses, std::int64_t max_poses,
                          const std::string& estimate);

}  // namespace deltaseek::cli
