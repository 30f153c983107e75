#include "scene/ifc_child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "deltaseek/error.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define DELTASEEK_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define DELTASEEK_SANITIZED 1
#endif
#endif

namespace deltaseek {
namespace {

// The child's reply: one status byte and an 8-byte length through the pipe, the
// payload in a memory file.
enum Status : char {
    kOk = 'K',           // payload: work()'s bytes
    kInputError = 'I',   // payload: "LINE\nmessage"
    kOutOfMemory = 'M',  // no payload
    kFailed = 'F',       // payload: what()
};

#ifdef DELTASEEK_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// The process's address space now (VmSize), bytes; 0 when unknown.
std::size_t address_space_bytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0;
    if (!(statm >> pages)) return 0;
    return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

bool write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// The payload goes to `payload_fd` (a memory file: the child never waits for the
// parent to drain a pipe), the status and length to `status_fd` last.
[[noreturn]] void child_main(int status_fd, int payload_fd,
                             std::size_t address_space_limit,
                             const std::function<std::string()>& work) {
    // A crash here is expected: die of the signal (not in a handler the parent
    // installed, a sanitizer's included) and leave no core file.
    for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
        ::signal(sig, SIG_DFL);
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);
    if (address_space_limit > 0) {
        const rlimit as{address_space_limit, address_space_limit};
        ::setrlimit(RLIMIT_AS, &as);
    }
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
        ::dup2(null, STDIN_FILENO);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
    }
    try {
        char status = kOk;
        std::string payload;
        try {
            payload = work();
        } catch (const InputError& e) {
            status = kInputError;
            payload = std::to_string(e.line()) + "\n" + e.message();
        } catch (const std::bad_alloc&) {
            status = kOutOfMemory;
            payload.clear();
        } catch (const std::exception& e) {
            status = kFailed;
            payload = e.what();
        } catch (...) {
            status = kFailed;
            payload = "unknown exception";
        }
        const std::uint64_t size = payload.size();
        char header[9];
        header[0] = status;
        std::memcpy(header + 1, &size, sizeof size);
        const bool sent = write_all(payload_fd, payload.data(), payload.size()) &&
                          write_all(status_fd, header, sizeof header);
        ::_exit(sent ? 0 : 3);
    } catch (...) {
        ::_exit(4);  // out of memory while reporting: the parent sees no reply
    }
}

}  // namespace

std::string run_in_child(const std::string& file, const std::string& reader,
                         const ChildLimits& limits,
                         const std::function<std::string()>& work) {
    std::size_t address_space_limit = 0;
    if (!kSanitized && limits.extra_address_space_bytes > 0) {
        if (const std::size_t now = address_space_bytes(); now > 0) {
            address_space_limit = now + limits.extra_address_space_bytes;
        }
    }
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("cannot create a pipe: ") +
                                 std::strerror(errno));
    }
    const int payload_fd = ::memfd_create("deltaseek-child-reply", MFD_CLOEXEC);
    if (payload_fd < 0) {
        const int error = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(std::string("cannot create a memory file: ") +
                                 std::strerror(error));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int error = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        ::close(payload_fd);
        throw std::runtime_error("cannot start a process for " + reader + ": " +
                                 std::strerror(error));
    }
    if (pid == 0) {
        ::close(fds[0]);
        child_main(fds[1], payload_fd, address_space_limit, work);
    }
    ::close(fds[1]);

    using Clock = std::chrono::steady_clock;
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(limits.wall_clock_s));
    const auto ms_left = [&] {
        return std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                     Clock::now())
            .count();
    };
    // The pipe ends (EOF) when the child exits; it sends only the 9-byte header.
    std::string header;
    bool timed_out = false;
    char buffer[64];
    for (;;) {
        const auto left = ms_left();
        if (left <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready =
            ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) {
            if (ready < 0) break;
            continue;
        }
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) break;  // the child is gone (or an error: judged by the status)
        if (header.size() < 9) header.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);

    int status = 0;
    bool killed = timed_out;
    if (killed) ::kill(pid, SIGKILL);
    for (;;) {
        const pid_t done = ::waitpid(pid, &status, killed ? 0 : WNOHANG);
        if (done == pid) break;
        if (done < 0 && errno != EINTR) {
            const int error = errno;
            ::close(payload_fd);
            throw std::runtime_error("cannot wait for the " + reader +
                                     " process: " + std::strerror(error));
        }
        if (done == 0) {
            if (ms_left() <= 0) {
                ::kill(pid, SIGKILL);
                killed = timed_out = true;
            } else {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        }
    }
    // The payload's size is checked before it is read into memory.
    struct stat payload_stat {};
    const bool have_size = ::fstat(payload_fd, &payload_stat) == 0;
    const auto payload_size =
        static_cast<std::uint64_t>(have_size ? payload_stat.st_size : 0);
    std::string reply;
    const bool too_big = payload_size > limits.max_reply_bytes;
    if (!timed_out && !too_big && have_size) {
        reply.resize(static_cast<std::size_t>(payload_size));
        std::size_t got = 0;
        while (got < reply.size()) {
            const ssize_t n = ::pread(payload_fd, reply.data() + got, reply.size() - got,
                                      static_cast<off_t>(got));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) break;
            got += static_cast<std::size_t>(n);
        }
        reply.resize(got);
    }
    ::close(payload_fd);

    const auto fail = [&](const std::string& why) -> InputError {
        return InputError(file, reader + " failed reading the file (" + why + ")");
    };
    if (timed_out) {
        std::ostringstream seconds;
        seconds << limits.wall_clock_s;
        throw InputError(file, reader + " did not finish reading the file in " +
                                   seconds.str() + " s and was stopped");
    }
    if (too_big) {
        throw InputError(file, reader + " returned " + std::to_string(payload_size) +
                                   " bytes of geometry for the file, more than the " +
                                   std::to_string(limits.max_reply_bytes) +
                                   " deltaseek reads");
    }
    if (WIFSIGNALED(status)) throw fail("signal " + std::to_string(WTERMSIG(status)));
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::uint64_t size = 0;
    if (header.size() == 9) std::memcpy(&size, header.data() + 1, sizeof size);
    if (code != 0 || header.size() != 9 || size != reply.size()) {
        throw fail("exit status " + std::to_string(code));
    }
    const char kind = header[0];
    switch (kind) {
        case kOk:
            return reply;
        case kInputError: {
            const std::size_t newline = reply.find('\n');
            const int line = std::atoi(reply.substr(0, newline).c_str());
            const std::string message =
                newline == std::string::npos ? reply : reply.substr(newline + 1);
            if (line > 0) throw InputError(file, line, message);
            throw InputError(file, message);
        }
        case kOutOfMemory:
            throw InputError(file,
                             reader + " ran out of memory reading the file (limit: " +
                                 std::to_string(limits.extra_address_space_bytes >> 20) +
                                 " MiB of address space)");
        default:
            throw InputError(file, reader + " failed reading the file: " + reply);
    }
}

}  // namespace deltaseek
