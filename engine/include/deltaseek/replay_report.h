#pragma once

#include <string>

#include "deltaseek/file_set.h"
#include "deltaseek/provenance.h"
#include "deltaseek/replay.h"

namespace deltaseek {

// The replay report (docs/replay.md, docs/schemas/replay.schema.json): the provenance
// header, then the reference's evaluate_run report (reference-pipeline §10) in its
// key order: summary, detection_rate_at_budget, budget_curve, detections,
// scenario_id, trajectory_id; then poses_scored and snapped_bases.
std::string replay_json(const Provenance& provenance, const ReplayResult& result);

// A readable report (Markdown): the summary, the rates at each budget and one row
// per change with its first viewpoint, sensor, evidence and distance.
std::string replay_markdown(const ReplayResult& result, const SceneBundle& bundle,
                            const Trajectory& trajectory, const ReplayOptions& options);

// Detections against metres driven (SVG): a step at each first detection, the budget
// marks, the total.
std::string replay_figure(const ReplayResult& result, const Trajectory& trajectory,
                          const ReplayOptions& options);

// What `deltaseek replay --out DIR` writes: replay.json, replay.md (the report, the
// figure and the provenance block), index.html (replay.md as a page, the figure
// inline) and figure_detection_distance.svg.
FileSet replay_files(const Provenance& provenance, const ReplayResult& result,
                     const SceneBundle& bundle, const Trajectory& trajectory,
                     const ReplayOptions& options);

}  // namespace deltaseek
