#pragma once

#include <string>
#include <vector>

#include "deltaseek/provenance.h"
#include "deltaseek/report_page.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/study.h"

namespace deltaseek {

// The human-facing outputs of a study (`deltaseek study --out DIR`). Each is a pure
// function of its arguments: no file I/O, no clock, no locale, so the bytes depend on
// the inputs alone and two calls give identical strings. Every number comes from the
// StudyResult (and, for box sizes and names, the bundle and robot it was run on).
// `bundle` and `robot` must be those the study ran on: its change outcomes are in
// bundle.scenario order and its viewpoints' postures index robot.postures. Missing
// pieces (no capability sweep, fewer configurations) are reported as absent rather
// than failing. Thread-safe: nothing is shared.

// study.md: a short self-contained report in GitHub-flavoured Markdown: results
// summary (observed changes per configuration and class; each miss called a
// capability limit or a routing outcome with its admissible pose counts), a table
// per configuration x change, the exhaustive capability table, medians, path
// statistics, the vertical envelope, each route's stations, and links to the
// figures (![title](figure_*.svg)).
std::string study_markdown(const StudyResult& result, const SceneBundle& bundle,
                           const Robot& robot);
// study.md as `study --out` writes it: the report above, then provenance_markdown().
std::string study_markdown(const Provenance& provenance, const StudyResult& result,
                           const SceneBundle& bundle, const Robot& robot);

// index.html: the content of study.md as one self-contained HTML5 page
// (report_html()), the four figures embedded as inline SVG.
std::string study_html(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot);
// index.html as `study --out` writes it: the study.md with its provenance block.
std::string study_html(const Provenance& provenance, const StudyResult& result,
                       const SceneBundle& bundle, const Robot& robot);

// study.csv: a header, then one row per configuration x change (configurations in
// result order, changes in scenario order): configuration, deviation, class, type,
// detected, distance_m, resolved_by, best_visible_fraction, miss, admissible_poses
// (distinct poses of that configuration's embodiment(s) with V >= 0.05; for "both"
// the chassis + wrist sum). Empty cells for absent values; RFC 4180 quoting.
std::string study_csv(const StudyResult& result, const SceneBundle& bundle,
                      const Robot& robot);

// The four figures, in this order: figure_envelope.svg, figure_pose_share.svg,
// figure_distance.svg, figure_room_map.svg.
std::vector<Figure> study_figures(const StudyResult& result, const SceneBundle& bundle,
                                  const Robot& robot);

// Each figure on its own.
// Side view of both cameras' frusta at the far cutoff, the ceiling, the wrist-only
// band and the height-class changes.
Figure envelope_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot);
// Share of the distinct chassis and wrist poses that observe each change admissibly.
Figure pose_share_figure(const StudyResult& result, const SceneBundle& bundle,
                         const Robot& robot);
// Drivable distance to first observation per change and configuration, misses
// marked by cause, medians as reference lines.
Figure distance_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot);
// Top-down map: nominal elements, changes by class, candidate positions, the start
// and each configuration's route.
Figure room_map_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot);

}  // namespace deltaseek
