// deltaseek envelope: the closed-form vertical sensing limit of every camera.
#include <cmath>
#include <memory>
#include <string>

#include "command_registry.h"
#include "option_checks.h"
#include "scene_options.h"
#include "text_output.h"

namespace deltaseek::cli {
namespace {

struct EnvelopeOptions {
    SceneOptions scene;
    double far = 0.0;  // 0: the robot's camera far cutoff
    std::string camera = "paper";
};

void run(const EnvelopeOptions& options) {
    const Inputs inputs = load_inputs(options.scene);
    CameraIntrinsics camera = camera_preset(inputs.robot, options.camera);
    if (options.far > 0.0) {
        if (!(options.far > camera.near)) {
            throw InputError("--far", "must be beyond the camera's near plane at " +
                                          readable_number(camera.near) + " m, got '" +
                                          readable_number(options.far) + "'");
        }
        camera.far = options.far;
    }
    const EnvelopeReport report = vertical_envelope(
        inputs.robot, camera, &inputs.scene.nominal, &inputs.scene.scenario);
    if (options.scene.json) {
        Provenance source = provenance("envelope", options.scene, inputs, nullptr);
        source.add_option("camera", options.camera);
        source.add_option("far", camera.far);
        emit(options.scene, envelope_json(source, report));
        return;
    }
    const auto z = [](double value) { return clean_zero(value, 4); };
    std::string text;
    appendf(text, "vertical sensing envelope at the %.2f m axial cutoff\n", report.far);
    appendf(text,
            "  %-12s height %.4f m  pitch %+.3f rad  reaches z = %.4f m (numeric %.4f)\n",
            "chassis", z(report.chassis.height), clean_zero(report.chassis.pitch, 3),
            z(report.chassis.reach), z(report.chassis.numeric_reach));
    for (const CameraEnvelope& e : report.wrist) {
        appendf(
            text,
            "  wrist %-6s height %.4f m  pitch %+.3f rad  reaches z = %.4f m (numeric "
            "%.4f)\n",
            e.name.c_str(), z(e.height), clean_zero(e.pitch, 3), z(e.reach),
            z(e.numeric_reach));
    }
    appendf(text, "wrist reach %.4f m\n", z(report.wrist_reach));
    if (report.ceiling) {
        appendf(text, "ceiling     %.4f m (lowest underside of the ceiling elements)\n",
                z(*report.ceiling));
        if (*report.band > 0.0) {
            appendf(text,
                    "wrist-only band %.4f m between the chassis reach and the ceiling\n",
                    z(*report.band));
        } else if (report.chassis.reach >= *report.ceiling) {
            appendf(text,
                    "no wrist-only band: the chassis camera already reaches the "
                    "ceiling (%.4f m), as the wrist does\n",
                    z(report.chassis.reach));
        } else {
            appendf(text,
                    "no wrist-only band: the chassis camera reaches higher (%.4f m) "
                    "than the wrist (%.4f m)\n",
                    z(report.chassis.reach), z(report.wrist_reach));
        }
    }
    for (const HeightChange& h : report.height_changes) {
        appendf(text, "change %-20s bottom %.4f m, %.1f mm %s the chassis reach\n",
                h.id.c_str(), z(h.bottom),
                clean_zero(1000.0 * std::abs(h.above_chassis), 1),
                h.above_chassis >= 0.0 ? "above" : "below");
    }
    appendf(text, "closed form vs numeric far-plane sampling: max error %.2e m\n",
            report.numeric_max_error);
    emit(options.scene, text);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<EnvelopeOptions>();
    CLI::App* command = app.add_subcommand(
        "envelope",
        "Closed-form vertical sensing limit of the chassis camera and of the wrist "
        "camera "
        "in every posture: z_max = h + far * (cos(p) * t - sin(p)), checked against "
        "samples of the far-plane edges; the ceiling and the wrist-only band above the "
        "chassis limit (docs/model.md section 3).");
    add_scene_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command
        ->add_option("--far", options->far,
                     "Axial depth cutoff, metres, beyond the near plane (default: the "
                     "robot's, 5.0)")
        ->check(positive_in_range(0.01, 1000.0));
    add_camera_option(*command, options->camera);
    add_out_file_option(*command, options->scene.out);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(20, setup);

}  // namespace
}  // namespace deltaseek::cli
