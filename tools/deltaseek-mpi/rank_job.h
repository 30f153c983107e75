#pragma once

// What a command of deltaseek-mpi leaves each rank once it has computed its share:
// which command ran, and how the ranks reduce and print its result together.
#include <functional>

namespace deltaseek::cli {

struct Rank {
    int index = 0;
    int count = 1;
};

struct RankJob {
    int command = 0;           // 0: none (--help, --version); else the command's own id
    bool matrix_rows = false;  // a rows file of sweep --matrix to gather
    // Called on every rank together once every rank's share succeeded: returns the
    // exit code, the same on every rank; only rank 0 writes.
    std::function<int()> reduce;
};

}  // namespace deltaseek::cli
