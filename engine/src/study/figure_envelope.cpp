#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "deltaseek/footprint.h"
#include "deltaseek/study_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

using svg::Point;

constexpr double kWidth = 960.0;
constexpr double kLeft = 72.0;
constexpr double kTop = 66.0;
constexpr double kPlotWidth = 600.0;
constexpr double kPlotHeight = 430.0;
constexpr double kSide = kLeft + kPlotWidth + 22.0;  // legend column
constexpr double kSideWidth = kWidth - kSide - 14.0;
constexpr char kBandColour[] = "#f0e442";
constexpr char kCeilingColour[] = "#333333";

std::string fmt(double value, int digits) { return svg::number(value, digits); }
std::string fixed3(double value) { return svg::fixed(value, 3); }

double round_up(double value, double step) {
    return std::ceil(value / step - 1e-9) * step;
}

// The camera's field of view in its vertical plane, near to far plane: a quadrilateral
// in (horizontal distance, height), the camera at (0, height).
std::vector<Point> frustum_section(const CameraEnvelope& camera, double near,
                                   double far) {
    const Point axis(std::cos(camera.pitch), -std::sin(camera.pitch));
    const Point up(std::sin(camera.pitch), std::cos(camera.pitch));
    const Point apex(0.0, camera.height);
    const auto at = [&](double f, double s) -> Point {
        return apex + f * axis + f * s * camera.tan_half * up;
    };
    return {at(near, -1.0), at(near, 1.0), at(far, 1.0), at(far, -1.0)};
}

// Sutherland-Hodgman against the rectangle [0, x1] x [0, z1].
std::vector<Point> clip_polygon(std::vector<Point> polygon, double x1, double z1) {
    const auto clip = [](const std::vector<Point>& in, auto inside, auto cross) {
        std::vector<Point> out;
        for (std::size_t i = 0; i < in.size(); ++i) {
            const Point& a = in[i];
            const Point& b = in[(i + 1) % in.size()];
            if (inside(a)) out.push_back(a);
            if (inside(a) != inside(b)) out.push_back(cross(a, b));
        }
        return out;
    };
    const auto at_x = [](double x) {
        return [x](const Point& a, const Point& b) {
            return Point(a + (b - a) * ((x - a.x()) / (b.x() - a.x())));
        };
    };
    const auto at_z = [](double z) {
        return [z](const Point& a, const Point& b) {
            return Point(a + (b - a) * ((z - a.y()) / (b.y() - a.y())));
        };
    };
    polygon = clip(
        polygon, [](const Point& p) { return p.x() >= 0.0; }, at_x(0.0));
    polygon = clip(
        polygon, [x1](const Point& p) { return p.x() <= x1; }, at_x(x1));
    polygon = clip(
        polygon, [](const Point& p) { return p.y() >= 0.0; }, at_z(0.0));
    polygon = clip(
        polygon, [z1](const Point& p) { return p.y() <= z1; }, at_z(z1));
    return polygon;
}

// Liang-Barsky; false when nothing of a-b is inside [0, x1] x [0, z1].
bool clip_segment(Point& a, Point& b, double x1, double z1) {
    double t0 = 0.0, t1 = 1.0;
    const Point d = b - a;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x(), x1 - a.x(), a.y(), z1 - a.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
    const Point start = a + t0 * d;
    b = a + t1 * d;
    a = start;
    return true;
}

struct ChangeBox {
    std::string id;
    double bottom = 0.0;
    double height = 0.15;
    double width = 0.4;
    double above_chassis = 0.0;
};

ChangeBox change_box(const HeightChange& h, const SceneBundle& bundle) {
    ChangeBox box{h.id, h.bottom, 0.15, 0.4, h.above_chassis};
    for (const Change& change : bundle.scenario.changes) {
        if (change.id != h.id) continue;
        const Element* element = change.element ? &*change.element : nullptr;
        if (element == nullptr) element = bundle.actual.find(change.target);
        if (element == nullptr) element = bundle.nominal.find(change.target);
        if (element == nullptr) break;
        const VerticalExtent z = vertical_extent(*element);
        box.height = std::max(z.top - z.bottom, 0.01);
        box.width = std::max(element->box_size().x(), 0.05);
    }
    return box;
}

}  // namespace

