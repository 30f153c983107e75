#include "scene/ifc_child_process.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "sanitizers.h"

namespace deltaseek {
namespace {

using test::kAsan;

// The message run_in_child throws for `work`, or "" when it returns.
std::string failure(const std::function<std::string()>& work, ChildLimits limits = {}) {
    try {
        run_in_child("model.ifc", "assimp", limits, work);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(IfcChildProcess, ReturnsTheChildsBytes) {
    const std::string bytes("a\0b\nc", 5);
    EXPECT_EQ(run_in_child("model.ifc", "assimp", {}, [&] { return bytes; }), bytes);
    // Larger than a pipe's buffer.
    const std::string big(5 << 20, 'x');
    EXPECT_EQ(run_in_child("model.ifc", "assimp", {}, [&] { return big; }), big);
    EXPECT_EQ(run_in_child("model.ifc", "assimp", {}, [] { return std::string(); }), "");
}

TEST(IfcChildProcess, ReplySizeIsBounded) {
    ChildLimits limits;
    limits.max_reply_bytes = 1000;
    EXPECT_EQ(failure([] { return std::string(1001, 'x'); }, limits),
              "model.ifc: assimp returned 1001 bytes of geometry for the file, more than "
              "the 1000 deltaseek reads");
    EXPECT_EQ(
        run_in_child("model.ifc", "assimp", limits, [] { return std::string(1000, 'x'); })
            .size(),
        1000u);
}

TEST(IfcChildProcess, CrashIsAnInputError) {
    EXPECT_EQ(failure([]() -> std::string {
                  std::raise(SIGSEGV);
                  return "";
              }),
              "model.ifc: assimp failed reading the file (signal 11)");
    EXPECT_EQ(failure([]() -> std::string { std::abort(); }),
              "model.ifc: assimp failed reading the file (signal 6)");
    EXPECT_EQ(failure([]() -> std::string { ::_exit(7); }),
              "model.ifc: assimp failed reading the file (exit status 7)");
}

TEST(IfcChildProcess, ErrorsComeBackWithTheirLine) {
    EXPECT_EQ(failure([]() -> std::string { throw InputError("model.ifc", 12, "bad"); }),
              "model.ifc:12: bad");
    EXPECT_EQ(failure([]() -> std::string { throw InputError("model.ifc", "no line"); }),
              "model.ifc: no line");
    EXPECT_EQ(failure([]() -> std::string { throw std::runtime_error("odd"); }),
              "model.ifc: assimp failed reading the file: odd");
}

TEST(IfcChildProcess, WallClockLimitKillsTheChild) {
    ChildLimits limits;
    limits.wall_clock_s = 0.3;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(
        failure(
            [] {
                std::this_thread::sleep_for(std::chrono::seconds(30));
                return std::string();
            },
            limits),
        "model.ifc: assimp did not finish reading the file in 0.3 s and was stopped");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(IfcChildProcess, AddressSpaceLimit) {
    if (kAsan) GTEST_SKIP() << "RLIMIT_AS is not applied under AddressSanitizer";
    ChildLimits limits;
    limits.extra_address_space_bytes = std::size_t{256} << 20;
    // 1 GiB, touched, would succeed without the limit.
    EXPECT_EQ(failure(
                  [] {
                      std::vector<char> block(std::size_t{1} << 30, 1);
                      return std::string(1, block[12345]);
                  },
                  limits),
              "model.ifc: assimp ran out of memory reading the file (limit: 256 MiB of "
              "address space)");
    EXPECT_EQ(run_in_child("model.ifc", "assimp", limits,
                           [] {
                               std::vector<char> block(std::size_t{64} << 20, 1);
                               return std::string(1, block[12345]);
                           }),
              std::string(1, '\1'));
}

}  // namespace
}  // namespace deltaseek
