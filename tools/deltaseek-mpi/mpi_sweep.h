#pragma once

// `deltaseek-mpi sweep`: each rank sweeps Share{rank, ranks} of the base poses; rank 0
// appends the parts in rank order and prints what `deltaseek sweep` prints.
#include <memory>

#include <CLI/CLI.hpp>

#include "rank_job.h"

namespace deltaseek::cli {

inline constexpr int kSweepJob = 1;

void add_mpi_sweep(CLI::App& app, const Rank& rank, const std::shared_ptr<RankJob>& job);

}  // namespace deltaseek::cli
