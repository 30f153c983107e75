// The seeded change sampler (reference-pipeline §4): the reference's own tests on
// demo_nominal, counts worked out by hand, the ERS acceptance against the reference
// tool's scenario, and every bad option.
#include "deltaseek/change_sampler.h"

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/manifest.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scenario_writer.h"
#include "deltaseek/synthetic_storey.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string demo_nominal() {
    return test::shared_reference_dir() +
           "/ros2_ws/src/deltaseek_gazebo/config/benchmarks/demo_nominal.yaml";
}
std::string ers_dir() { return test::shared_reference_dir() + "/generated/ers"; }

SamplerOptions with(int seed, double density, double rate = 0.05) {
    SamplerOptions options;
    options.seed = seed;
    options.density = density;
    options.unexpected_rate = rate;
    return options;
}

// A scene of `n` unit boxes in a row, ids e000, e001, ...
Scene row_of(int n) {
    Scene scene;
    for (int i = 0; i < n; ++i) {
        scene.elements.push_back(
            test::box_element("e" + std::to_string(1000 + i).substr(1),
                              {2.0 * i, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    }
    return scene;
}

std::size_t count_of(const Scenario& scenario, ChangeType type) {
    std::size_t n = 0;
    for (const Change& c : scenario.changes) n += c.type == type ? 1 : 0;
    return n;
}

class DemoSampler : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!std::filesystem::exists(demo_nominal()))
            GTEST_SKIP() << "no " << demo_nominal();
        nominal_ = load_manifest(demo_nominal());
        ASSERT_EQ(nominal_.elements.size(), 7u);
    }
    Scene nominal_;
};

// test_sampling_and_metrics.py: density 0 -> 0, 0.5 -> 4 (round(3.5) = 4), 1 -> 7.
// The figure: on the 110-element storey (seed 1), density 0.2 and rate 0.05
// give round(22.0) + round(5.5) = 22 + 6 = 28 deviations (5.5 rounds to even), and the
// scenario applies to it.
TEST(StoreySampler, DensityPointTwoGivesTwentyEight) {
    StoreyOptions storey;
    storey.seed = 1;
    const Scene nominal = generate_storey(storey);
    ASSERT_EQ(nominal.elements.size(), 110u);
    const Scenario scenario = sample_changes(nominal, with(1, 0.2, 0.05));
    ASSERT_EQ(scenario.changes.size(), 28u);
    std::size_t unexpected = 0;
    std::size_t missing = 0;
    for (const Change& change : scenario.changes) {
        unexpected += change.type == ChangeType::kUnexpected ? 1 : 0;
        missing += change.type == ChangeType::kMissing ? 1 : 0;
    }
    EXPECT_EQ(unexpected, 6u);
    EXPECT_EQ(apply_scenario(nominal, scenario).elements.size(), 110u + 6u - missing);
}

TEST_F(DemoSampler, DensityGivesTheRoundedCount) {
    EXPECT_EQ(sample_changes(nominal_, with(0, 0.0)).changes.size(), 0u);
    EXPECT_EQ(sample_changes(nominal_, with(0, 0.5)).changes.size(), 4u);
    EXPECT_EQ(sample_changes(nominal_, with(0, 1.0)).changes.size(), 7u);
}

TEST_F(DemoSampler, RateOneAloneGivesSevenUnexpected) {
    const Scenario scenario = sample_changes(nominal_, with(0, 0.0, 1.0));
    ASSERT_EQ(scenario.changes.size(), 7u);
    EXPECT_EQ(count_of(scenario, ChangeType::kUnexpected), 7u);
    for (std::size_t j = 0; j < 7; ++j) {
        const Change& c = scenario.changes[j];
        EXPECT_EQ(c.id, "unexpected-00" + std::to_string(j));
        ASSERT_TRUE(c.element.has_value());
        EXPECT_EQ(c.target, c.id);
        EXPECT_EQ(c.element->name, "Unexpected site object 00" + std::to_string(j));
        EXPECT_EQ(c.element->ifc_class, "IfcBuildingElementProxy");
        const double size = c.element->geometry.size.x();
        EXPECT_EQ(c.element->geometry.size, Eigen::Vector3d::Constant(size));
        EXPECT_GE(size, 0.35);
        EXPECT_LE(size, 0.9);
        EXPECT_EQ(c.element->pose.xyz.z(), size / 2.0);  // on the floor
        EXPECT_EQ(c.element->rgba, Eigen::Vector4d(0.55, 0.28, 0.08, 1.0));
        EXPECT_TRUE(c.element->is_static);
        EXPECT_TRUE(c.element->collision);
    }
}

