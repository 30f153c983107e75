// deltaseek envelope: the closed-form vertical sensing limit of every camera.
#include <cmath>
#include <cstdio>
#include <memory>

#include "command_registry.h"
#include "scene_options.h"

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
    if (options.far > 0.0) camera.far = options.far;
    const EnvelopeReport report = vertical_envelope(
        inputs.robot, camera, &inputs.scene.nominal, &inputs.scene.scenario);
    if (options.scene.json) {
        Provenance source = provenance("envelope", options.scene, inputs, nullptr);
        source.add_option("camera", options.camera);
        source.add_option("far", camera.far);
        emit(options.scene, envelope_json(source, report));
        return;
    }
    std::printf("vertical sensing envelope at the %.2f m axial cutoff\n", report.far);
    std::printf(
        "  %-12s height %.4f m  pitch %+.3f rad  reaches z = %.4f m (numeric %.4f)\n",
        "chassis", report.chassis.height, report.chassis.pitch, report.chassis.reach,
        report.chassis.numeric_reach);
    for (const CameraEnvelope& e : report.wrist) {
        std::printf(
            "  wrist %-6s height %.4f m  pitch %+.3f rad  reaches z = %.4f m (numeric "
            "%.4f)\n",
            e.name.c_str(), e.height, e.pitch, e.reach, e.numeric_reach);
    }
    std::printf("wrist reach %.4f m\n", report.wrist_reach);
    if (report.ceiling) {
        std::printf("ceiling     %.4f m (lowest underside of the ceiling elements)\n",
                    *report.ceiling);
        std::printf("wrist-only band %.4f m between the chassis reach and the ceiling\n",
                    *report.band);
    }
    for (const HeightChange& h : report.height_changes) {
        std::printf("change %-20s bottom %.4f m, %.1f mm %s the chassis reach\n",
                    h.id.c_str(), h.bottom, 1000.0 * std::abs(h.above_chassis),
                    h.above_chassis >= 0.0 ? "above" : "below");
    }
    std::printf("closed form vs numeric far-plane sampling: max error %.2e m\n",
                report.numeric_max_error);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<EnvelopeOptions>();
    CLI::App* command = app.add_subcommand(
        "envelope",
        "Closed-form vertical sensing limit of the chassis camera and of the wrist "
        "camera "
        "in every posture: z_max = h + far * (cos(p) * t - sin(p)), checked against "
        "samples of the far-plane edges; the ceiling and the wrist-only band above the "
        "chassis limit (reference-model section 3).");
    add_scene_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command
        ->add_option("--far", options->far,
                     "Axial depth cutoff, metres (default: the robot's, 5.0)")
        ->check(CLI::PositiveNumber);
    add_camera_option(*command, options->camera);
    add_out_file_option(*command, options->scene.out);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(20, setup);

}  // namespace
}  // namespace deltaseek::cli