Figure envelope_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& robot) {
    const EnvelopeReport& env = result.envelope;
    const double far = env.far > 0.0 ? env.far : robot.camera.far;
    const double near = std::min(robot.camera.near, far);
    const CameraEnvelope* wrist = nullptr;
    for (const CameraEnvelope& w : env.wrist) {
        if (wrist == nullptr || w.reach > wrist->reach) wrist = &w;
    }
    std::vector<ChangeBox> boxes;
    for (const HeightChange& h : env.height_changes)
        boxes.push_back(change_box(h, bundle));

    // Extents: every far corner, a margin above the ceiling and the changes.
    const std::vector<Point> chassis_section = frustum_section(env.chassis, near, far);
    double x_far = 0.0;
    for (const Point& p : chassis_section) x_far = std::max(x_far, p.x());
    double x_reach = x_far;
    if (wrist != nullptr) {
        for (const Point& p : frustum_section(*wrist, near, far))
            x_reach = std::max(x_reach, p.x());
    }
    const double x_max = round_up(std::max(x_reach + 0.1, 1.0), 0.5);
    double z_need = std::max(env.chassis.reach, 1.0) + 0.5;
    if (env.ceiling) z_need = std::max(z_need, *env.ceiling + 0.45);
    for (const ChangeBox& b : boxes)
        z_need = std::max(z_need, b.bottom + b.height + 0.45);
    const double z_max = round_up(z_need, 0.5);
    const auto px = [&](double x) { return kLeft + x / x_max * kPlotWidth; };
    const auto pz = [&](double z) {
        return kTop + kPlotHeight - z / z_max * kPlotHeight;
    };
    const auto to_px = [&](const std::vector<Point>& world) {
        std::vector<Point> out;
        for (const Point& p : world) out.emplace_back(px(p.x()), pz(p.y()));
        return out;
    };

    const std::string title = "Vertical sensing envelope: chassis vs wrist camera";
    std::string caption =
        "Side view, the same at every heading. Wedges: each camera's field of view in "
        "the "
        "vertical plane, from the near plane to the " +
        fmt(far, 2) + " m axial cutoff. Chassis camera at " + fixed3(env.chassis.height) +
        " m, pitched " + fmt(env.chassis.pitch, 3) + " rad down; ";
    if (wrist != nullptr) {
        const std::string pitch = std::abs(wrist->pitch) < 5e-4
                                      ? std::string("level")
                                      : "pitched " + fmt(wrist->pitch, 3) + " rad down";
        caption +=
            "wrist camera in the " + wrist->name + " posture at " +
            fixed3(wrist->height) + " m, " + pitch +
            (std::abs(wrist->tan_half - env.chassis.tan_half) > 1e-9
                 ? ", its vertical extent set by the other image axis (rolled a quarter "
                   "turn). "
                 : ". ");
    }
    if (env.band) {
        caption += "Only the wrist camera sees the " + fixed3(*env.band) +
                   " m band between the chassis reach and the ceiling";
        caption += boxes.empty() ? ". " : ", where the height-class changes sit. ";
    }
    if (!boxes.empty()) {
        caption +=
            "Change boxes are drawn at their true heights at a representative "
            "distance.";
    }
    const std::vector<std::string> caption_lines = svg::caption_lines(caption, kWidth);
    const double caption_top = kTop + kPlotHeight + 62.0;
    const double height = svg::height_with_caption(caption_top, caption_lines.size());

    svg::Document doc(kWidth, height, title);
    svg::heading(
        doc, title,
        "x: horizontal distance from the camera (m); z: height above the floor (m)");

    // Grid and axes.
    doc.begin_group("axes");
    svg::Style grid;
    grid.stroke = "#e4e4e4";
    grid.stroke_width = 0.8;
    svg::TextStyle tick;
    tick.size = 11.0;
    tick.anchor = "middle";
    for (const double x : svg::ticks(x_max, 11)) {
        if (x > x_max + 1e-9) continue;
        doc.line(px(x), kTop, px(x), kTop + kPlotHeight, grid);
        doc.text(px(x), kTop + kPlotHeight + 16.0, fmt(x, 1), tick);
    }
    tick.anchor = "end";
    for (const double z : svg::ticks(z_max, 6)) {
        if (z > z_max + 1e-9) continue;
        doc.line(kLeft, pz(z), kLeft + kPlotWidth, pz(z), grid);
        doc.text(kLeft - 6.0, pz(z) + 4.0, fmt(z, 1), tick);
    }
    svg::TextStyle axis_label;
    axis_label.size = 12.5;
    axis_label.anchor = "middle";
    doc.text(kLeft + kPlotWidth / 2.0, kTop + kPlotHeight + 38.0,
             "horizontal distance from the camera, x (m)", axis_label);
    axis_label.rotate = -90.0;
    doc.text(24.0, kTop + kPlotHeight / 2.0, "height above the floor, z (m)", axis_label);
    doc.end_group();

    // Above the ceiling and the wrist-only band.
    if (env.ceiling && *env.ceiling < z_max) {
        svg::Style void_style;
        void_style.fill = "#bdbdbd";
        void_style.fill_opacity = 0.35;
        doc.rect(kLeft, kTop, kPlotWidth, pz(*env.ceiling) - kTop, void_style);
    }
    if (env.band && *env.band > 0.0 && env.ceiling) {
        svg::Style band;
        band.fill = kBandColour;
        band.fill_opacity = 0.55;
        doc.rect(kLeft, pz(*env.ceiling), kPlotWidth,
                 pz(env.chassis.reach) - pz(*env.ceiling), band);
    }

    // Frusta: the wrist first, so the chassis wedge reads on top.
    const auto draw_camera = [&](const CameraEnvelope& camera, const std::string& colour,
                                 const std::string& label) {
        doc.begin_group(label);
        svg::Style wedge;
        wedge.fill = colour;
        wedge.fill_opacity = 0.16;
        wedge.stroke = colour;
        wedge.stroke_width = 1.4;
        const std::vector<Point> section =
            clip_polygon(frustum_section(camera, near, far), x_max, z_max);
        if (section.size() >= 3) doc.polygon(to_px(section), wedge);
        Point a(0.0, camera.height);
        Point b = a + far * Point(std::cos(camera.pitch), -std::sin(camera.pitch));
        if (clip_segment(a, b, x_max, z_max)) {
            svg::Style axis;
            axis.stroke = colour;
            axis.stroke_width = 1.0;
            axis.dash = "2 3";
            doc.line(px(a.x()), pz(a.y()), px(b.x()), pz(b.y()), axis);
        }
        svg::Style dot;
        dot.fill = colour;
        dot.stroke = "#ffffff";
        dot.stroke_width = 1.5;
        doc.circle(px(0.0), pz(camera.height), 5.0, dot);
        doc.end_group();
    };
    if (wrist != nullptr)
        draw_camera(*wrist, svg::configuration_colour("wrist"), "wrist camera");
    draw_camera(env.chassis, svg::configuration_colour("chassis"), "chassis camera");

    // Reach and ceiling lines.
    svg::TextStyle note;
    note.size = 11.0;
    note.halo = 3.0;
    svg::Style reach_line;
    reach_line.stroke = svg::configuration_colour("chassis");
    reach_line.stroke_width = 1.4;
    reach_line.dash = "6 3";
    doc.line(kLeft, pz(env.chassis.reach), kLeft + kPlotWidth, pz(env.chassis.reach),
             reach_line);
    note.fill = svg::configuration_colour("chassis");
    note.bold = true;
    doc.text(kLeft + 8.0, pz(env.chassis.reach) + 14.0,
             "chassis reach " + fixed3(env.chassis.reach) + " m", note);
    if (env.ceiling && *env.ceiling <= z_max) {
        svg::Style ceiling;
        ceiling.stroke = kCeilingColour;
        ceiling.stroke_width = 2.2;
        doc.line(kLeft, pz(*env.ceiling), kLeft + kPlotWidth, pz(*env.ceiling), ceiling);
        note.fill = kCeilingColour;
        doc.text(kLeft + 8.0, pz(*env.ceiling) - 6.0,
                 "ceiling " + fixed3(*env.ceiling) + " m", note);
    }
    note.bold = false;
    if (env.band && *env.band > 0.0 && env.ceiling) {
        note.fill = "#222222";
        note.anchor = "middle";
        const double mid = 0.5 * (pz(*env.ceiling) + pz(env.chassis.reach));
        doc.text(kLeft + 0.42 * kPlotWidth, mid + 4.0,
                 "wrist-only band " + fixed3(*env.band) + " m", note);
        note.anchor = "start";
    }
    if (wrist != nullptr) {
        note.fill = svg::configuration_colour("wrist");
        note.bold = true;
        if (wrist->reach > z_max) {
            note.anchor = "end";
            doc.text(kLeft + kPlotWidth - 8.0, kTop + 16.0,
                     "↑ wrist reach " + fixed3(wrist->reach) +
                         " m at the cutoff (off the plot)",
                     note);
            note.anchor = "start";
        } else {
            svg::Style wrist_line = reach_line;
            wrist_line.stroke = svg::configuration_colour("wrist");
            doc.line(kLeft, pz(wrist->reach), kLeft + kPlotWidth, pz(wrist->reach),
                     wrist_line);
            doc.text(kLeft + 8.0, pz(wrist->reach) - 6.0,
                     "wrist reach " + fixed3(wrist->reach) + " m", note);
        }
        note.bold = false;
        doc.text(
            px(0.0) + 10.0, pz(wrist->height) - 9.0,
            "wrist camera (" + wrist->name + "), h = " + fixed3(wrist->height) + " m",
            note);
    }
    note.fill = svg::configuration_colour("chassis");
    doc.text(px(0.0) + 10.0, pz(env.chassis.height) + 17.0,
             "chassis camera, h = " + fixed3(env.chassis.height) + " m, " +
                 fmt(env.chassis.pitch, 3) + " rad down",
             note);

    // Height-class changes, side by side ending at the chassis wedge's far corner.
    if (!boxes.empty()) {
        doc.begin_group("height changes");
        svg::Style box_style;
        box_style.fill = svg::class_colour("height");
        box_style.fill_opacity = 0.9;
        box_style.stroke = "#222222";
        box_style.stroke_width = 1.0;
        svg::Style leader;
        leader.stroke = "#222222";
        leader.stroke_width = 0.8;
        double right = std::min(x_far, x_max - 0.05);
        std::vector<double> centres(boxes.size());
        for (std::size_t k = boxes.size(); k-- > 0;) {
            const ChangeBox& b = boxes[k];
            const double left = std::max(right - b.width, 0.0);
            doc.rect(px(left), pz(b.bottom + b.height), px(right) - px(left),
                     pz(b.bottom) - pz(b.bottom + b.height), box_style);
            centres[k] = 0.5 * (left + right);
            right = left - 0.12;
        }
        svg::TextStyle label;
        label.size = 11.0;
        label.anchor = "end";
        label.halo = 3.0;
        const double label_base =
            env.ceiling ? std::max(*env.ceiling, boxes[0].bottom + boxes[0].height)
                        : boxes[0].bottom + boxes[0].height;
        for (std::size_t k = 0; k < boxes.size(); ++k) {
            const ChangeBox& b = boxes[k];
            const double y = pz(label_base) - 22.0 - 17.0 * static_cast<double>(k);
            const double mm = 1000.0 * b.above_chassis;
            doc.line(px(centres[k]), y + 3.0, px(centres[k]), pz(b.bottom + b.height),
                     leader);
            doc.text(px(centres[k]) + 3.0, y,
                     b.id + ": bottom " + fixed3(b.bottom) + " m, " +
                         fmt(std::abs(mm), 1) + " mm " + (mm >= 0.0 ? "above" : "below") +
                         " chassis reach",
                     label);
        }
        doc.end_group();
    }

    svg::Style frame;
    frame.stroke = "#555555";
    frame.stroke_width = 1.0;
    doc.rect(kLeft, kTop, kPlotWidth, kPlotHeight, frame);

    // Legend and the values it rests on.
    std::vector<svg::LegendEntry> entries;
    const auto box_entry = [](const std::string& label, const std::string& colour,
                              double alpha) {
        svg::LegendEntry e;
        e.label = label;
        e.style.fill = colour;
        e.style.fill_opacity = alpha;
        e.style.stroke = colour;
        return e;
    };
    entries.push_back(box_entry("chassis camera field of view",
                                svg::configuration_colour("chassis"), 0.25));
    if (wrist != nullptr) {
        entries.push_back(box_entry("wrist camera field of view (" + wrist->name + ")",
                                    svg::configuration_colour("wrist"), 0.25));
    }
    svg::LegendEntry axis_entry;
    axis_entry.label = "optical axis";
    axis_entry.swatch = svg::Swatch::kDashedLine;
    axis_entry.style.stroke = "#555555";
    axis_entry.style.dash = "2 3";
    entries.push_back(axis_entry);
    svg::LegendEntry reach_entry;
    reach_entry.label = "chassis reach at the cutoff";
    reach_entry.swatch = svg::Swatch::kDashedLine;
    reach_entry.style = reach_line;
    entries.push_back(reach_entry);
    if (env.ceiling) {
        svg::LegendEntry ceiling_entry;
        ceiling_entry.label = "ceiling (lowest underside)";
        ceiling_entry.swatch = svg::Swatch::kLine;
        ceiling_entry.style.stroke = kCeilingColour;
        ceiling_entry.style.stroke_width = 2.2;
        entries.push_back(ceiling_entry);
        entries.push_back(box_entry("above the ceiling", "#bdbdbd", 0.5));
    }
    if (env.band) entries.push_back(box_entry("wrist-only band", kBandColour, 0.7));
    if (!boxes.empty()) {
        svg::LegendEntry change_entry =
            box_entry("height-class change", svg::class_colour("height"), 0.9);
        change_entry.style.stroke = "#222222";
        entries.push_back(change_entry);
    }
    const double legend_h = svg::legend(doc, kSide, kTop, kSideWidth, "Legend", entries);

    std::vector<std::string> values;
    values.push_back("far (axial) cutoff: " + fmt(far, 2) + " m");
    values.push_back("chassis reach: " + fixed3(env.chassis.reach) + " m");
    if (wrist != nullptr)
        values.push_back("wrist reach: " + fixed3(env.wrist_reach) + " m");
    if (env.ceiling) values.push_back("ceiling: " + fixed3(*env.ceiling) + " m");
    if (env.band) values.push_back("wrist-only band: " + fixed3(*env.band) + " m");
    for (const HeightChange& h : env.height_changes) {
        values.push_back(h.id + ": " + (h.above_chassis >= 0.0 ? "+" : "−") +
                         fmt(std::abs(1000.0 * h.above_chassis), 1) + " mm");
    }
    const double values_top = kTop + legend_h + 14.0;
    svg::Style values_frame;
    values_frame.fill = "#ffffff";
    values_frame.stroke = "#888888";
    values_frame.stroke_width = 0.8;
    doc.rect(kSide, values_top, kSideWidth, 30.0 + 16.0 * values.size(), values_frame);
    svg::TextStyle heading;
    heading.size = 12.0;
    heading.bold = true;
    doc.text(kSide + 8.0, values_top + 20.0, "Values", heading);
    svg::TextStyle value_style;
    value_style.size = 11.0;
    svg::text_lines(doc, kSide + 8.0, values_top + 38.0, values, 16.0, value_style);

    svg::caption(doc, caption_top, caption_lines);
    return {"figure_envelope.svg", title, doc.str()};
}

}  // namespace deltaseek
