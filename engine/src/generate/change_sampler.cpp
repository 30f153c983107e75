#include "deltaseek/change_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "deltaseek/error.h"
#include "generate/python_random.h"
#include "io/python_repr.h"

namespace deltaseek {
namespace {

// reference-pipeline §4: the weighted choice's weights; 0.25 for a type not listed.
double type_weight(const std::string& type) {
    if (type == "displaced") return 0.4;
    if (type == "rotated" || type == "missing" || type == "resized") return 0.2;
    return 0.25;
}

bool is_modifying(const std::string& type) {
    return type == "displaced" || type == "rotated" || type == "missing" ||
           type == "resized";
}

ChangeType change_type(const std::string& type) {
    if (type == "displaced") return ChangeType::kDisplaced;
    if (type == "rotated") return ChangeType::kRotated;
    if (type == "resized") return ChangeType::kResized;
    return ChangeType::kMissing;
}

std::string shown(double value) { return python_repr(value); }

// A bound as a person writes it: 1000, 6.28319.
std::string bound(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

void check_range(const char* option, const std::pair<double, double>& range, double max,
                 const char* unit) {
    const auto [lo, hi] = range;
    const std::string got = ", got " + shown(lo) + " " + shown(hi);
    if (!(lo >= 0.0 && hi <= max)) {
        throw InputError(option,
                         "MIN and MAX must be between 0 and " + bound(max) + unit + got);
    }
    if (lo > hi) throw InputError(option, "MIN must not exceed MAX" + got);
}

// The modifying types of options.types, in order (repeats kept: they are the
// weighted choice's population); `unexpected` is dropped as the reference does.
std::vector<std::string> modifying_types(const std::vector<std::string>& types) {
    std::vector<std::string> kept;
    for (const std::string& type : types) {
        if (is_modifying(type)) {
            kept.push_back(type);
        } else if (type != "unexpected") {
            throw InputError("--types",
                             "unknown change type '" + type +
                                 "' (expected displaced, rotated, missing or resized)");
        }
    }
    if (kept.empty()) {
        throw InputError("--types",
                         "no modifying type to draw (give one or more of displaced, "
                         "rotated, missing, resized; unexpected objects come from "
                         "--unexpected-rate)");
    }
    return kept;
}

void validate(const Scene& nominal, const SamplerOptions& options) {
    if (options.seed < 0) {
        throw InputError("--seed", "must be a whole number from 0 to 2147483647, got " +
                                       std::to_string(options.seed));
    }
    if (!(options.density >= 0.0 && options.density <= 1.0)) {
        throw InputError("--density",
                         "must be between 0 and 1, got " + shown(options.density));
    }
    if (!(options.unexpected_rate >= 0.0 && options.unexpected_rate <= 1e3)) {
        throw InputError("--unexpected-rate", "must be between 0 and 1000, got " +
                                                  shown(options.unexpected_rate));
    }
    // Upper bounds keep every sampled change readable by load_scenario: a rotation
    // within one turn, a displacement far inside 1e6 m, a resized element positive.
    check_range("--displacement-range", options.displacement_range, 1000.0, " m");
    check_range("--rotation-range", options.rotation_range, 2.0 * std::numbers::pi,
                " rad");
    check_range("--scale-range", options.scale_range, 10.0, "");
    if (options.id.empty()) throw InputError("--id", "must not be empty");
    if (nominal.elements.empty()) {
        throw InputError(nominal.path.empty() ? std::string("scene") : nominal.path,
                         "the manifest has no elements: nothing to sample");
    }
}

std::string numbered(const char* prefix, std::size_t i) {
    char text[32];
    std::snprintf(text, sizeof text, "%03zu", i);
    return prefix + std::string(text);
}

// The ids unexpected-000 .. unexpected-{extra-1} the sampler adds must be free.
void require_free_object_ids(const Scene& nominal, std::size_t extra) {
    const std::string prefix = "unexpected-";
    for (const Element& e : nominal.elements) {
        if (e.id.rfind(prefix, 0) != 0 || e.id.size() > prefix.size() + 19) continue;
        const std::string digits = e.id.substr(prefix.size());
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
            continue;
        const std::size_t j = std::stoull(digits);
        if (j >= extra || numbered("unexpected-", j) != e.id) continue;
        throw InputError(nominal.path.empty() ? std::string("scene") : nominal.path,
                         e.line,
                         "element id '" + e.id +
                             "' is taken: the sampler names its unexpected objects "
                             "unexpected-000, unexpected-001, ...");
    }
}

Eigen::Vector3d rounded6(double x, double y, double z) {
    return {python_round(x, 6), python_round(y, 6), python_round(z, 6)};
}

// §4.4: the draws after the type and severity, in the reference's order.
void draw_parameters(PythonRandom& rng, const SamplerOptions& options, Change& change) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    switch (change.type) {
        case ChangeType::kDisplaced: {
            const auto [lo, hi] = options.displacement_range;
            const double m = rng.uniform(lo, hi);
            const double theta = rng.uniform(0.0, kTwoPi);
            const double v = rng.uniform(-0.25, 0.25) * m;
            change.translation = rounded6(m * std::cos(theta), m * std::sin(theta), v);
            break;
        }
        case ChangeType::kRotated: {
            const auto [lo, hi] = options.rotation_range;
            const double m = rng.uniform(lo, hi);
            const double roll = rng.uniform(-0.1, 0.1) * m;
            const double pitch = rng.uniform(-0.1, 0.1) * m;
            const double sign = rng.choice(2) == 0 ? -1.0 : 1.0;  // choice((-1, 1))
            change.rotation = rounded6(roll, pitch, sign * m);
            break;
        }
        case ChangeType::kResized: {
            const auto [lo, hi] = options.scale_range;
            const double c = rng.uniform(lo, hi);
            const std::size_t axis = static_cast<std::size_t>(rng.randrange(3));
            const double sign = rng.choice(2) == 0 ? -1.0 : 1.0;
            double factor = python_round(1.0 + sign * c, 6);
            if (factor <= 0.1) factor = python_round(1.0 + c, 6);
            change.scale_factors = Eigen::Vector3d::Ones();
            change.scale_factors[static_cast<Eigen::Index>(axis)] = factor;
            break;
        }
        case ChangeType::kMissing:
        case ChangeType::kUnexpected:
            break;
    }
}

Element unexpected_object(PythonRandom& rng, const Scene& nominal, std::size_t j) {
    const Element& anchor = nominal.elements[rng.choice(nominal.elements.size())];
    const double theta = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double r = rng.uniform(1.0, 2.5);
    const double size = python_round(rng.uniform(0.35, 0.9), 3);
    Element element;
    element.id = numbered("unexpected-", j);
    element.ifc_class = "IfcBuildingElementProxy";
    element.name = numbered("Unexpected site object ", j);
    element.pose.xyz = rounded6(anchor.pose.xyz.x() + r * std::cos(theta),
                                anchor.pose.xyz.y() + r * std::sin(theta), size / 2.0);
    element.pose.rpy = {0.0, 0.0, python_round(rng.uniform(0.0, std::numbers::pi), 6)};
    element.geometry.type = GeometryType::kBox;
    element.geometry.size = Eigen::Vector3d::Constant(size);
    element.rgba = {0.55, 0.28, 0.08, 1.0};
    element.is_static = true;
    element.collision = true;
    return element;
}

}  // namespace

Scenario sample_changes(const Scene& nominal, const SamplerOptions& options) {
    validate(nominal, options);
    const std::vector<std::string> types = modifying_types(options.types);
    std::vector<double> weights;
    for (const std::string& type : types) weights.push_back(type_weight(type));
    const std::size_t n = nominal.elements.size();
    // Python's round() of a float: half to even, which nearbyint does in the default
    // rounding mode.
    const auto count = static_cast<std::size_t>(
        std::nearbyint(options.density * static_cast<double>(n)));
    const auto extra = static_cast<std::size_t>(
        std::nearbyint(options.unexpected_rate * static_cast<double>(n)));
    require_free_object_ids(nominal, extra);

    PythonRandom rng(static_cast<std::uint64_t>(options.seed));
    Scenario scenario;
    scenario.id = options.id;
    scenario.seed = options.seed;
    scenario.description = "Sampled at density " + python_repr(options.density) +
                           " with seed " + std::to_string(options.seed) + ".";
    scenario.density = options.density;
    scenario.unexpected_rate = options.unexpected_rate;

    std::vector<const Element*> targets;
    for (const std::size_t index : rng.sample(n, count))
        targets.push_back(&nominal.elements[index]);
    // sorted(key=id): UTF-8 byte order is codepoint order; ids are unique.
    std::sort(targets.begin(), targets.end(),
              [](const Element* a, const Element* b) { return a->id < b->id; });
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const std::string& type = types[rng.weighted_choice(weights)];
        Change change;
        change.type = change_type(type);
        change.id = numbered((type + "-").c_str(), i);
        change.target = targets[i]->id;
        change.severity = python_round(rng.uniform(0.2, 0.95), 3);
        draw_parameters(rng, options, change);
        scenario.changes.push_back(std::move(change));
    }
    for (std::size_t j = 0; j < extra; ++j) {
        Change change;
        change.type = ChangeType::kUnexpected;
        change.id = numbered("unexpected-", j);
        change.severity = python_round(rng.uniform(0.2, 0.95), 3);
        change.element = unexpected_object(rng, nominal, j);
        change.target = change.element->id;
        scenario.changes.push_back(std::move(change));
    }
    return scenario;
}

}  // namespace deltaseek
