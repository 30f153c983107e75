#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/envelope.h"
#include "deltaseek/file_set.h"
#include "deltaseek/provenance.h"
#include "deltaseek/robot.h"
#include "deltaseek/scenario.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/study.h"
#include "deltaseek/tiled_sweep.h"

namespace deltaseek {

// The schema_version of every JSON document below (docs/schemas/).
inline constexpr int kJsonSchemaVersion = 1;

// JSON documents of the command-line contract (README "Usage"), two-space
// indented, numbers rounded to fixed decimals so the bytes do not depend on
// anything but the inputs. Each starts with "schema_version", "deltaseek" (version
// and commit), "command" and "inputs" (every file read with its SHA-256, and the
// options that change results): see docs/schemas/.
std::string poses_json(const Provenance& provenance, const CandidateSet& candidates,
                       const Robot& robot, const std::vector<SensorPose>& chassis,
                       const std::vector<SensorPose>& wrist);

// The document of poses_json() over every sensor pose of `candidates`, written piece
// by piece to `write` (about 1 MB at a time) as the poses are generated a tile at a
// time: the same bytes, in memory that does not grow with the pose count. `progress`
// (optional) gets (poses written, poses in all).
void write_poses_json(
    const Provenance& provenance, const CandidateSet& candidates, const Robot& robot,
    const std::function<void(std::string_view)>& write,
    const std::function<void(std::int64_t, std::int64_t)>& progress = {});

std::string envelope_json(const Provenance& provenance, const EnvelopeReport& report);

// What the sweep's table and JSON say of one change, so that they can be printed
// without loading the scenario (`deltaseek merge` prints them from part files).
struct ChangeLabel {
    std::string id;
    std::string observability_class;  // "" when the scenario gives none
    std::string type;                 // to_string(ChangeType)
    bool operator==(const ChangeLabel&) const = default;
};

// The labels of the scenario's changes, in scenario order.
std::vector<ChangeLabel> change_labels(const Scenario& scenario);

// The capability sweep of one or both embodiments. With two, "sensor" is "both",
// counts add up over the distinct poses of each and "per_sensor" holds each one.
std::string sweep_json(const Provenance& provenance,
                       const std::vector<Capability>& sweeps, const Scenario& scenario,
                       double seconds);

// The same document from tiled sweeps (sweep_tiled(), one part per embodiment over all
// its base poses): byte for byte what the Capability overload prints for those sweeps.
std::string sweep_json(const Provenance& provenance, const std::vector<SweepPart>& sweeps,
                       const Scenario& scenario, double seconds);
// The same from the changes' labels (change_labels()), as `deltaseek merge` prints it
// from part files without the scenario.
std::string sweep_json(const Provenance& provenance, const std::vector<SweepPart>& sweeps,
                       const std::vector<ChangeLabel>& changes, double seconds);

// The study document (README "deltaseek study"): per configuration and change the
// route outcome, the exhaustive capability, medians, path statistics, envelope and
// the routes. No timings, so the bytes depend on the inputs alone.
std::string study_json(const Provenance& provenance, const StudyResult& study,
                       const SceneBundle& bundle, const Robot& robot);

// The terminal summary of a study: observed changes per configuration and class,
// capability limits versus routing outcomes, distances and medians.
std::string study_summary(const StudyResult& study, const SceneBundle& bundle);

std::string paths_json(const Provenance& provenance, const PathStatistics& paths);

// Everything `deltaseek study --out DIR` writes: study.json, study.csv, study.md,
// index.html and the SVG figures.
FileSet study_files(const Provenance& provenance, const StudyResult& study,
                    const SceneBundle& bundle, const Robot& robot);

// The pose x change V matrix as CSV: one row per pose (sensor, base x, y, yaw,
// posture), one column per change, V to four decimals.
std::string visibility_matrix_csv(const std::vector<Capability>& sweeps,
                                  const CandidateSet& candidates, const Robot& robot,
                                  const Scenario& scenario);

// The same CSV in pieces, for streaming it tile by tile: the header line, then the
// rows of each tile's poses (columns of `counts`) in sweep order.
std::string visibility_matrix_header(const Scenario& scenario);
std::string visibility_matrix_rows(std::span<const SensorPose> poses,
                                   const EvidenceCounts& counts,
                                   const CandidateSet& candidates, const Robot& robot);

}  // namespace deltaseek
