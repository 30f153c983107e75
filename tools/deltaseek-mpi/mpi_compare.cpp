#include "mpi_compare.h"

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <deltaseek/comparison.h>
#include <deltaseek/deltaseek.h>

#include "cli_main.h"
#include "compare_run.h"
#include "gather_to_root.h"

namespace deltaseek::cli {
namespace {

const char* const kProgram = "deltaseek-mpi";

// Runs as bytes: integers and doubles bit for bit, so rank 0 summarises exactly the
// values the ranks computed.
class Writer {
  public:
    void integer(std::int64_t v) { raw(&v, sizeof v); }
    void real(double v) { raw(&v, sizeof v); }
    void text(const std::string& s) {
        integer(static_cast<std::int64_t>(s.size()));
        bytes_.append(s);
    }
    void run(const ComparisonRun& r) {
        text(r.planner);
        integer(static_cast<std::int64_t>(r.arm));
        integer(static_cast<std::int64_t>(r.distance));
        integer(r.seed);
        integer(r.tie_seed);
        text(r.status);
        real(r.spent);
        integer(r.found);
        integer(r.deviations);
        integer(r.viewpoints);
        for (const int n : r.at_budget) integer(n);
        integer(static_cast<std::int64_t>(r.curve.size()));
        for (const double v : r.curve) real(v);
        real(r.final_rate);
        integer(static_cast<std::int64_t>(r.bases.size()));
        for (const Eigen::Vector2d& b : r.bases) real(b.x()), real(b.y());
    }
    const std::string& bytes() const { return bytes_; }

  private:
    void raw(const void* p, std::size_t n) {
        bytes_.append(static_cast<const char*>(p), n);
    }
    std::string bytes_;
};

class Reader {
  public:
    Reader(const char* data, std::size_t size) : data_(data), size_(size) {}
    std::int64_t integer() {
        std::int64_t v;
        raw(&v, sizeof v);
        return v;
    }
    int small() { return static_cast<int>(integer()); }
    double real() {
        double v;
        raw(&v, sizeof v);
        return v;
    }
    std::size_t count() {
        const std::int64_t n = integer();
        if (n < 0 || static_cast<std::size_t>(n) > size_ - at_)
            throw std::runtime_error("comparison runs from a rank: bad count");
        return static_cast<std::size_t>(n);
    }
    std::string text() {
        const std::size_t n = count();
        std::string s(data_ + at_, n);
        at_ += n;
        return s;
    }
    ComparisonRun run() {
        ComparisonRun r;
        r.planner = text();
        r.arm = static_cast<ArmSetting>(integer());
        r.distance = static_cast<TravelModel>(integer());
        r.seed = small();
        r.tie_seed = small();
        r.status = text();
        r.spent = real();
        r.found = small();
        r.deviations = small();
        r.viewpoints = small();
        for (int& n : r.at_budget) n = small();
        r.curve.resize(count());
        for (double& v : r.curve) v = real();
        r.final_rate = real();
        r.bases.resize(count());
        for (Eigen::Vector2d& b : r.bases) {
            b.x() = real();
            b.y() = real();
        }
        return r;
    }
    bool done() const { return at_ == size_; }

