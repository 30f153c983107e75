#include "path/page_memory.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace deltaseek::path_memory {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLargeBlock = std::size_t{256} << 10;  // THP from this size on

}  // namespace

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

PageBlock::PageBlock(std::size_t bytes) {
    bytes = round_up(std::max<std::size_t>(bytes, 1), 64);
#if defined(__linux__)
    if (bytes >= kLargeBlock) {
        size_ = round_up(bytes, kHugePage);
        // Map one huge page more, then unmap the ends so the block is aligned.
        const std::size_t mapped = size_ + kHugePage;
        void* map = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE,
                           MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (map == MAP_FAILED) throw std::bad_alloc();
        const auto base = reinterpret_cast<std::uintptr_t>(map);
        const std::uintptr_t aligned = round_up(base, kHugePage);
        if (aligned > base) ::munmap(map, aligned - base);
        const std::uintptr_t end = base + mapped;
        if (end > aligned + size_)
            ::munmap(reinterpret_cast<void*>(aligned + size_), end - aligned - size_);
        data_ = reinterpret_cast<std::byte*>(aligned);
        mapped_ = true;
#if defined(MADV_HUGEPAGE)
        ::madvise(data_, size_, MADV_HUGEPAGE);  // a request; failure is harmless
#endif
        return;
    }
#endif
    size_ = bytes;
    data_ = static_cast<std::byte*>(::operator new (size_, std::align_val_t{64}));
}

PageBlock::~PageBlock() {
#if defined(__linux__)
    if (mapped_) {
        ::munmap(data_, size_);
        return;
    }
#endif
    ::operator delete (data_, std::align_val_t{64});
}

FieldArena::Piece FieldArena::allocate(std::size_t bytes) {
    bytes = round_up(std::max<std::size_t>(bytes, 1), 64);
    std::lock_guard lock(mutex_);
    if (current_ && current_.use_count() == 1) {
        // Only this arena holds the block. The fence pairs with the release in
        // the last field's shared_ptr decrement: its reads of the block happen
        // before our writes.
        std::atomic_thread_fence(std::memory_order_acquire);
        used_ = 0;
    }
    if (!current_ || used_ + bytes > current_->size()) {
        const std::size_t block = bytes >= (std::size_t{32} << 10)
                                      ? std::max(bytes, kHugePage)
                                      : std::max(16 * bytes, std::size_t{4} << 10);
        current_ = std::make_shared<const PageBlock>(block);
        used_ = 0;
    }
    Piece piece{current_, current_->data() + used_};
    used_ += bytes;
    return piece;
}

}  // namespace deltaseek::path_memory
