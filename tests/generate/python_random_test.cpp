// PythonRandom against CPython 3.11's random.Random: every literal below was printed
// by the python3 one-liner in the comment above it (floats through repr, which reads
// back to the same double).
#include "generate/python_random.h"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "io/python_repr.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

using Indices = std::vector<std::size_t>;

// python3 -c "import random; r=random.Random(S); print([repr(r.random()) for _ in
// range(3)])"
TEST(PythonRandom, RandomMatchesCPythonForOneAndTwoWordSeeds) {
    struct Case {
        std::uint64_t seed;
        double first, second, third;
    };
    const Case cases[] = {
        {0, 0.8444218515250481, 0.7579544029403025, 0.420571580830845},
        {1, 0.13436424411240122, 0.8474337369372327, 0.763774618976614},
        {42, 0.6394267984578837, 0.025010755222666936, 0.27502931836911926},
        {4294967301ULL, 0.15727238718789782, 0.2824866316461999, 0.6044540318498407},
        {9223372036854775807ULL, 0.3166448820870279, 0.631259308253863,
         0.8035542479972343},
    };
    for (const Case& c : cases) {
        PythonRandom rng(c.seed);
        EXPECT_EQ(rng.random(), c.first) << "seed " << c.seed;
        EXPECT_EQ(rng.random(), c.second) << "seed " << c.seed;
        EXPECT_EQ(rng.random(), c.third) << "seed " << c.seed;
    }
}

// python3 -c "import random; r=random.Random(1); [r.random() for _ in range(2000)];
//   print(repr(r.random()))"   (crosses the 624-word state regeneration 6 times)
TEST(PythonRandom, StreamStaysInStepOverManyRegenerations) {
    PythonRandom rng(1);
    for (int i = 0; i < 2000; ++i) rng.random();
    EXPECT_EQ(rng.random(), 0.3897357306683825);
}

// python3 -c "import random; print(random.Random(0).getrandbits(32),
//   random.Random(1).getrandbits(32))"
TEST(PythonRandom, FirstWordOfTheGenerator) {
    EXPECT_EQ(PythonRandom(0).next_uint32(), 3626764237U);
    EXPECT_EQ(PythonRandom(1).next_uint32(), 577090037U);
}

// python3 -c "import random; r=random.Random(3);
//   print([r.getrandbits(k) for k in (1,7,32,33,48,64)])"
TEST(PythonRandom, GetrandbitsBelowAndAboveOneWord) {
    PythonRandom rng(3);
    EXPECT_EQ(rng.getrandbits(1), 0U);
    EXPECT_EQ(rng.getrandbits(7), 75U);
    EXPECT_EQ(rng.getrandbits(32), 2337446730U);
    EXPECT_EQ(rng.getrandbits(33), 560161641U);
    EXPECT_EQ(rng.getrandbits(48), 169990149594101ULL);
    EXPECT_EQ(rng.getrandbits(64), 11542502259579130526ULL);
    EXPECT_EQ(rng.getrandbits(0), 0U);
    EXPECT_THROW(rng.getrandbits(65), std::invalid_argument);
}

// python3 -c "import random; r=random.Random(4); print(r.randrange(3),
//   r.randrange(10**6), r.randrange(2**40), r.randrange(1))"
// python3 -c "import random; r=random.Random(123456789);
//   print([r.randrange(7) for _ in range(20)])"
TEST(PythonRandom, RandrangeRejectsAboveN) {
    PythonRandom rng(4);
    EXPECT_EQ(rng.randrange(3), 0U);
    EXPECT_EQ(rng.randrange(1000000), 318031U);
    EXPECT_EQ(rng.randrange(1ULL << 40), 1053968044713ULL);
    EXPECT_EQ(rng.randrange(1), 0U);
    PythonRandom sevens(123456789);
    const std::vector<std::uint64_t> expected{5, 3, 4, 5, 6, 6, 4, 3, 2, 5,
                                              3, 3, 4, 2, 6, 3, 3, 4, 5, 1};
    for (const std::uint64_t value : expected) EXPECT_EQ(sevens.randrange(7), value);
    EXPECT_THROW(sevens.randbelow(0), std::invalid_argument);
}

// python3 -c "import random; r=random.Random(6); print(repr(r.uniform(0.2,0.95)),
//   repr(r.uniform(-0.25,0.25)), r.choice(range(2)), r.choice(range(131)))"
TEST(PythonRandom, UniformAndChoice) {
    PythonRandom rng(6);
    EXPECT_EQ(rng.uniform(0.2, 0.95), 0.7950050628212473);
    EXPECT_EQ(rng.uniform(-0.25, 0.25), 0.1609770211598634);
    EXPECT_EQ(rng.choice(2), 1U);
    EXPECT_EQ(rng.choice(131), 66U);
    EXPECT_THROW(rng.choice(0), std::invalid_argument);
}

