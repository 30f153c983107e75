#pragma once

// Runs an untrusted reader (assimp's IFC loader) in a forked child process, so
// that its crash, hang or memory blow-up becomes an InputError instead of taking
// deltaseek down (style.md: untrusted parsers run where their crash cannot take us
// down).

#include <cstddef>
#include <functional>
#include <string>

namespace deltaseek {

struct ChildLimits {
    // Wall-clock limit: the child is killed after this many seconds. The reference
    // building reads in about half a second.
    double wall_clock_s = 600.0;
    // Address space the child may add to what it inherits (RLIMIT_AS); 0 means no
    // limit. Not applied under AddressSanitizer, whose shadow memory needs terabytes
    // of address space.
    std::size_t extra_address_space_bytes = std::size_t{4} << 30;
    // Largest reply the parent reads (checked before it allocates).
    std::size_t max_reply_bytes = std::size_t{2} << 30;
};

// Forks; the child runs work(), writes the bytes it returns into a memory file
// (memfd) and its status into a pipe, then _exits; the parent waits on the pipe
// with the wall-clock limit and reads the reply after checking its size. work() runs
// alone in the child: it must not start threads (no OpenMP) and gets no stdin, stdout or
// stderr (all /dev/null). An InputError it throws is rethrown here with its line;
// std::bad_alloc means the address-space limit was hit.
//
// Throws InputError(file, ...) "READER failed reading the file (signal N)" for a
// child killed by a signal, "... (exit status N)" for one that exits without a
// reply, and says so when the wall-clock or memory limit stopped it. Throws
// std::runtime_error when the process cannot be started. The calling thread waits;
// other threads of the parent are not touched.
std::string run_in_child(const std::string& file, const std::string& reader,
                         const ChildLimits& limits,
                         const std::function<std::string()>& work);

}  // namespace deltaseek
