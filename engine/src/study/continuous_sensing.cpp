#include "study/continuous_sensing.h"

#include <cmath>
#include <numbers>

#include "deltaseek/kinematics.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {
namespace {

// One base pose sensed along the route.
struct Sample {
    BasePose base;
    int posture = 0;        // the arm's posture there (index into Robot::postures)
    double distance = 0.0;  // driven metres from the first station
    int station = 0;        // the last station reached
};

// The arm's spawn posture, which it holds until the first station: `forward`, else the
// first posture of the robot file.
int spawn_posture(const Robot& robot) {
    for (int k = 0; k < static_cast<int>(robot.postures.size()); ++k) {
        if (robot.postures[k].name == "forward") return k;
    }
    return 0;
}

// `angle` in (-pi, pi].
double wrapped(double angle) {
    angle = std::remainder(angle, 2.0 * std::numbers::pi);
    return angle <= -std::numbers::pi ? angle + 2.0 * std::numbers::pi : angle;
}

std::vector<Sample> route_samples(const ConfigurationResult& result,
                                  const StudyResult& study, const Robot& robot,
                                  const ContinuousSensingOptions& options) {
    std::vector<Sample> samples;
    const std::vector<RouteStation>& stations = result.route.stations;
    int posture = spawn_posture(robot);
    for (int s = 0; s < static_cast<int>(stations.size()); ++s) {
        const Viewpoint& viewpoint = study.poses.viewpoints[stations[s].viewpoint];
        const BasePose& station = study.poses.candidates.base_pose(viewpoint.base_pose);
        const DrivenPath& leg = result.legs.at(s);
        // Arriving: the heading of the last move, or (no move) the heading it had.
        double heading = s > 0 ? samples.back().base.yaw : station.yaw;
        if (leg.length > 0.0) {
            const std::vector<PathSample> along = sample_path(leg, options.sample_step);
            heading = along.back().yaw;
            // Leg 0, from the start, is not sensed; the others are, between their ends
            // (the previous station was sensed, the arrival is the turn's first pose).
            if (s > 0) {
                const double from = stations[s - 1].cumulative;
                for (std::size_t k = 1; k + 1 < along.size(); ++k) {
                    BasePose base;
                    base.xy = along[k].xy;
                    base.yaw = along[k].yaw;
                    samples.push_back(
                        {base, posture,
                         std::min(from + along[k].arclength, stations[s].cumulative),
                         s - 1});
                }
            }
        }
        // Turning in place, the shorter way, to the station's yaw.
        const double turn = wrapped(station.yaw - heading);
        const int steps = static_cast<int>(std::ceil(std::abs(turn) / options.turn_step));
        for (int k = 0; k < std::max(steps, 1); ++k) {
            BasePose base = station;
            base.yaw = steps == 0 ? station.yaw : heading + turn * k / steps;
            samples.push_back({base, posture, stations[s].cumulative, s});
        }
        // The station itself, its posture commanded on arrival.
        posture = viewpoint.posture;
        samples.push_back({station, posture, stations[s].cumulative, s});
    }
    return samples;
}

}  // namespace

void sense_continuously(ConfigurationResult& result, const StudyResult& study,
                        const SceneBundle& bundle, const Robot& robot,
                        const std::vector<ChangeEvidence>& evidence,
                        const VisibilityEngine& actual, const StudyOptions& options) {
    const std::vector<Sample> samples =
        route_samples(result, study, robot, options.continuous);
    result.continuous_samples = static_cast<int>(samples.size());
    const CameraModel camera = camera_model(options.camera);

    // One batch per camera: the chassis at every sample, the wrist wherever its
    // posture keeps the camera above the arm's minimum height.
    std::vector<Eigen::Isometry3d> chassis_cameras, wrist_cameras;
    std::vector<int> wrist_column(samples.size(), -1);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Sample& sample = samples[i];
        if (uses(result.configuration, Sensor::kChassis)) {
            chassis_cameras.push_back(
                world_from_camera(sample.base, robot, Sensor::kChassis, -1));
        }
        if (uses(result.configuration, Sensor::kWrist)) {
            const Eigen::Isometry3d pose =
                world_from_camera(sample.base, robot, Sensor::kWrist, sample.posture);
            if (pose.translation().z() >= robot.arm.min_camera_height) {
                wrist_column[i] = static_cast<int>(wrist_cameras.size());
                wrist_cameras.push_back(pose);
            }
        }
    }
    const EvidenceCounts chassis =
        score_evidence(evidence, actual, chassis_cameras, camera);
    const EvidenceCounts wrist = score_evidence(evidence, actual, wrist_cameras, camera);

    const std::vector<Change>& changes = bundle.scenario.changes;
    result.continuous_outcomes.clear();
    result.continuous_detected = 0;
    for (int c = 0; c < static_cast<int>(changes.size()); ++c) {
        ChangeOutcome outcome;
        outcome.change_id = changes[c].id;
        outcome.observability_class = changes[c].observability_class;
        outcome.type = changes[c].type;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            for (const Sensor sensor : {Sensor::kWrist, Sensor::kChassis}) {
                if (!uses(result.configuration, sensor)) continue;
                const int column =
                    sensor == Sensor::kChassis ? static_cast<int>(i) : wrist_column[i];
                if (column < 0) continue;
                const EvidenceCounts& counts =
                    sensor == Sensor::kChassis ? chassis : wrist;
                outcome.best_visibility =
                    std::max(outcome.best_visibility, counts.visibility(c, column));
                if (!outcome.detected && counts.admissible(c, column)) {
                    outcome.detected = true;
                    outcome.distance = samples[i].distance;
                    outcome.station = samples[i].station;
                    outcome.resolved_by = sensor;
                }
            }
        }
        // A miss keeps the stations-only cause: no admissible grid pose of the
        // configuration's cameras, or poses the route did not reach.
        if (!outcome.detected) outcome.miss = result.outcomes.at(c).miss;
        result.continuous_detected += outcome.detected ? 1 : 0;
        result.continuous_outcomes.push_back(std::move(outcome));
    }
}

}  // namespace deltaseek
