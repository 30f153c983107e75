#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace deltaseek {

// CPython's random.Random(seed) for a non-negative integer seed, draw for draw
// (reference-pipeline §4, §16): the MT19937 generator of _randommodule.c seeded by
// init_by_array with the seed's 32-bit words (least significant first; [0] for 0),
// and the pure-Python methods of Lib/random.py (3.11) built on it. Every method
// consumes the generator exactly as CPython does, so a program that makes the same
// calls in the same order sees the same numbers. Not thread-safe: one stream, one
// caller.
class PythonRandom {
  public:
    explicit PythonRandom(std::uint64_t seed);

    // genrand_uint32: the next 32-bit output of MT19937.
    std::uint32_t next_uint32();
    // random(): (a >> 5, b >> 6) of two draws as a 53-bit fraction in [0, 1).
    double random();
    // getrandbits(k) for 0 <= k <= 64: one draw shifted right for k <= 32; above, one
    // draw per 32 bits, least significant word first, the last one keeping its top
    // k mod 32 bits (CPython on a little-endian machine).
    std::uint64_t getrandbits(int k);
    // _randbelow(n) for n >= 1: getrandbits(n.bit_length()) until it is below n.
    std::uint64_t randbelow(std::uint64_t n);
    // randrange(n) for n >= 1 (the one-argument form).
    std::uint64_t randrange(std::uint64_t n) { return randbelow(n); }
    // uniform(a, b) = a + (b - a) * random().
    double uniform(double a, double b);
    // choice(seq) for a sequence of `size` >= 1 items: the index seq[_randbelow(size)].
    std::size_t choice(std::size_t size);
    // sample(range(n), k) for 0 <= k <= n: the chosen indices in draw order. CPython's
    // two methods: a pool of n with swaps when n <= setsize, else rejection against
    // the set of indices already chosen; setsize = 21, plus 4**ceil(log(3k, 4)) when
    // k > 5.
    std::vector<std::size_t> sample(std::size_t n, std::size_t k);
    // choices(population, weights)[0] for one draw: the index
    // bisect_right(cum_weights, random() * total, 0, n - 1), cum_weights accumulated
    // in order and total = cum_weights[-1]. Weights must be finite with a positive sum.
    std::size_t weighted_choice(std::span<const double> weights);

  private:
    static constexpr int kStateSize = 624;
    void init_genrand(std::uint32_t s);
    void init_by_array(std::span<const std::uint32_t> key);

    std::uint32_t state_[kStateSize];
    int index_ = kStateSize + 1;
};

}  // namespace deltaseek