// python3 -c "import random; print(random.Random(9).sample(range(N), K))"
TEST(PythonRandom, SampleBothMethodsAndTheirSwitchOver) {
    // Pool method (n <= setsize).
    EXPECT_EQ(PythonRandom(9).sample(7, 4), (Indices{3, 4, 2, 5}));
    EXPECT_EQ(PythonRandom(9).sample(7, 7), (Indices{3, 4, 2, 5, 0, 6, 1}));
    EXPECT_EQ(PythonRandom(9).sample(131, 26),
              (Indices{118, 95, 68, 35, 23, 110, 86, 0,  43, 64, 59, 114, 77,
                       10,  42, 70, 78, 89, 5,   93, 48, 21, 90, 57, 92,  54}));
    // k = 26: setsize = 21 + 4**ceil(log(78, 4)) = 277, so n = 277 swaps and n = 278
    // rejects (the two agree until the pool's first swap is drawn).
    EXPECT_EQ(PythonRandom(9).sample(277, 26),
              (Indices{237, 191, 136, 70, 95,  3,   173, 257, 276, 41,  171, 20,  194,
                       86,  231, 216, 80, 263, 121, 26,  56,  67,  129, 223, 236, 151}));
    EXPECT_EQ(PythonRandom(9).sample(278, 26),
              (Indices{237, 191, 136, 70,  95, 3,  173, 257, 41, 171, 20, 194, 86,
                       231, 216, 80,  121, 26, 56, 67,  259, 32, 196, 52, 149, 104}));
    // Set-rejection method; k <= 5 keeps setsize at 21.
    EXPECT_EQ(PythonRandom(9).sample(1000, 6), (Indices{474, 627, 382, 273, 141, 190}));
    EXPECT_EQ(PythonRandom(9).sample(50, 0), Indices{});
    EXPECT_THROW(PythonRandom(9).sample(3, 4), std::invalid_argument);
}

// python3 -c "import random; print(random.Random(2).sample(range(21),5),
//   random.Random(2).sample(range(22),5))"
// python3 -c "import random; print(random.Random(2).sample(range(300),40))"
TEST(PythonRandom, SampleSwitchOverForSmallK) {
    EXPECT_EQ(PythonRandom(2).sample(21, 5), (Indices{1, 2, 19, 11, 5}));
    EXPECT_EQ(PythonRandom(2).sample(22, 5), (Indices{1, 2, 11, 5, 21}));
    EXPECT_EQ(
        PythonRandom(2).sample(300, 40),
        (Indices{28,  46,  43,  184, 86,  157, 128, 108, 18,  297, 81,  220, 201, 260,
                 190, 278, 227, 257, 137, 14,  186, 238, 163, 194, 216, 269, 84,  286,
                 90,  120, 118, 12,  166, 88,  69,  261, 263, 93,  228, 212}));
}

// python3 -c "import random; print(random.Random(5).choices(range(4),
//   weights=[0.4,0.2,0.2,0.2], k=12))"
// python3 -c "import random; print(random.Random(5).choices(range(3),
//   weights=[0.2,0.2,0.2], k=12))"
TEST(PythonRandom, WeightedChoiceBisectsTheCumulativeWeights) {
    PythonRandom four(5);
    const double weights4[] = {0.4, 0.2, 0.2, 0.2};
    for (const std::size_t expected : {2, 2, 2, 3, 2, 3, 0, 1, 3, 2, 3, 0})
        EXPECT_EQ(four.weighted_choice(weights4), expected);
    PythonRandom three(5);
    const double weights3[] = {0.2, 0.2, 0.2};
    for (const std::size_t expected : {1, 2, 2, 2, 2, 2, 0, 1, 2, 1, 2, 0})
        EXPECT_EQ(three.weighted_choice(weights3), expected);
    const double zero[] = {0.0, 0.0};
    EXPECT_THROW(three.weighted_choice(zero), std::invalid_argument);
}

}  // namespace
}  // namespace deltaseek

namespace deltaseek {
namespace {

// Cross-check against the python3 on this machine, when there is one: 40 seeds (one-
// and two-word keys), each running random(), getrandbits(40), randrange, sample of
// a population size on either side of its switch-over, and weighted choices, in one
// stream.
TEST(PythonRandom, MatchesTheLocalPythonOnSeededInputs) {
    if (test::run_command("command -v python3").status != 0) GTEST_SKIP() << "no python3";
    const char* script =
        "import random\n"
        "seeds = [s * 7919 for s in range(30)] + [2**32 + s for s in range(5)] + "
        "[2**63 - 1 - s for s in range(5)]\n"
        "for s in seeds:\n"
        "    r = random.Random(s)\n"
        "    n = 5 + s % 400\n"
        "    k = s % min(n, 60)\n"
        "    out = [repr(r.random()), r.getrandbits(40), r.randrange(1000)]\n"
        "    out += r.sample(range(n), k)\n"
        "    out += r.choices(range(4), weights=[0.4, 0.2, 0.2, 0.2], k=5)\n"
        "    out.append(repr(r.uniform(0.15, 0.6)))\n"
        "    print(s, *out)\n";
    const std::string path = test::write_temp_file("python_random_check.py", script);
    const auto result = test::run_command("python3 " + path);
    ASSERT_EQ(result.status, 0) << result.err;
    std::istringstream lines(result.out);
    std::string line;
    int checked = 0;
    const double weights[] = {0.4, 0.2, 0.2, 0.2};
    while (std::getline(lines, line)) {
        std::istringstream in(line);
        std::uint64_t seed = 0;
        in >> seed;
        PythonRandom rng(seed);
        std::ostringstream ours;
        ours << seed;
        const auto number = [&ours](double value) { ours << ' ' << python_repr(value); };
        number(rng.random());
        ours << ' ' << rng.getrandbits(40) << ' ' << rng.randrange(1000);
        const std::uint64_t n = 5 + seed % 400;
        const std::uint64_t k = seed % std::min<std::uint64_t>(n, 60);
        for (const std::size_t index : rng.sample(n, k)) ours << ' ' << index;
        for (int i = 0; i < 5; ++i) ours << ' ' << rng.weighted_choice(weights);
        number(rng.uniform(0.15, 0.6));
        EXPECT_EQ(ours.str(), line);
        ++checked;
    }
    EXPECT_EQ(checked, 40);
}

}  // namespace
}  // namespace deltaseek