TEST_F(DemoSampler, SameSeedSameScenarioOtherSeedOtherScenario) {
    const std::string first = scenario_yaml(sample_changes(nominal_, with(7, 0.5, 0.3)));
    const std::string again = scenario_yaml(sample_changes(nominal_, with(7, 0.5, 0.3)));
    const std::string other = scenario_yaml(sample_changes(nominal_, with(8, 0.5, 0.3)));
    EXPECT_EQ(first, again);
    // Only the header's seed would differ if the deviations were the same.
    EXPECT_NE(first.substr(first.find("deviations:")),
              other.substr(other.find("deviations:")));
}

TEST_F(DemoSampler, DensityOneSeedThreeApplies) {
    const Scenario scenario = sample_changes(nominal_, with(3, 1.0));
    ASSERT_EQ(scenario.changes.size(), 7u);
    const Scene actual = apply_scenario(nominal_, scenario);
    EXPECT_EQ(nominal_.elements.size(), 7u);
    EXPECT_EQ(actual.elements.size(), 7u - count_of(scenario, ChangeType::kMissing) +
                                          count_of(scenario, ChangeType::kUnexpected));
    // And the file written from it reads back against the same scene.
    const std::string path =
        test::write_temp_file("sampler/demo_s3.yaml", scenario_yaml(scenario));
    EXPECT_EQ(load_scenario(path, nominal_).changes.size(), 7u);
}

TEST_F(DemoSampler, DensityOneSeedFiveRepeatsNoTarget) {
    const Scenario scenario = sample_changes(nominal_, with(5, 1.0, 1.0));
    std::set<std::string> targets;
    for (const Change& c : scenario.changes) EXPECT_TRUE(targets.insert(c.target).second);
    EXPECT_EQ(targets.size(), 14u);
}

// Python's round() is half to even: 2.5 -> 2, 1.5 -> 2, 3.5 -> 4.
TEST(ChangeSampler, CountsRoundHalfToEven) {
    EXPECT_EQ(sample_changes(row_of(5), with(1, 0.5, 0.0)).changes.size(), 2u);
    EXPECT_EQ(sample_changes(row_of(3), with(1, 0.5, 0.0)).changes.size(), 2u);
    EXPECT_EQ(sample_changes(row_of(7), with(1, 0.5, 0.0)).changes.size(), 4u);
    EXPECT_EQ(sample_changes(row_of(5), with(1, 0.0, 0.5)).changes.size(), 2u);
    EXPECT_EQ(sample_changes(row_of(15), with(1, 0.0, 0.1)).changes.size(), 2u);
}

TEST(ChangeSampler, TargetsInIdOrderWithNumberedIds) {
    const Scenario scenario = sample_changes(row_of(12), with(4, 0.75, 0.0));
    ASSERT_EQ(scenario.changes.size(), 9u);
    for (std::size_t i = 0; i < scenario.changes.size(); ++i) {
        const Change& c = scenario.changes[i];
        EXPECT_EQ(c.id, std::string(to_string(c.type)) + "-00" + std::to_string(i));
        if (i > 0) {
            EXPECT_LT(scenario.changes[i - 1].target, c.target);
        }
        EXPECT_GE(c.severity, 0.2);
        EXPECT_LE(c.severity, 0.95);
    }
    EXPECT_EQ(scenario.id, "sampled");
    EXPECT_EQ(scenario.seed, 4);
    EXPECT_EQ(scenario.description, "Sampled at density 0.75 with seed 4.");
    EXPECT_EQ(scenario.density, 0.75);
    EXPECT_EQ(scenario.unexpected_rate, 0.0);
}