  private:
    void raw(void* p, std::size_t n) {
        if (n > size_ - at_)
            throw std::runtime_error("comparison runs from a rank: too short");
        std::memcpy(p, data_ + at_, n);
        at_ += n;
    }
    const char* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

std::string encode_runs(const ComparisonResult* result) {
    Writer out;
    const std::vector<ComparisonRun> none;
    for (const std::vector<ComparisonRun>* runs :
         {result ? &result->runs : &none, result ? &result->tie_runs : &none}) {
        out.integer(static_cast<std::int64_t>(runs->size()));
        for (const ComparisonRun& run : *runs) out.run(run);
    }
    return out.bytes();
}

struct RankRuns {
    std::vector<ComparisonRun> runs, tie_runs;
};

RankRuns decode_runs(const char* data, std::size_t size) {
    Reader in(data, size);
    RankRuns decoded;
    for (std::vector<ComparisonRun>* runs : {&decoded.runs, &decoded.tie_runs}) {
        const std::int64_t n = in.integer();
        for (std::int64_t i = 0; i < n; ++i) runs->push_back(in.run());
    }
    if (!in.done()) throw std::runtime_error("comparison runs from a rank: too long");
    return decoded;
}

// What this rank's comparison left: its options, every seed of the comparison, the
// seeds of each rank, and its own result (none on a rank without seeds).
struct LocalCompare {
    CompareOptions options;
    std::vector<int> seeds;
    std::vector<std::int64_t> seeds_of_rank;
    int ties = 0;
    Provenance provenance;
    std::optional<ComparisonResult> result;
};

int reduce_and_print(const Rank& rank, const LocalCompare& local);

void add_compare(CLI::App& app, const Rank& rank,
                 const std::shared_ptr<LocalCompare>& local,
                 const std::shared_ptr<RankJob>& job) {
    CLI::App* command = app.add_subcommand(
        "compare",
        "`deltaseek compare` split over the MPI ranks: each rank runs its share of the "
        "seeds, rank 0 summarises every run and prints the same table or JSON (and "
        "--out folder).");
    add_compare_options(*command, local->options);
    command->callback([rank, local, job] {
        CompareInputs inputs = compare_inputs(local->options);
        ComparisonOptions& comparison = inputs.comparison;
        local->ties = random_tie_orders(comparison);
        local->provenance =
            compare_provenance(local->options, inputs.bundle, inputs.robot, comparison);
        // With --manifest and --scenario there is one scenario: rank 0 runs it all.
        local->seeds = comparison_seeds(inputs.bundle, comparison);
        const auto shares = static_cast<std::int64_t>(local->seeds.size());
        for (int r = 0; r < rank.count; ++r) {
            const BaseRange range = range_of_share(shares, Share{r, rank.count});
            local->seeds_of_rank.push_back(range.end - range.first);
        }
        const BaseRange mine = range_of_share(shares, Share{rank.index, rank.count});
        if (mine.end > mine.first) {
            if (comparison.sample_scenarios) {
                comparison.seeds.assign(local->seeds.begin() + mine.first,
                                        local->seeds.begin() + mine.end);
            }
            // Rank 0 shows the progress of its own share.
            ProgressLine progress(
                rank.index == 0 &&
                progress_wanted(local->options.quiet, stderr_is_terminal()));
            show_comparison_progress(progress, comparison);
            local->result = run_comparison(inputs.bundle, inputs.robot, comparison);
        }
        job->command = kCompareJob;
        job->reduce = [rank, local] { return reduce_and_print(rank, *local); };
    });
}

// Rank 0: its own result with every rank's runs, each (arm, distance, planner) block
// in seed order (rank 0's seeds, then rank 1's, ...), and their summary.
ComparisonResult merged_result(const LocalCompare& local,
                               const std::vector<std::string>& by_rank) {
    ComparisonResult result = *local.result;
    result.seeds = local.seeds;
    result.runs.clear();
    result.tie_runs.clear();
    std::vector<RankRuns> ranks;
    for (const std::string& bytes : by_rank)
        ranks.push_back(decode_runs(bytes.data(), bytes.size()));
    const std::size_t blocks =
        local.result->runs.size() / static_cast<std::size_t>(local.seeds_of_rank.front());
    const std::size_t ties = static_cast<std::size_t>(local.ties);
    for (std::size_t r = 0; r < ranks.size(); ++r) {
        const std::size_t seeds = static_cast<std::size_t>(local.seeds_of_rank[r]);
        if (ranks[r].runs.size() != blocks * seeds ||
            ranks[r].tie_runs.size() != blocks * seeds * ties) {
            throw std::logic_error("rank " + std::to_string(r) + " sent " +
                                   std::to_string(ranks[r].runs.size()) + " runs for " +
                                   std::to_string(seeds) + " seeds");
        }
    }
    for (std::size_t b = 0; b < blocks; ++b) {
        for (std::size_t r = 0; r < ranks.size(); ++r) {
            const std::size_t seeds = static_cast<std::size_t>(local.seeds_of_rank[r]);
            const auto& runs = ranks[r].runs;
            const auto& tie_runs = ranks[r].tie_runs;
            result.runs.insert(result.runs.end(), runs.begin() + b * seeds,
                               runs.begin() + (b + 1) * seeds);
            result.tie_runs.insert(result.tie_runs.end(),
                                   tie_runs.begin() + b * seeds * ties,
                                   tie_runs.begin() + (b + 1) * seeds * ties);
        }
    }
    summarize_comparison(result, local.ties);
    return result;
}

int reduce_and_print(const Rank& rank, const LocalCompare& local) {
    const std::vector<std::string> by_rank = gather_to_root(
        rank, encode_runs(local.result ? &*local.result : nullptr), MPI_BYTE);
    int status = 0;
    if (rank.index == 0) {
        try {
            emit_comparison(local.options.json, local.options.out, local.provenance,
                            merged_result(local, by_rank));
        } catch (const InputError& e) {
            status = 2;
            std::cerr << one_line(e.what()) << "\n";
        } catch (const std::exception& e) {
            status = 1;
            std::cerr << kProgram << ": error: " << one_line(e.what()) << "\n";
        }
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return status;
}

}  // namespace

void add_mpi_compare(CLI::App& app, const Rank& rank,
                     const std::shared_ptr<RankJob>& job) {
    auto local = std::make_shared<LocalCompare>();
    add_compare(app, rank, local, job);
}

}  // namespace deltaseek::cli
