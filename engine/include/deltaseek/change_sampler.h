#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deltaseek/scenario.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// What `deltaseek generate scenario` draws (reference-pipeline §4). The defaults
// are the reference sampler's (deviation_sampler.py).
struct SamplerOptions {
    int seed = 0;                   // random.Random(seed); 0 .. 2^31 - 1 (Scenario::seed)
    double density = 0.25;          // share of the elements that change, in [0, 1]
    double unexpected_rate = 0.05;  // unexpected objects per element, >= 0
    std::pair<double, double> displacement_range{0.15, 0.60};  // metres
    std::pair<double, double> rotation_range{0.10, 0.45};      // radians
    std::pair<double, double> scale_range{0.15, 0.45};         // fraction of the size
    // Change types to draw from, each with the reference weight (displaced 0.4,
    // rotated, missing and resized 0.2). `unexpected` is accepted and left out, as the
    // reference does: unexpected objects come from unexpected_rate alone. Order and
    // repeats matter (they are the weighted choice's population).
    std::vector<std::string> types{"displaced", "rotated", "missing", "resized"};
    std::string id = "sampled";  // the scenario's id
};

// A seeded change scenario for `nominal`, value for value the reference sampler's
// for the same manifest and options: one CPython random.Random(seed) stream
// (generate/python_random.h), round(density * N) targets by random.sample, sorted
// by id (codepoint order), a type, severity and parameters drawn per target in that
// order, then round(unexpected_rate * N) unexpected boxes beside random elements;
// counts round half to even, parameters are python-rounded to 3 (severity, size) or
// 6 decimals. Deviation ids are `{type}-{i:03d}` and `unexpected-{j:03d}`. Nothing
// is checked against walls or the building outline (§4.6): objects may overlap.
// The header carries density, unexpected_rate and "Sampled at density {d} with
// seed {s}." with d as Python's str(float). Throws InputError naming the option as
// the CLI spells it ("--density: must be between 0 and 1, got 1.5") for a density outside
// [0, 1], a negative or non-finite rate, a negative seed, an empty or negative
// range, an unknown type or no modifying type; "FILE: ..." for a scene with no
// elements or one that already holds an `unexpected-NNN` id the sampler would add.
Scenario sample_changes(const Scene& nominal, const SamplerOptions& options);

}  // namespace deltaseek