TEST(ChangeSampler, ParametersStayInTheirRanges) {
    SamplerOptions options = with(11, 1.0, 0.0);
    const Scenario scenario = sample_changes(row_of(200), options);
    ASSERT_EQ(scenario.changes.size(), 200u);
    for (const Change& c : scenario.changes) {
        switch (c.type) {
            case ChangeType::kDisplaced: {
                const double m = c.translation.head<2>().norm();
                EXPECT_GE(m, 0.15 - 1e-6) << c.id;
                EXPECT_LE(m, 0.60 + 1e-6) << c.id;
                EXPECT_LE(std::abs(c.translation.z()), 0.25 * m + 1e-6) << c.id;
                break;
            }
            case ChangeType::kRotated: {
                const double m = std::abs(c.rotation.z());
                EXPECT_GE(m, 0.10) << c.id;
                EXPECT_LE(m, 0.45) << c.id;
                EXPECT_LE(std::abs(c.rotation.x()), 0.1 * m + 1e-6) << c.id;
                break;
            }
            case ChangeType::kResized: {
                int changed = 0;
                for (int a = 0; a < 3; ++a) {
                    if (c.scale_factors[a] == 1.0) continue;
                    ++changed;
                    const double f = std::abs(c.scale_factors[a] - 1.0);
                    EXPECT_GE(f, 0.15 - 1e-6) << c.id;
                    EXPECT_LE(f, 0.45 + 1e-6) << c.id;
                }
                EXPECT_EQ(changed, 1) << c.id;
                break;
            }
            default:
                break;
        }
    }
    // Every type turns up with 200 draws; displaced (0.4) about twice as often.
    EXPECT_GT(count_of(scenario, ChangeType::kDisplaced),
              count_of(scenario, ChangeType::kRotated));
    EXPECT_GT(count_of(scenario, ChangeType::kMissing), 0u);
    EXPECT_GT(count_of(scenario, ChangeType::kResized), 0u);
}

TEST(ChangeSampler, TypesNarrowTheDrawAndUnexpectedIsLeftOut) {
    SamplerOptions only_missing = with(2, 1.0, 0.0);
    only_missing.types = {"missing", "unexpected"};
    const Scenario scenario = sample_changes(row_of(6), only_missing);
    EXPECT_EQ(count_of(scenario, ChangeType::kMissing), 6u);
    SamplerOptions plain = only_missing;
    plain.types = {"missing"};
    EXPECT_EQ(scenario_yaml(scenario), scenario_yaml(sample_changes(row_of(6), plain)));
}

// The ERS acceptance (issue 10): the reference tool's scenario, field for field.
class ErsSampler : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!std::filesystem::exists(ers_dir() + "/ers_deviations.yaml"))
            GTEST_SKIP() << "no " << ers_dir();
        nominal_ = load_manifest(ers_dir() + "/ers_nominal.yaml");
        SamplerOptions options = with(1, 0.2, 0.05);
        options.id = "ers_d20_s1";
        sampled_ = sample_changes(nominal_, options);
    }
    Scene nominal_;
    Scenario sampled_;
};

void expect_same_change(const Change& ours, const Change& theirs) {
    SCOPED_TRACE(theirs.id);
    EXPECT_EQ(ours.id, theirs.id);
    EXPECT_EQ(ours.type, theirs.type);
    EXPECT_EQ(ours.target, theirs.target);
    EXPECT_EQ(ours.severity, theirs.severity);
    EXPECT_EQ(ours.translation, theirs.translation);
    EXPECT_EQ(ours.rotation, theirs.rotation);
    EXPECT_EQ(ours.scale_factors, theirs.scale_factors);
    ASSERT_EQ(ours.element.has_value(), theirs.element.has_value());
    if (!theirs.element) return;
    const Element& a = *ours.element;
    const Element& b = *theirs.element;
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.ifc_class, b.ifc_class);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.pose.xyz, b.pose.xyz);
    EXPECT_EQ(a.pose.rpy, b.pose.rpy);
    EXPECT_EQ(a.geometry.type, b.geometry.type);
    EXPECT_EQ(a.geometry.size, b.geometry.size);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.is_static, b.is_static);
    EXPECT_EQ(a.collision, b.collision);
}

TEST_F(ErsSampler, EveryDeviationEqualsTheReferenceScenario) {
    const Scenario reference =
        load_scenario(ers_dir() + "/ers_deviations.yaml", nominal_);
    const std::string path =
        test::write_temp_file("sampler/ers_d20_s1.yaml", scenario_yaml(sampled_));
    const Scenario ours = load_scenario(path, nominal_);
    ASSERT_EQ(reference.changes.size(), 33u);
    ASSERT_EQ(sampled_.changes.size(), 33u);
    EXPECT_EQ(count_of(sampled_, ChangeType::kUnexpected), 7u);  // round(0.05 * 131)
    ASSERT_EQ(ours.changes.size(), 33u);
    for (std::size_t i = 0; i < 33; ++i) {
        expect_same_change(sampled_.changes[i], reference.changes[i]);
        expect_same_change(ours.changes[i], reference.changes[i]);
    }
    EXPECT_EQ(ours.id, reference.id);
    EXPECT_EQ(ours.seed, reference.seed);
    EXPECT_EQ(ours.description, reference.description);
    EXPECT_EQ(ours.density, reference.density);
    EXPECT_EQ(ours.unexpected_rate, reference.unexpected_rate);
}

