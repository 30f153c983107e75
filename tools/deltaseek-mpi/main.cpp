// deltaseek-mpi: `deltaseek sweep` and `deltaseek compare` over MPI ranks
// (docs/sweep.md "Across machines with MPI", docs/compare.md). Each rank computes its
// share (base poses, seeds); rank 0 puts the shares together in rank order and prints
// what deltaseek prints. Only rank 0 writes anything. Every rank meets the same
// collectives whatever failed where: the ranks first agree on the worst exit code, and
// only on success gather the results.
#include <mpi.h>

#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_main.h"
#include "command_registry.h"
#include "mpi_compare.h"
#include "mpi_sweep.h"
#include "rank_job.h"

namespace deltaseek::cli {
namespace {

const char* const kProgram = "deltaseek-mpi";

// The name of a deltaseek command that deltaseek-mpi does not run, if argv names one.
std::optional<std::string> refused_command(int argc, char** argv) {
    std::string name;
    for (int i = 1; i < argc && name.empty(); ++i) {
        if (argv[i][0] != '-') name = argv[i];
    }
    if (name.empty() || name == "sweep" || name == "compare") return std::nullopt;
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

int run(int argc, char** argv, const Rank& rank) {
    auto job = std::make_shared<RankJob>();
    CliResult result;
    if (const std::optional<std::string> name = refused_command(argc, argv)) {
        result = {2, std::string(kProgram) +
                         " runs sweep and compare; use deltaseek for " + *name};
    } else {
        const CliProgram program{
            kProgram,
            "deltaseek-mpi: `deltaseek sweep` and `deltaseek compare` split over MPI "
            "ranks; rank 0 prints what deltaseek prints (docs/sweep.md, "
            "docs/compare.md).",
            [&rank, &job](CLI::App& app) {
                add_mpi_sweep(app, rank, job);
                add_mpi_compare(app, rank, job);
            },
            rank.index == 0};
        result = run_commands(argc, argv, program);
    }

    // The worst exit code of any rank, which command each rank ran (none after --help
    // or --version) and whether it has --matrix rows: ranks started with different
    // command lines would otherwise meet different collectives, or wait for what
    // never comes.
    const int rows = job->matrix_rows ? 1 : 0;
    int agreed[5] = {result.exit_code, job->command, -job->command, rows, -rows};
    MPI_Allreduce(MPI_IN_PLACE, agreed, 5, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (agreed[0] == 0 && (agreed[1] != -agreed[2] || agreed[3] != -agreed[4])) {
        result = {1, std::string(kProgram) +
                         ": error: the ranks were not started with the same options"};
        agreed[0] = 1;
    }
    if (agreed[0] != 0) {
        const std::string line = failing_line(rank, agreed[0], result);
        if (rank.index == 0 && !line.empty()) std::cerr << line << "\n";
        return agreed[0];
    }
    if (job->command == 0) return 0;
    return job->reduce();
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
