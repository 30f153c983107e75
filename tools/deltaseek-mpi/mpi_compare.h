#pragma once

// `deltaseek-mpi compare`: each rank runs the comparison on its share of the seeds
// (range_of_share over --seeds); rank 0 puts the runs together in seed order,
// summarises them and prints what `deltaseek compare` prints.
#include <memory>

#include <CLI/CLI.hpp>

#include "rank_job.h"

namespace deltaseek::cli {

inline constexpr int kCompareJob = 2;

void add_mpi_compare(CLI::App& app, const Rank& rank,
                     const std::shared_ptr<RankJob>& job);

}  // namespace deltaseek::cli
