// The outcome enums' names (MissReason, EvidenceSource, SensingVerdict, SourceRole):
// to_string gives the word the reports write, from_string reads it back and rejects
// anything else with an ArgumentError naming the enum and the value and listing the known
// words.
#include <gtest/gtest.h>

#include <string>

#include "deltaseek/error.h"
#include "deltaseek/replay.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/study.h"
#include "study/sensing_comparison.h"

namespace deltaseek {
namespace {

template <class Enum>
std::string rejection(const std::string& text) {
    try {
        from_string<Enum>(text);
    } catch (const ArgumentError& e) {
        return e.what();
    }
    return "no error";
}

TEST(OutcomeEnums, MissReasonRoundTrips) {
    EXPECT_STREQ(to_string(MissReason::kCapability), "capability");
    EXPECT_STREQ(to_string(MissReason::kRouting), "routing");
    for (const MissReason reason : {MissReason::kCapability, MissReason::kRouting})
        EXPECT_EQ(from_string<MissReason>(to_string(reason)), reason);
}

TEST(OutcomeEnums, EvidenceSourceRoundTrips) {
    EXPECT_STREQ(to_string(EvidenceSource::kActual), "actual");
    EXPECT_STREQ(to_string(EvidenceSource::kNominal), "nominal");
    for (const EvidenceSource source :
         {EvidenceSource::kActual, EvidenceSource::kNominal})
        EXPECT_EQ(from_string<EvidenceSource>(to_string(source)), source);
}

TEST(OutcomeEnums, SensingVerdictRoundTrips) {
    EXPECT_STREQ(to_string(SensingVerdict::kHolds), "holds");
    EXPECT_STREQ(to_string(SensingVerdict::kDoesNotHold), "does not hold");
    EXPECT_STREQ(to_string(SensingVerdict::kNothingToRecover), "nothing to recover");
    for (const SensingVerdict verdict :
         {SensingVerdict::kHolds, SensingVerdict::kDoesNotHold,
          SensingVerdict::kNothingToRecover})
        EXPECT_EQ(from_string<SensingVerdict>(to_string(verdict)), verdict);
}

TEST(OutcomeEnums, SourceRoleRoundTrips) {
    EXPECT_STREQ(to_string(SourceRole::kScene), "scene");
    EXPECT_STREQ(to_string(SourceRole::kManifest), "manifest");
    EXPECT_STREQ(to_string(SourceRole::kScenario), "scenario");
    for (const SourceRole role :
         {SourceRole::kScene, SourceRole::kManifest, SourceRole::kScenario})
        EXPECT_EQ(from_string<SourceRole>(to_string(role)), role);
    EXPECT_EQ(rejection<SourceRole>("robot"),
              "SourceRole: unknown value 'robot' (known: scene, manifest, scenario)");
}

TEST(OutcomeEnums, UnknownWordsNameTheEnumAndTheKnownOnes) {
    EXPECT_EQ(rejection<MissReason>("route"),
              "MissReason: unknown value 'route' (known: capability, routing)");
    EXPECT_EQ(rejection<EvidenceSource>("Actual"),
              "EvidenceSource: unknown value 'Actual' (known: actual, nominal)");
    EXPECT_EQ(rejection<SensingVerdict>(""),
              "SensingVerdict: unknown value '' (known: holds, does not hold, nothing "
              "to recover)");
    try {
        from_string<MissReason>("none");
        FAIL() << "no error";
    } catch (const ArgumentError& e) {
        EXPECT_EQ(e.argument(), "MissReason");
        EXPECT_EQ(e.index(), -1);
    }
}

TEST(OutcomeEnums, VerdictFollowsTheCounts) {
    SensingComparison c;
    c.stations = 2;
    c.classes = {{"incidence", 1, 0, 1}, {"height", 1, 1, 1}, {"trivial", 1, 1, 1}};
    EXPECT_EQ(c.verdict(), SensingVerdict::kHolds);
    c.classes[1].continuous = 2;
    EXPECT_EQ(c.verdict(), SensingVerdict::kDoesNotHold);
    c.stations = 3;
    EXPECT_EQ(c.verdict(), SensingVerdict::kNothingToRecover);
}

}  // namespace
}  // namespace deltaseek
