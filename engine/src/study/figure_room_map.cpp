#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

using svg::Point;

constexpr double kMapLeft = 70.0;
constexpr double kMapTop = 64.0;
constexpr double kMapMaxWidth = 540.0;
constexpr double kMapMaxHeight = 820.0;
constexpr double kMargin = 0.5;  // metres around the drawn content
constexpr double kLegendWidth = 300.0;

// The metre grid's step: 1, 2 or 5 m as the scale allows, then the next of 1, 2, 5 x
// 10^k that keeps the grid to at most 100 lines a direction whatever the scene spans.
double grid_step(double scale, double span) {
    double step = scale >= 28.0 ? 1.0 : scale >= 14.0 ? 2.0 : 5.0;
    if (!std::isfinite(span)) return step;
    for (double decade = 1.0; span / step > 100.0; decade *= 10.0) {
        for (const double mantissa : {1.0, 2.0, 5.0}) {
            step = std::max(step, mantissa * decade);
            if (span / step <= 100.0) break;
        }
    }
    return step;
}

// Plan view: slabs are driven on and ceilings hang overhead, neither is an obstacle.
bool is_outline_only(const Element& element) {
    return element.ifc_class == "IfcSlab" || element.ifc_class == "IfcCovering" ||
           element.ifc_class == "IfcRoof";
}

std::string nominal_fill(const Element& element) {
    const std::string& c = element.ifc_class;
    if (c.rfind("IfcWall", 0) == 0 || c == "IfcColumn") return "#8c8c8c";
    if (c == "IfcDoor") return "#dcc7a1";
    if (c == "IfcWindow") return "#bfe0f0";
    return "#d2d2d2";
}

// The element's box projected to the floor: its own yaw rectangle, world metres.
std::vector<Point> footprint(const Element& element) {
    const Eigen::Vector3d size = element.box_size();
    const double yaw = element.pose.rpy.z();
    const Point c = element.pose.xyz.head<2>();
    const Point u(std::cos(yaw), std::sin(yaw));
    const Point v(-std::sin(yaw), std::cos(yaw));
    const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
    return {c + hx * u + hy * v, c - hx * u + hy * v, c - hx * u - hy * v,
            c + hx * u - hy * v};
}

struct ChangeShapes {
    const Change* change = nullptr;
    const Element* actual = nullptr;   // drawn filled
    const Element* vacated = nullptr;  // nominal box left behind, drawn dashed
};

ChangeShapes change_shapes(const Change& change, const SceneBundle& bundle) {
    ChangeShapes shapes;
    shapes.change = &change;
    switch (change.type) {
        case ChangeType::kUnexpected:
            shapes.actual =
                change.element ? &*change.element : bundle.actual.find(change.target);
            break;
        case ChangeType::kMissing:
            shapes.vacated = bundle.nominal.find(change.target);
            break;
        case ChangeType::kDisplaced:
            shapes.actual = bundle.actual.find(change.target);
            shapes.vacated = bundle.nominal.find(change.target);
            break;
        case ChangeType::kRotated:
        case ChangeType::kResized:
            shapes.actual = bundle.actual.find(change.target);
            break;
    }
    return shapes;
}

// "T1" of "T1-pallet-stack"; the whole id when it has no short prefix.
std::string short_id(const std::string& id) {
    const std::size_t dash = id.find('-');
    return dash != std::string::npos && dash > 0 && dash <= 4 ? id.substr(0, dash) : id;
}

}  // namespace

