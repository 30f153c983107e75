#include "generate/python_random.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace deltaseek {
namespace {

// MT19937 (Matsumoto and Nishimura), as in CPython's Modules/_randommodule.c.
constexpr int kM = 397;
constexpr std::uint32_t kMatrixA = 0x9908b0dfU;
constexpr std::uint32_t kUpperMask = 0x80000000U;
constexpr std::uint32_t kLowerMask = 0x7fffffffU;

}  // namespace

PythonRandom::PythonRandom(std::uint64_t seed) {
    // random_seed(): the absolute value's 32-bit words, least significant first; a
    // zero seed is the one-word key [0].
    std::uint32_t key[2] = {static_cast<std::uint32_t>(seed),
                            static_cast<std::uint32_t>(seed >> 32)};
    init_by_array(std::span<const std::uint32_t>(key, (seed >> 32) != 0 ? 2 : 1));
}

void PythonRandom::init_genrand(std::uint32_t s) {
    state_[0] = s;
    for (int i = 1; i < kStateSize; ++i) {
        state_[i] = 1812433253U * (state_[i - 1] ^ (state_[i - 1] >> 30)) +
                    static_cast<std::uint32_t>(i);
    }
    index_ = kStateSize;
}

void PythonRandom::init_by_array(std::span<const std::uint32_t> key) {
    init_genrand(19650218U);
    int i = 1;
    std::size_t j = 0;
    for (std::size_t k = std::max<std::size_t>(kStateSize, key.size()); k > 0; --k) {
        state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1664525U)) +
                    key[j] + static_cast<std::uint32_t>(j);
        ++i;
        ++j;
        if (i >= kStateSize) {
            state_[0] = state_[kStateSize - 1];
            i = 1;
        }
        if (j >= key.size()) j = 0;
    }
    for (int k = kStateSize - 1; k > 0; --k) {
        state_[i] =
            (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1566083941U)) -
            static_cast<std::uint32_t>(i);
        ++i;
        if (i >= kStateSize) {
            state_[0] = state_[kStateSize - 1];
            i = 1;
        }
    }
    state_[0] = 0x80000000U;  // a non-zero initial array
}

std::uint32_t PythonRandom::next_uint32() {
    static constexpr std::uint32_t mag01[2] = {0U, kMatrixA};
    if (index_ >= kStateSize) {
        int kk = 0;
        for (; kk < kStateSize - kM; ++kk) {
            const std::uint32_t y =
                (state_[kk] & kUpperMask) | (state_[kk + 1] & kLowerMask);
            state_[kk] = state_[kk + kM] ^ (y >> 1) ^ mag01[y & 1U];
        }
        for (; kk < kStateSize - 1; ++kk) {
            const std::uint32_t y =
                (state_[kk] & kUpperMask) | (state_[kk + 1] & kLowerMask);
            state_[kk] = state_[kk + (kM - kStateSize)] ^ (y >> 1) ^ mag01[y & 1U];
        }
        const std::uint32_t y =
            (state_[kStateSize - 1] & kUpperMask) | (state_[0] & kLowerMask);
        state_[kStateSize - 1] = state_[kM - 1] ^ (y >> 1) ^ mag01[y & 1U];
        index_ = 0;
    }
    std::uint32_t y = state_[index_++];
    y ^= (y >> 11);
    y ^= (y << 7) & 0x9d2c5680U;
    y ^= (y << 15) & 0xefc60000U;
    y ^= (y >> 18);
    return y;
}

double PythonRandom::random() {
    // genrand_res53.
    const std::uint32_t a = next_uint32() >> 5;
    const std::uint32_t b = next_uint32() >> 6;
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

std::uint64_t PythonRandom::getrandbits(int k) {
    if (k < 0 || k > 64) {
        throw std::invalid_argument(
            "PythonRandom::getrandbits: k = " + std::to_string(k) + " is outside 0..64");
    }
    if (k == 0) return 0;  // CPython 3.9+: no draw
    if (k <= 32) return next_uint32() >> (32 - k);
    std::uint64_t value = 0;
    int shift = 0;
    for (int left = k; left > 0; left -= 32, shift += 32) {
        std::uint32_t word = next_uint32();
        if (left < 32) word >>= (32 - left);  // keeps the most significant bits
        value |= static_cast<std::uint64_t>(word) << shift;
    }
    return value;
}

std::uint64_t PythonRandom::randbelow(std::uint64_t n) {
    if (n == 0) throw std::invalid_argument("PythonRandom::randbelow: n must be >= 1");
    const int k = std::bit_width(n);  // n.bit_length(), not that of n - 1
    std::uint64_t r = getrandbits(k);
    while (r >= n) r = getrandbits(k);
    return r;
}

double PythonRandom::uniform(double a, double b) { return a + (b - a) * random(); }

std::size_t PythonRandom::choice(std::size_t size) {
    if (size == 0) throw std::invalid_argument("PythonRandom::choice: empty sequence");
    return static_cast<std::size_t>(randbelow(size));
}

std::vector<std::size_t> PythonRandom::sample(std::size_t n, std::size_t k) {
    if (k > n) {
        throw std::invalid_argument("PythonRandom::sample: k = " + std::to_string(k) +
                                    " is larger than the population of " +
                                    std::to_string(n));
    }
    std::vector<std::size_t> result(k);
    // setsize: the size of a small set minus that of an empty list; math.log(x, 4) is
    // log(x) / log(4) in doubles.
    double setsize = 21.0;
    if (k > 5) {
        setsize += std::pow(
            4.0, std::ceil(std::log(static_cast<double>(k * 3)) / std::log(4.0)));
    }
    if (static_cast<double>(n) <= setsize) {
        std::vector<std::size_t> pool(n);
        for (std::size_t i = 0; i < n; ++i) pool[i] = i;
        for (std::size_t i = 0; i < k; ++i) {
            const std::size_t j = static_cast<std::size_t>(randbelow(n - i));
            result[i] = pool[j];
            pool[j] = pool[n - i - 1];
        }
    } else {
        std::unordered_set<std::size_t> selected;
        selected.reserve(k);
        for (std::size_t i = 0; i < k; ++i) {
            std::size_t j = static_cast<std::size_t>(randbelow(n));
            while (selected.count(j) != 0) j = static_cast<std::size_t>(randbelow(n));
            selected.insert(j);
            result[i] = j;
        }
    }
    return result;
}

std::size_t PythonRandom::weighted_choice(std::span<const double> weights) {
    if (weights.empty()) {
        throw std::invalid_argument("PythonRandom::weighted_choice: no weights");
    }
    std::vector<double> cumulative(weights.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) cumulative[i] = sum += weights[i];
    const double total = cumulative.back();
    if (!(total > 0.0) || !std::isfinite(total)) {
        throw std::invalid_argument(
            "PythonRandom::weighted_choice: the weights must have a finite positive sum");
    }
    const double x = random() * total;
    // bisect_right(cumulative, x, 0, n - 1): the first index in [0, n-1) whose value
    // is greater than x, else n - 1.
    const auto last = cumulative.end() - 1;
    return static_cast<std::size_t>(std::upper_bound(cumulative.begin(), last, x) -
                                    cumulative.begin());
}

}  // namespace deltaseek
