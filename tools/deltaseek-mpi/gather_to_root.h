#pragma once

// One gather for every reduction of deltaseek-mpi: each rank's buffer, on rank 0.
#include <mpi.h>

#include <cstddef>
#include <vector>

#include "rank_job.h"

namespace deltaseek::cli {

// Every rank's `mine`, on rank 0 in rank order (empty on the other ranks). `Buffer` is
// a contiguous container of `type` elements: std::string with MPI_BYTE, a
// std::vector<std::int64_t> with MPI_INT64_T. Every rank must call it.
template <class Buffer>
std::vector<Buffer> gather_to_root(const Rank& rank, const Buffer& mine,
                                   MPI_Datatype type) {
    const int length = static_cast<int>(mine.size());
    std::vector<int> lengths(static_cast<std::size_t>(rank.count));
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r)
        offsets[r] = offsets[r - 1] + lengths[r - 1];
    Buffer all(
        rank.index == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0,
        typename Buffer::value_type{});
    MPI_Gatherv(mine.data(), length, type, all.data(), lengths.data(), offsets.data(),
                type, 0, MPI_COMM_WORLD);
    std::vector<Buffer> by_rank;
    if (rank.index != 0) return by_rank;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
        by_rank.emplace_back(all.begin() + offsets[r],
                             all.begin() + offsets[r] + lengths[r]);
    }
    return by_rank;
}

}  // namespace deltaseek::cli