TEST_F(ErsSampler, WrittenFileIsByteIdenticalToTheReference) {
    EXPECT_EQ(scenario_yaml(sampled_),
              test::read_file(ers_dir() + "/ers_deviations.yaml"));
}

struct BadOption {
    const char* name;
    void (*change)(SamplerOptions&);
    const char* message;
};

class ChangeSamplerBadOption : public ::testing::TestWithParam<BadOption> {};

TEST_P(ChangeSamplerBadOption, SaysWhichOptionAndWhy) {
    SamplerOptions options;
    GetParam().change(options);
    try {
        sample_changes(row_of(4), options);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), GetParam().message);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Options, ChangeSamplerBadOption,
    ::testing::Values(
        BadOption{"DensityAboveOne", [](SamplerOptions& o) { o.density = 1.5; },
                  "--density: must be between 0 and 1, got 1.5"},
        BadOption{"DensityNegative", [](SamplerOptions& o) { o.density = -0.1; },
                  "--density: must be between 0 and 1, got -0.1"},
        BadOption{"DensityNan", [](SamplerOptions& o) { o.density = std::nan(""); },
                  "--density: must be between 0 and 1, got .nan"},
        BadOption{"RateNegative", [](SamplerOptions& o) { o.unexpected_rate = -0.05; },
                  "--unexpected-rate: must be between 0 and 1000, got -0.05"},
        BadOption{"SeedNegative", [](SamplerOptions& o) { o.seed = -1; },
                  "--seed: must be a whole number from 0 to 2147483647, got -1"},
        BadOption{"DisplacementEmpty",
                  [](SamplerOptions& o) {
                      o.displacement_range = {0.6, 0.15};
                  },
                  "--displacement-range: MIN must not exceed MAX, got 0.6 0.15"},
        BadOption{"RotationEmpty",
                  [](SamplerOptions& o) {
                      o.rotation_range = {0.5, 0.4};
                  },
                  "--rotation-range: MIN must not exceed MAX, got 0.5 0.4"},
        BadOption{"ScaleEmpty",
                  [](SamplerOptions& o) {
                      o.scale_range = {0.3, 0.2};
                  },
                  "--scale-range: MIN must not exceed MAX, got 0.3 0.2"},
        BadOption{"DisplacementNegative",
                  [](SamplerOptions& o) {
                      o.displacement_range = {-0.1, 0.2};
                  },
                  "--displacement-range: MIN and MAX must be between 0 and 1000 m, got "
                  "-0.1 0.2"},
        BadOption{"RotationBeyondOneTurn",
                  [](SamplerOptions& o) {
                      o.rotation_range = {0.1, 7.0};
                  },
                  "--rotation-range: MIN and MAX must be between 0 and 6.28319 rad, got "
                  "0.1 7.0"},
        BadOption{"UnknownType",
                  [](SamplerOptions& o) {
                      o.types = {"displaced", "melted"};
                  },
                  "--types: unknown change type 'melted' (expected displaced, rotated, "
                  "missing or resized)"},
        BadOption{"NoModifyingType", [](SamplerOptions& o) { o.types = {"unexpected"}; },
                  "--types: no modifying type to draw (give one or more of displaced, "
                  "rotated, missing, resized; unexpected objects come from "
                  "--unexpected-rate)"},
        BadOption{"EmptyId", [](SamplerOptions& o) { o.id = ""; },
                  "--id: must not be empty"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ChangeSampler, SceneWithoutElementsIsRefused) {
    Scene empty;
    empty.path = "empty.yaml";
    try {
        sample_changes(empty, SamplerOptions{});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "empty.yaml: the manifest has no elements: nothing to sample");
    }
}

TEST(ChangeSampler, TakenUnexpectedIdIsRefused) {
    Scene scene = row_of(20);
    scene.path = "taken.yaml";
    scene.elements[3].id = "unexpected-000";
    scene.elements[3].line = 42;
    try {
        sample_changes(scene, with(0, 0.0, 0.05));  // one unexpected object
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "taken.yaml:42: element id 'unexpected-000' is taken: the sampler "
                  "names its unexpected objects unexpected-000, unexpected-001, ...");
    }
    // Without unexpected objects the id is no obstacle.
    EXPECT_NO_THROW(sample_changes(scene, with(0, 0.5, 0.0)));
}

}  // namespace
}  // namespace deltaseek
