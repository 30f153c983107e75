#include "mpi_sweep.h"

#include <mpi.h>

#include <cstdint>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>

#include "io/atomic_file.h"

#include "cli_main.h"
#include "gather_to_root.h"
#include "matrix_gather.h"
#include "part_codec.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

const char* const kProgram = "deltaseek-mpi";

// What this rank's sweep left for the reduction: its options and outcome, and with
// --matrix its rows file and, on rank 0, the writer of FILE.
struct LocalSweep {
    SweepOptions options;
    std::optional<SweepOutcome> outcome;
    std::unique_ptr<AtomicFileWriter> matrix;
    std::unique_ptr<RankRows> rows;
};

int reduce_and_print(const Rank& rank, const LocalSweep& local);

void add_sweep(CLI::App& app, const Rank& rank, const std::shared_ptr<LocalSweep>& local,
               const std::shared_ptr<RankJob>& job) {
    CLI::App* command = app.add_subcommand(
        "sweep",
        "`deltaseek sweep` split over the MPI ranks: each rank sweeps its share of the "
        "base poses, rank 0 adds the exact counts and prints the same table or JSON.");
    add_sweep_options(*command, local->options);
    command->callback([rank, local, job] {
        SweepOptions options = local->options;
        if (!options.matrix.empty()) {
            // Every rank checks FILE's folder before tracing (the same one line as
            // deltaseek sweep); rank 0 keeps the writer for the gathered matrix.
            auto matrix = std::make_unique<AtomicFileWriter>(options.matrix);
            if (rank.index == 0) local->matrix = std::move(matrix);
            local->rows =
                std::make_unique<RankRows>(rank_rows_path(options.matrix, rank.index));
            options.matrix = local->rows->path();
        }
        if (rank.index != 0) options.scene.quiet = true;  // progress from rank 0 only
        local->outcome = sweep_share(options, Share{rank.index, rank.count});
        if (local->rows) {
            std::vector<std::int64_t> rows;
            for (const SweepPart& part : local->outcome->parts)
                rows.push_back(part.poses);
            local->rows->describe(
                visibility_matrix_header(local->outcome->inputs.scene.scenario).size(),
                std::move(rows));
        }
        job->command = kSweepJob;
        job->matrix_rows = local->rows != nullptr;
        job->reduce = [rank, local] { return reduce_and_print(rank, *local); };
    });
}

// Rank 0: the ranks' parts appended in rank order, exactly the parts of one sweep over
// every base pose.
std::vector<SweepPart> merged_parts(
    const std::vector<std::vector<std::int64_t>>& by_rank) {
    std::vector<SweepPart> merged = decode_parts(by_rank.front());
    for (std::size_t r = 1; r < by_rank.size(); ++r) {
        const std::vector<SweepPart> next = decode_parts(by_rank[r]);
        if (next.size() != merged.size()) {
            throw std::logic_error("rank " + std::to_string(r) + " sent " +
                                   std::to_string(next.size()) + " sweep parts, rank 0 " +
                                   std::to_string(merged.size()));
        }
        for (std::size_t p = 0; p < merged.size(); ++p) merged[p].append(next[p]);
    }
    return merged;
}

// Rank 0 writes --matrix and prints the document of the merged parts; the slowest
// rank's sweep time is the time it reports. Every rank returns rank 0's exit code; rank
// 0 prints the line of a failure.
int reduce_and_print(const Rank& rank, const LocalSweep& local) {
    const SweepOutcome& outcome = *local.outcome;
    double slowest = outcome.seconds;
    MPI_Reduce(&outcome.seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    const std::vector<std::vector<std::int64_t>> by_rank =
        gather_to_root(rank, encode_parts(outcome.parts), MPI_INT64_T);
    int status = 0;
    std::string error;
    std::vector<SweepPart> parts;
    if (rank.index == 0) {
        try {
            parts = merged_parts(by_rank);
        } catch (const std::exception& e) {
            status = 1;
            error = std::string(kProgram) + ": error: " + e.what();
        }
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (status == 0 && local.rows) {
        status =
            gather_matrix(rank.index, rank.count, *local.rows, local.matrix.get(), error);
    }
    if (rank.index == 0 && status == 0) {
        try {
            emit(local.options.scene,
                 sweep_document(local.options, outcome.provenance, parts,
                                outcome.inputs.scene.scenario, slowest));
        } catch (const InputError& e) {
            status = 2;
            error = e.what();
        } catch (const std::exception& e) {
            status = 1;
            error = std::string(kProgram) + ": error: " + e.what();
        }
    }
    if (rank.index == 0 && !error.empty()) std::cerr << one_line(error) << "\n";
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

}  // namespace

void add_mpi_sweep(CLI::App& app, const Rank& rank, const std::shared_ptr<RankJob>& job) {
    auto local = std::make_shared<LocalSweep>();
    add_sweep(app, rank, local, job);
}

}  // namespace deltaseek::cli