Figure room_map_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& /*robot*/) {
    const std::string title = "Room map: changes, candidate poses and routes";
    std::vector<ChangeShapes> shapes;
    for (const Change& change : bundle.scenario.changes) {
        shapes.push_back(change_shapes(change, bundle));
    }

    // World bounds of everything drawn.
    Point lo = Point::Constant(std::numeric_limits<double>::infinity());
    Point hi = -lo;
    const auto grow = [&](const Point& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    for (const Element& e : bundle.nominal.elements) {
        for (const Point& p : footprint(e)) grow(p);
    }
    for (const ChangeShapes& s : shapes) {
        for (const Element* e : {s.actual, s.vacated}) {
            if (e == nullptr) continue;
            for (const Point& p : footprint(*e)) grow(p);
        }
    }
    for (const Point& p : result.poses.candidates.positions) grow(p);
    grow(result.start);
    if (!std::isfinite(lo.x())) {
        lo = Point(-1.0, -1.0);
        hi = Point(1.0, 1.0);
    }
    lo -= Point::Constant(kMargin);
    hi += Point::Constant(kMargin);
    const Point span = (hi - lo).cwiseMax(Point::Constant(1e-6));
    const double scale = std::min(kMapMaxWidth / span.x(), kMapMaxHeight / span.y());
    const double map_width = span.x() * scale;
    const double map_height = span.y() * scale;
    const auto to_px = [&](const Point& p) {
        return Point(kMapLeft + (p.x() - lo.x()) * scale,
                     kMapTop + (hi.y() - p.y()) * scale);
    };
    const auto polygon_px = [&](const std::vector<Point>& world) {
        std::vector<Point> out;
        for (const Point& p : world) out.push_back(to_px(p));
        return out;
    };

    const double legend_left = kMapLeft + map_width + 36.0;
    const double width = legend_left + kLegendWidth + 16.0;
    const std::string caption =
        "Top-down view, world frame, equal scale on both axes. Grey: the nominal model "
        "(walls "
        "dark, doors and windows light; floor slab and ceiling as faint dotted outlines, "
        "not "
        "obstacles in plan). Coloured boxes: the as-built changes by observability "
        "class, "
        "dashed where a nominal box was vacated. Dots: the " +
        std::to_string(result.poses.candidates.positions.size()) +
        " candidate base positions. Lines: each configuration's route from the start "
        "through its stations' base positions along the driven path (the shortest "
        "drivable path over the occupancy grid's cell centres, whose length the route "
        "charged). Numbers: the route's stops in visiting order; a "
        "stop is "
        "a run of stations at one base position (other headings or arm postures), listed "
        "with its stations in study.md.";
    const std::vector<std::string> caption_lines = svg::caption_lines(caption, width);

    // Legend content, to size the canvas.
    std::vector<svg::LegendEntry> route_entries;
    for (std::size_t k = 0; k < result.configurations.size(); ++k) {
        const ConfigurationResult& r = result.configurations[k];
        svg::LegendEntry e;
        e.label = std::string(to_string(r.configuration)) +
                  " route: " + std::to_string(r.route.stations.size()) + " stations, " +
                  svg::number(r.route.budget_used, 1) + " m, " +
                  std::to_string(r.detected) + "/" + std::to_string(r.outcomes.size()) +
                  " seen";
        e.swatch = svg::Swatch::kLine;
        e.style.stroke = svg::configuration_colour(to_string(r.configuration));
        e.style.stroke_width = 2.6;
        if (k == 2) e.style.dash = "7 3";
        route_entries.push_back(e);
    }
    std::vector<std::string> classes;
    for (const Change& c : bundle.scenario.changes)
        classes.push_back(c.observability_class);
    const std::vector<svg::ClassGroup> groups = svg::group_by_class(classes);
    std::vector<svg::LegendEntry> change_entries;
    for (const svg::ClassGroup& g : groups) {
        for (const int c : g.changes) {
            svg::LegendEntry e;
            const Change& change = bundle.scenario.changes[c];
            e.label = change.id + " (" + to_string(change.type) + ")";
            e.style.fill = svg::class_colour(g.observability_class);
            e.style.stroke = "#222222";
            e.style.stroke_width = 0.8;
            change_entries.push_back(e);
        }
    }
    std::vector<svg::LegendEntry> class_entries;
    for (const svg::ClassGroup& g : groups) {
        svg::LegendEntry e;
        e.label = g.observability_class;
        e.style.fill = svg::class_colour(g.observability_class);
        e.style.stroke = "#222222";
        e.style.stroke_width = 0.8;
        class_entries.push_back(e);
    }
    bool any_vacated = false;
    for (const ChangeShapes& s : shapes)
        any_vacated = any_vacated || s.vacated != nullptr;
    if (any_vacated) {
        svg::LegendEntry e;
        e.label = "vacated nominal box";
        e.swatch = svg::Swatch::kDashedLine;
        e.style.stroke = "#222222";
        e.style.stroke_width = 1.6;
        e.style.dash = "4 2";
        class_entries.push_back(e);
    }
    std::vector<svg::LegendEntry> model_entries;
    const auto model_entry = [&](const std::string& label, const std::string& fill) {
        svg::LegendEntry e;
        e.label = label;
        e.style.fill = fill;
        e.style.stroke = "#444444";
        e.style.stroke_width = 0.8;
        model_entries.push_back(e);
    };
    model_entry("wall", "#8c8c8c");
    model_entry("door", "#dcc7a1");
    model_entry("window", "#bfe0f0");
    model_entry("other nominal element", "#d2d2d2");
    {
        svg::LegendEntry e;
        e.label = "floor slab / ceiling (outline)";
        e.style.stroke = "#9a9a9a";
        e.style.dash = "2 3";
        model_entries.push_back(e);
        e = {};
        e.label = "candidate base position";
        e.swatch = svg::Swatch::kDot;
        e.style.fill = "#777777";
        model_entries.push_back(e);
        e = {};
        e.label = "start";
        e.swatch = svg::Swatch::kDot;
        e.style.fill = "#ffffff";
        e.style.stroke = "#000000";
        e.style.stroke_width = 2.0;
        model_entries.push_back(e);
    }
    const double legend_gap = 10.0;
    double legend_total = svg::legend_height("Routes", route_entries.size()) +
                          svg::legend_height("Changes by class", class_entries.size()) +
                          svg::legend_height("Change key", change_entries.size()) +
                          svg::legend_height("Model", model_entries.size()) +
                          3 * legend_gap + 70.0;  // the axes glyph
    const double content_bottom =
        std::max(kMapTop + map_height + 64.0, kMapTop + legend_total);
    const double caption_top = content_bottom + 20.0;
    const double height = svg::height_with_caption(caption_top, caption_lines.size());

    svg::Document doc(width, height, title);
    const std::string scene = result.scene_name.empty() ? bundle.name : result.scene_name;
    svg::heading(doc, title, scene + ": plan view, x and y in metres (world frame)");

    // Metre grid and tick labels.
    doc.begin_group("grid");
    const double step = grid_step(scale, std::max(hi.x() - lo.x(), hi.y() - lo.y()));
    svg::Style grid;
    grid.stroke = "#ececec";
    grid.stroke_width = 0.8;
    svg::TextStyle tick;
    tick.size = 10.5;
    tick.anchor = "middle";
    // Counted in whole steps: x += step stands still once x is far beyond step.
    for (double k = std::ceil(lo.x() / step); k * step <= hi.x() + 1e-9; k += 1.0) {
        const double x = k * step;
        const double X = to_px(Point(x, 0.0)).x();
        doc.line(X, kMapTop, X, kMapTop + map_height, grid);
        doc.text(X, kMapTop + map_height + 15.0, svg::number(x, 0), tick);
    }
    tick.anchor = "end";
    for (double k = std::ceil(lo.y() / step); k * step <= hi.y() + 1e-9; k += 1.0) {
        const double y = k * step;
        const double Y = to_px(Point(0.0, y)).y();
        doc.line(kMapLeft, Y, kMapLeft + map_width, Y, grid);
        doc.text(kMapLeft - 5.0, Y + 3.5, svg::number(y, 0), tick);
    }
    svg::TextStyle axis_label;
    axis_label.size = 12.0;
    axis_label.anchor = "middle";
    doc.text(kMapLeft + map_width / 2.0, kMapTop + map_height + 32.0, "x (m)",
             axis_label);
    axis_label.rotate = -90.0;
    doc.text(30.0, kMapTop + map_height / 2.0, "y (m)", axis_label);
    doc.end_group();

    // Nominal model.
    doc.begin_group("nominal model");
    for (const Element& e : bundle.nominal.elements) {
        svg::Style style;
        if (is_outline_only(e)) {
            style.stroke = "#9a9a9a";
            style.stroke_width = 0.8;
            style.dash = "2 3";
        } else {
            style.fill = nominal_fill(e);
            style.stroke = "#444444";
            style.stroke_width = 0.8;
        }
        doc.polygon(polygon_px(footprint(e)), style);
    }
    doc.end_group();

    // Candidate positions.
    doc.begin_group("candidate positions");
    svg::Style dot;
    dot.fill = "#777777";
    for (const Point& p : result.poses.candidates.positions) {
        const Point q = to_px(p);
        doc.circle(q.x(), q.y(), 2.2, dot);
    }
    doc.end_group();

    // Changes by class; their labels go on top of the routes, drawn later.
    doc.begin_group("changes");
    struct Label {
        Point at;
        bool left = false;
        std::string text;
    };
    std::vector<Label> labels;
    for (const ChangeShapes& s : shapes) {
        const std::string colour = svg::class_colour(s.change->observability_class);
        std::vector<Point> box;
        if (s.vacated != nullptr) {
            // Missing: the vacated box in the class colour; displaced: a dark outline
            // beside the filled actual box.
            svg::Style vacated;
            if (s.actual == nullptr) {
                vacated.fill = colour;
                vacated.fill_opacity = 0.35;
            }
            vacated.stroke = s.actual != nullptr ? "#222222" : colour;
            vacated.stroke_width = 1.8;
            vacated.dash = "4 2";
            box = polygon_px(footprint(*s.vacated));
            doc.polygon(box, vacated);
        }
        if (s.actual != nullptr) {
            svg::Style actual;
            actual.fill = colour;
            actual.fill_opacity = 0.9;
            actual.stroke = "#222222";
            actual.stroke_width = 1.1;
            box = polygon_px(footprint(*s.actual));
            doc.polygon(box, actual);
        }
        if (box.empty()) continue;
        double min_x = box[0].x(), max_x = box[0].x(), cy = 0.0;
        for (const Point& p : box) {
            min_x = std::min(min_x, p.x());
            max_x = std::max(max_x, p.x());
            cy += p.y() / box.size();
        }
        const bool left = 0.5 * (min_x + max_x) > kMapLeft + 0.55 * map_width;
        labels.push_back({Point(left ? min_x - 4.0 : max_x + 4.0, cy + 4.0), left,
                          short_id(s.change->id)});
    }
    doc.end_group();

    // Routes, each nudged a few pixels so shared legs stay visible.
    const std::size_t n_routes = result.configurations.size();
    for (std::size_t k = 0; k < n_routes; ++k) {
        const ConfigurationResult& r = result.configurations[k];
        const std::string name = to_string(r.configuration);
        const std::string colour = svg::configuration_colour(name);
        const double nudge = (static_cast<double>(k) - 0.5 * (n_routes - 1)) * 3.5;
        const Point offset(nudge, nudge);
        doc.begin_group(name + " route");
        // The route as driven: the legs' polylines (route_paths.h) when the result
        // has them, else straight segments between the base positions (a result
        // made without legs).
        const bool driven = r.legs.size() == r.route.stations.size();
        std::vector<Point> line{to_px(result.start) + offset};
        if (driven) {
            for (const DrivenPath& leg : r.legs) {
                for (std::size_t i = 1; i < leg.points.size(); ++i)
                    line.push_back(to_px(leg.points[i]) + offset);
            }
        }
        // A stop: consecutive stations at one base position (other headings or arm
        // postures), numbered in visiting order; a position visited again gets both.
        std::vector<Point> stops;  // distinct base positions, first-visit order
        std::vector<std::string> numbers;
        int stop_count = 0;
        std::optional<Point> previous;
        for (std::size_t s = 0; s < r.route.stations.size(); ++s) {
            const int v = r.route.stations[s].viewpoint;
            if (v < 0 || v >= static_cast<int>(result.poses.viewpoints.size())) continue;
            const int b = result.poses.viewpoints[v].base_pose;
            if (b < 0 || b >= static_cast<int>(result.poses.candidates.base_pose_count()))
                continue;
            const Point xy = result.poses.candidates.base_pose(b).xy;
            if (previous && (*previous - xy).norm() <= 1e-9) continue;
            previous = xy;
            ++stop_count;
            if (!driven) line.push_back(to_px(xy) + offset);
            std::size_t at = 0;
            while (at < stops.size() && (stops[at] - xy).norm() > 1e-9) ++at;
            if (at == stops.size()) {
                stops.push_back(xy);
                numbers.emplace_back();
            }
            numbers[at] += (numbers[at].empty() ? "" : ",") + std::to_string(stop_count);
        }
        svg::Style path;
        path.stroke = colour;
        path.stroke_width = 2.6;
        path.stroke_opacity = 0.9;
        if (k == 2) path.dash = "7 3";
        if (line.size() >= 2) doc.polyline(line, path);
        svg::Style stop;
        stop.fill = colour;
        stop.stroke = "#ffffff";
        stop.stroke_width = 1.2;
        svg::TextStyle number;
        number.size = 10.5;
        number.bold = true;
        number.fill = colour;
        number.halo = 3.0;
        // Number placement per route: up-left, up-right, down-right.
        const Point label_offsets[] = {Point(-7.0, -6.0), Point(7.0, -6.0),
                                       Point(7.0, 14.0)};
        const Point label_offset = label_offsets[k % 3];
        number.anchor = label_offset.x() < 0.0 ? "end" : "start";
        for (std::size_t i = 0; i < stops.size(); ++i) {
            const Point q = to_px(stops[i]) + offset;
            doc.circle(q.x(), q.y(), 4.2, stop);
            doc.text(q.x() + label_offset.x(), q.y() + label_offset.y(), numbers[i],
                     number);
        }
        doc.end_group();
    }

    doc.begin_group("change labels");
    svg::TextStyle change_label;
    change_label.size = 11.0;
    change_label.bold = true;
    change_label.halo = 3.0;
    change_label.fill = "#111111";
    for (const Label& label : labels) {
        change_label.anchor = label.left ? "end" : "start";
        doc.text(label.at.x(), label.at.y(), label.text, change_label);
    }
    doc.end_group();

    // Start.
    {
        const Point q = to_px(result.start);
        svg::Style start;
        start.fill = "#ffffff";
        start.stroke = "#000000";
        start.stroke_width = 2.2;
        doc.circle(q.x(), q.y(), 7.0, start);
        svg::TextStyle label;
        label.size = 11.5;
        label.bold = true;
        label.halo = 3.0;
        label.anchor = "end";
        doc.text(q.x() - 11.0, q.y() + 4.0, "start", label);
    }

    svg::Style frame;
    frame.stroke = "#555555";
    frame.stroke_width = 1.0;
    doc.rect(kMapLeft, kMapTop, map_width, map_height, frame);

    // Scale bar under the map.
    {
        const double bar_m = step * 2.0;
        const double y = kMapTop + map_height + 48.0;
        svg::Style black;
        black.fill = "#000000";
        svg::Style white;
        white.fill = "#ffffff";
        white.stroke = "#000000";
        white.stroke_width = 1.0;
        doc.rect(kMapLeft, y, step * scale, 6.0, black);
        doc.rect(kMapLeft + step * scale, y, step * scale, 6.0, white);
        svg::TextStyle label;
        label.size = 10.5;
        doc.text(kMapLeft + bar_m * scale + 8.0, y + 7.0, svg::number(bar_m, 0) + " m",
                 label);
    }

    // Legends and the axes glyph.
    double ly = kMapTop;
    ly += svg::legend(doc, legend_left, ly, kLegendWidth, "Routes", route_entries) +
          legend_gap;
    ly += svg::legend(doc, legend_left, ly, kLegendWidth, "Changes by class",
                      class_entries) +
          legend_gap;
    ly += svg::legend(doc, legend_left, ly, kLegendWidth, "Change key", change_entries) +
          legend_gap;
    ly += svg::legend(doc, legend_left, ly, kLegendWidth, "Model", model_entries) +
          legend_gap;
    {
        const Point o(legend_left + 24.0, ly + 50.0);
        svg::Style arrow;
        arrow.stroke = "#000000";
        arrow.stroke_width = 1.6;
        doc.line(o.x(), o.y(), o.x() + 36.0, o.y(), arrow);
        doc.line(o.x(), o.y(), o.x(), o.y() - 36.0, arrow);
        svg::Style head;
        head.fill = "#000000";
        const std::vector<Point> hx{Point(o.x() + 42.0, o.y()),
                                    Point(o.x() + 34.0, o.y() - 4.0),
                                    Point(o.x() + 34.0, o.y() + 4.0)};
        const std::vector<Point> hy{Point(o.x(), o.y() - 42.0),
                                    Point(o.x() - 4.0, o.y() - 34.0),
                                    Point(o.x() + 4.0, o.y() - 34.0)};
        doc.polygon(hx, head);
        doc.polygon(hy, head);
        svg::TextStyle label;
        label.size = 11.0;
        doc.text(o.x() + 46.0, o.y() + 4.0, "+x", label);
        doc.text(o.x() - 6.0, o.y() - 46.0, "+y (up on the map)", label);
    }

    svg::caption(doc, caption_top, caption_lines);
    return {"figure_room_map.svg", title, doc.str()};
}

}  // namespace deltaseek
