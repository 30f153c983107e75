#pragma once

// --matrix under MPI: each rank streams the rows of its share to a file of its own
// beside FILE, and rank 0 writes FILE from them in sweep order (header, then per sensor
// every rank's rows in rank order), receiving the other ranks' rows over MPI in chunks,
// so no folder needs to be shared and memory stays O(chunk).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <deltaseek/deltaseek.h>

#include "io/atomic_file.h"

namespace deltaseek::cli {

// Where rank `rank` streams the rows of its share of --matrix `matrix`: a hidden file
// beside it, named after the rank and the process.
std::string rank_rows_path(const std::string& matrix, int rank);

// One rank's rows file: the CSV header, then one section per embodiment swept (in the
// order of the parts), rows()[s] lines each. Removed when destroyed, written or not.
class RankRows {
  public:
    explicit RankRows(std::string path) : path_(std::move(path)) {}
    ~RankRows();
    RankRows(const RankRows&) = delete;
    RankRows& operator=(const RankRows&) = delete;

    // What the sweep wrote: the header's bytes and each section's rows.
    void describe(std::size_t header_bytes, std::vector<std::int64_t> rows) {
        header_bytes_ = header_bytes;
        rows_ = std::move(rows);
    }
    const std::string& path() const { return path_; }
    std::size_t header_bytes() const { return header_bytes_; }
    const std::vector<std::int64_t>& rows() const { return rows_; }

  private:
    std::string path_;
    std::size_t header_bytes_ = 0;
    std::vector<std::int64_t> rows_;
};

// Every rank calls this together. Rank 0 appends the header and every rank's sections
// to `out` in sweep order and commits it; the others send theirs. Returns the exit code
// on rank 0 (0, 2 for a refused write, 1 for an unreadable rows file) and sets `error`
// to its line; 0 elsewhere. Rank 0 receives everything sent even after a failure, so
// no rank waits forever.
int gather_matrix(int rank, int ranks, const RankRows& mine, AtomicFileWriter* out,
                  std::string& error);

}  // namespace deltaseek::cli
