#pragma once

// Memory for distance fields.
//
// On the target machine (a paravirtualised guest) the first write to a fresh 4 kB
// page costs ~12 us, as much as computing a few hundred cells of a field. A Hall B
// field stored as doubles is 95 such pages, which cost more than the Dijkstra run.
// So fields are stored compactly (2 bytes a cell), the scratch buffers are kept per
// thread, and the large buffers come from blocks of whole 2 MiB pages with
// transparent huge pages requested (madvise), where a fresh page costs ~30 times
// less per byte. Without THP such blocks behave like any other allocation.

#include <cstddef>
#include <memory>
#include <mutex>

namespace deltaseek::path_memory {

std::size_t round_up(std::size_t n, std::size_t to);

// A 64-byte-aligned block of memory, contents unspecified. From 256 kB on it is
// whole 2 MiB pages (rounded up), mapped with transparent huge pages requested.
// Throws std::bad_alloc.
class PageBlock {
  public:
    explicit PageBlock(std::size_t bytes);
    ~PageBlock();
    PageBlock(const PageBlock&) = delete;
    PageBlock& operator=(const PageBlock&) = delete;

    std::byte* data() const { return data_; }
    std::size_t size() const { return size_; }

  private:
    std::size_t size_ = 0;
    std::byte* data_ = nullptr;
    bool mapped_ = false;
};

// Hands out 64-byte-aligned pieces of shared PageBlocks, bump-allocated: 2 MiB blocks
// for fields of 32 kB or more (21 Hall B fields a block), smaller ones for small
// grids. A block goes back to the system when the last field in it is dropped,
// except the current one, which starts over once no field uses it (after
// clear_cache, say), so its pages are written again rather than faulted in afresh.
// Thread-safe.
class FieldArena {
  public:
    struct Piece {
        std::shared_ptr<const PageBlock> block;
        std::byte* data = nullptr;
    };

    Piece allocate(std::size_t bytes);

  private:
    std::mutex mutex_;
    std::shared_ptr<const PageBlock> current_;
    std::size_t used_ = 0;
};

}  // namespace deltaseek::path_memory
