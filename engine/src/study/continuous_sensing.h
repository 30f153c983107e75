#pragma once

#include <vector>

#include "deltaseek/change_scoring.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/study.h"

namespace deltaseek {

// Senses along `result`'s route (docs/model.md §9): from the first station on, every
// sample_step metres of each driven leg (heading along the direction of travel, the
// wrist in the previous station's posture, `forward` before the first), the turn in
// place at each station from its arrival heading to the station's yaw (the shorter
// way, steps of at most turn_step, same posture), then the station itself as the
// stations-only study senses it. Every sample is scored with the station rules
// (wrist before chassis, V >= 0.05 on exact counts) against `evidence`; a change's
// distance is the driven metres from the first station to the first sample that
// observes it. Fills result.continuous_outcomes, continuous_detected and
// continuous_samples; needs result.legs and result.outcomes (the stations-only
// scoring, whose misses it keeps). The leg from the start is neither driven nor
// sensed here, as the distances start at the first station.
void sense_continuously(ConfigurationResult& result, const StudyResult& study,
                        const SceneBundle& bundle, const Robot& robot,
                        const std::vector<ChangeEvidence>& evidence,
                        const VisibilityEngine& actual, const StudyOptions& options);

}  // namespace deltaseek
