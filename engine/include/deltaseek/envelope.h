#pragma once

#include <optional>
#include <string>
#include <vector>

#include "deltaseek/robot.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// The highest world z a camera can see at its axial far cutoff (docs/model.md §3).
struct CameraEnvelope {
    std::string name;       // "chassis" or the wrist posture
    double height = 0.0;    // camera centre above the floor
    double pitch = 0.0;     // optical axis below the horizon, radians
    double tan_half = 0.0;  // half-angle tangent of the image axis nearest vertical
    double reach =
        0.0;  // closed form: height + far * (cos(pitch) * tan_half - sin(pitch))
    double numeric_reach = 0.0;  // max z over samples of the far-plane edges
};

struct HeightChange {
    std::string id;
    double bottom = 0.0;         // lowest z of the changed element's box
    double above_chassis = 0.0;  // bottom - chassis reach
};

struct EnvelopeReport {
    double far = 0.0;
    std::optional<double> ceiling;  // lowest underside of the ceiling elements
    CameraEnvelope chassis;
    std::vector<CameraEnvelope> wrist;  // one per posture
    double wrist_reach = 0.0;           // max over postures
    // The heights only the wrist sees: min(ceiling, wrist reach) - chassis reach, 0 when
    // the chassis reaches as high (or both reach the ceiling); nullopt without ceiling.
    std::optional<double> band;
    double numeric_max_error = 0.0;  // max |reach - numeric_reach|
    std::vector<HeightChange> height_changes;
};

// Which camera sees higher below the ceiling: "wrist", "chassis", or "equal" (both
// reach the ceiling, or the same height). Reaches are capped at the ceiling, if any.
const char* higher_reach(const EnvelopeReport& report);

// Closed-form vertical reach of a camera at height h, pitched down by p, with the
// half-angle tangent t of its vertical image extent.
double closed_form_reach(double height, double pitch, double tan_half, double far);

// Envelope of both cameras at every posture. `nominal` gives the ceiling and
// `scenario` the height-class changes; either may be null.
EnvelopeReport vertical_envelope(const Robot& robot, const CameraIntrinsics& camera,
                                 const Scene* nominal, const Scenario* scenario,
                                 int samples_per_edge = 2001);

}  // namespace deltaseek
