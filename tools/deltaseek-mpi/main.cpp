// deltaseek-mpi: `deltaseek sweep` over MPI ranks (docs/sweep.md, "Across machines with
// MPI"). Each rank sweeps its share of the base poses; the exact parts go to rank 0,
// which appends them in rank order and prints what `deltaseek sweep` prints. Only
// rank 0 writes anything. Every rank meets the same collectives whatever failed where:
// the ranks first agree on the worst exit code, and only on success gather the parts.
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>

#include "cli_main.h"
#include "command_registry.h"
#include "part_codec.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

const char* const kProgram = "deltaseek-mpi";

struct Rank {
    int index = 0;
    int count = 1;
};

// What this rank's sweep left for the reduction: its options and outcome.
struct LocalSweep {
    SweepOptions options;
    std::optional<SweepOutcome> outcome;
};

void add_mpi_sweep(CLI::App& app, const Rank& rank,
                   const std::shared_ptr<LocalSweep>& local) {
    CLI::App* command = app.add_subcommand(
        "sweep",
        "`deltaseek sweep` split over the MPI ranks: each rank sweeps its share of the "
        "base poses, rank 0 adds the exact counts and prints the same table or JSON.");
    add_sweep_options(*command, local->options);
    command->callback([rank, local] {
        SweepOptions options = local->options;
        if (!options.matrix.empty()) {
            throw InputError("--matrix",
                             "deltaseek-mpi does not write the matrix (its rows would "
                             "all have to reach rank 0); use deltaseek sweep --matrix");
        }
        if (rank.index != 0) options.scene.quiet = true;  // progress from rank 0 only
        local->outcome = sweep_share(options, Share{rank.index, rank.count});
    });
}

// The name of a deltaseek command that deltaseek-mpi does not run, if argv names one.
std::optional<std::string> refused_command(int argc, char** argv) {
    std::string name;
    for (int i = 1; i < argc && name.empty(); ++i) {
        if (argv[i][0] != '-') name = argv[i];
    }
    if (name.empty() || name == "sweep") return std::nullopt;
    CLI::App all;
    add_registered_commands(all);
    for (const CLI::App* command : all.get_subcommands({})) {
        if (command->get_name() == name) return name;
    }
    return std::nullopt;
}

// The line of the lowest rank whose exit code is `worst`, on rank 0.
std::string failing_line(const Rank& rank, int worst, const CliResult& result) {
    int culprit = result.exit_code == worst ? rank.index : rank.count;
    MPI_Allreduce(MPI_IN_PLACE, &culprit, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (culprit == 0) return result.error;
    if (rank.index == culprit) {
        MPI_Send(result.error.data(), static_cast<int>(result.error.size()), MPI_CHAR, 0,
                 0, MPI_COMM_WORLD);
    }
    if (rank.index != 0) return "";
    MPI_Status status;
    MPI_Probe(culprit, 0, MPI_COMM_WORLD, &status);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string line(static_cast<std::size_t>(length), '\0');
    MPI_Recv(line.data(), length, MPI_CHAR, culprit, 0, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return line;
}

// Every rank's parts, on rank 0 in rank order (empty elsewhere).
std::vector<std::vector<std::int64_t>> gather_parts(const Rank& rank,
                                                    const std::vector<SweepPart>& parts) {
    const std::vector<std::int64_t> mine = encode_parts(parts);
    const int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(rank.count));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r)
        offsets[r] = offsets[r - 1] + lengths[r - 1];
    std::vector<std::int64_t> all(
        rank.index == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0);
    MPI_Gatherv(mine.data(), length, MPI_INT64_T, all.data(), lengths.data(),
                offsets.data(), MPI_INT64_T, 0, MPI_COMM_WORLD);
    std::vector<std::vector<std::int64_t>> by_rank;
    if (rank.index != 0) return by_rank;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
        by_rank.emplace_back(all.begin() + offsets[r],
                             all.begin() + offsets[r] + lengths[r]);
    }
    return by_rank;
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

// Rank 0 prints the document of the merged parts; the slowest rank's sweep time is the
// time it reports. Returns the exit code (and prints the line) of a failure.
int reduce_and_print(const Rank& rank, const LocalSweep& local) {
    const SweepOutcome& outcome = *local.outcome;
    double slowest = outcome.seconds;
    MPI_Reduce(&outcome.seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    const std::vector<std::vector<std::int64_t>> by_rank =
        gather_parts(rank, outcome.parts);
    if (rank.index != 0) return 0;
    try {
        const std::vector<SweepPart> parts = merged_parts(by_rank);
        emit(local.options.scene, sweep_document(local.options, outcome.provenance, parts,
                                                 outcome.inputs.scene.scenario, slowest));
    } catch (const InputError& e) {
        std::cerr << one_line(e.what()) << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << kProgram << ": error: " << one_line(e.what()) << "\n";
        return 1;
    }
    return 0;
}

int run(int argc, char** argv, const Rank& rank) {
    auto local = std::make_shared<LocalSweep>();
    CliResult result;
    if (const std::optional<std::string> name = refused_command(argc, argv)) {
        result = {2, std::string(kProgram) + " runs sweep; use deltaseek for " + *name};
    } else {
        const CliProgram program{
            kProgram,
            "deltaseek-mpi: `deltaseek sweep` split over MPI ranks; rank 0 prints what "
            "deltaseek sweep prints (docs/sweep.md).",
            [&rank, &local](CLI::App& app) { add_mpi_sweep(app, rank, local); },
            rank.index == 0};
        result = run_commands(argc, argv, program);
    }

    // The worst exit code of any rank, and whether each rank has a sweep to send (not
    // after --help or --version); mixed would be a fault of ours.
    int agreed[3] = {result.exit_code, local->outcome ? 1 : 0, local->outcome ? 0 : 1};
    MPI_Allreduce(MPI_IN_PLACE, agreed, 3, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (agreed[0] == 0 && agreed[1] == 1 && agreed[2] == 1) {
        result = {1,
                  std::string(kProgram) + ": error: some ranks swept and some did not"};
        agreed[0] = 1;
    }
    if (agreed[0] != 0) {
        const std::string line = failing_line(rank, agreed[0], result);
        if (rank.index == 0 && !line.empty()) std::cerr << line << "\n";
        return agreed[0];
    }
    if (agreed[1] == 0) return 0;

    int status = reduce_and_print(rank, *local);
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

}  // namespace
}  // namespace deltaseek::cli

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    deltaseek::cli::Rank rank;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank.index);
    MPI_Comm_size(MPI_COMM_WORLD, &rank.count);
    const int status = deltaseek::cli::run(argc, argv, rank);
    MPI_Finalize();
    return status;
}
