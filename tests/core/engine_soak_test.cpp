// Soak test of the facade's thread-safety (deltaseek/core.h: "every const member is
// thread-safe"): 8 threads drive ONE fresh Engine with 1,000 mixed calls each, and every
// result must equal, exactly, the result of the same call made serially on a second
// Engine (integer counts equal, doubles bit-equal, routes' stations equal). The Engine
// of the concurrent phase is fresh, and each thread's first call touches a lazy part
// (planner model, envelope, a travel-cost row, a route), all released by one latch, so
// the std::call_once paths and the caches are first touched by racing threads.
//
// The mix, per 1,000 calls of a thread (thread t draws from std::mt19937(1000 + t)):
//   score_changes, one pose (isometry; link or optical frame)              150
//   score_changes, 2-8 poses (PoseArray: 4x4 or x y z q; link or optical)  150
//   score_elements, 1-3 elements x 1-4 poses (isometries or PoseArray)     100
//   distance                                                                110
//   distances, 1-16 targets                                                 100
//   distance_field                                                           60
//   driven_path                                                             100
//   plan_route over the candidates (4 planners x 3 configurations x
//     2 travel models; sometimes another start or budget)                    90
//   plan_route over 3-8 given viewpoints and a given model                   20
//   planner_visibility (3 configurations)                                    40
//   envelope                                                                 30
//   travel_costs (2 models): from_site, from_point                           50
// Points come from one menu (the candidate positions and 24 seeded points of the grid's
// extent, some off every free cell), so the distance fields kept stay few.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <latch>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/core.h"
#include "pose_values.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

constexpr int kThreads = 8;
constexpr int kCallsPerThread = 1000;

// A result, exactly: scalars as bit patterns, large arrays by reference (a distance
// field shared with the engine's cache, a planner matrix the engine keeps).
struct Print {
    std::vector<std::uint64_t> scalars;
    std::vector<std::span<const double>> arrays;
    std::vector<std::shared_ptr<const void>> keep;  // what the arrays point into
    std::string error;                              // what the call threw, if it did

    void add(double value) { scalars.push_back(std::bit_cast<std::uint64_t>(value)); }
    void add_int(std::int64_t value) {
        scalars.push_back(static_cast<std::uint64_t>(value));
    }
    void add(const Eigen::Vector2d& xy) {
        add(xy.x());
        add(xy.y());
    }
    void add(const std::string& text) {
        add_int(static_cast<std::int64_t>(text.size()));
        for (const char c : text) add_int(c);
    }
    void add(const DrivenPath& path) {
        add_int(static_cast<std::int64_t>(path.points.size()));
        for (const Eigen::Vector2d& p : path.points) add(p);
        add_int(static_cast<std::int64_t>(path.charged.size()));
        for (const double c : path.charged) add(c);
        add(path.length);
        add(path.unpaid_offsets);
    }
    void add(const EvidenceCounts& counts) {
        add_int(counts.visible.rows());
        add_int(counts.visible.cols());
        add_int(counts.total.rows());
        add_int(counts.total.cols());
        for (Eigen::Index i = 0; i < counts.visible.size(); ++i)
            add_int(counts.visible.data()[i]);
        for (Eigen::Index i = 0; i < counts.total.size(); ++i)
            add_int(counts.total.data()[i]);
    }
    void add(const PlannedRoute& planned) {
        add(planned.planner);
        add_int(static_cast<int>(planned.configuration));
        add_int(static_cast<int>(planned.distance));
        add_int(static_cast<int>(planned.status));
        add_int(static_cast<std::int64_t>(planned.route.stations.size()));
        for (const RouteStation& s : planned.route.stations) {
            add_int(s.viewpoint);
            add(s.step);
            add(s.cumulative);
            add(s.gain);
        }
        add(planned.route.budget_used);
        add_int(static_cast<std::int64_t>(planned.route.unreachable_viewpoints.size()));
        for (const int v : planned.route.unreachable_viewpoints) add_int(v);
        for (const auto& [name, value] : planned.info) {
            add(name);
            add(value);
        }
        add_int(static_cast<std::int64_t>(planned.legs.size()));
        for (const DrivenPath& leg : planned.legs) add(leg);
        for (const Eigen::Vector2d& xy : planned.station_xy) add(xy);
    }
    void add(const CameraEnvelope& camera) {
        add(camera.name);
        add(camera.height);
        add(camera.pitch);
        add(camera.tan_half);
        add(camera.reach);
        add(camera.numeric_reach);
    }
    void add(const EnvelopeReport& report) {
        add(report.far);
        add_int(report.ceiling.has_value());
        add(report.ceiling.value_or(0.0));
        add(report.chassis);
        add_int(static_cast<std::int64_t>(report.wrist.size()));
        for (const CameraEnvelope& w : report.wrist) add(w);
        add(report.wrist_reach);
        add_int(report.band.has_value());
        add(report.band.value_or(0.0));
        add(report.numeric_max_error);
        for (const HeightChange& h : report.height_changes) {
            add(h.id);
            add(h.bottom);
            add(h.above_chassis);
        }
    }
};

// Equal when every scalar is equal and every array holds the same bits.
bool same(const Print& a, const Print& b) {
    if (a.error != b.error || a.scalars != b.scalars ||
        a.arrays.size() != b.arrays.size())
        return false;
    for (std::size_t i = 0; i < a.arrays.size(); ++i) {
        if (a.arrays[i].size() != b.arrays[i].size()) return false;
        if (std::memcmp(a.arrays[i].data(), b.arrays[i].data(),
                        a.arrays[i].size() * sizeof(double)) != 0)
            return false;
    }
    return true;
}

struct Call {
    std::string what;  // for a failure message
    std::function<Print(const Engine&)> run;
};

// What the calls choose from, the same for every thread.
struct Menu {
    std::vector<Eigen::Isometry3d> link[2];     // by Sensor
    std::vector<Eigen::Isometry3d> optical[2];  // the same poses in the optical frame
    std::vector<Eigen::Vector2d> points;
    std::vector<std::string> elements;
    int sites = 0;
};

Menu make_menu(const Engine& engine) {
    Menu menu;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const int s = static_cast<int>(sensor);
        menu.link[s] = engine.candidate_poses().cameras(sensor);
        menu.optical[s] = engine.candidate_poses().cameras(sensor, CameraFrame::kOptical);
    }
    menu.points = engine.candidate_poses().candidates.positions;
    const OccupancyGrid& grid = engine.grid();
    std::mt19937 rng(7);
    const double width = grid.cols() * grid.resolution();
    const double height = grid.rows() * grid.resolution();
    for (int i = 0; i < 24; ++i) {
        const double u = static_cast<double>(rng()) / 4294967296.0;
        const double v = static_cast<double>(rng()) / 4294967296.0;
        // A band of 1 m outside the grid too: points off every free cell.
        menu.points.push_back(grid.origin() + Eigen::Vector2d(-1.0 + (width + 2.0) * u,
                                                              -1.0 + (height + 2.0) * v));
    }
    menu.elements = engine.element_ids();
    menu.sites = engine.travel_costs(TravelModel::kGrid).size();
    return menu;
}

class Draw {
  public:
    Draw(const Menu& menu, int thread) : menu_(menu), rng_(1000 + thread) {}

    int below(int n) { return static_cast<int>(rng_() % static_cast<unsigned>(n)); }
    Eigen::Vector2d point() {
        return menu_.points[below(static_cast<int>(menu_.points.size()))];
    }
    std::vector<Eigen::Vector2d> points(int count) {
        std::vector<Eigen::Vector2d> out;
        for (int i = 0; i < count; ++i) out.push_back(point());
        return out;
    }
    // `count` poses of one sensor in one frame.
    std::vector<Eigen::Isometry3d> poses(int count, CameraFrame frame) {
        const int sensor = below(2);
        const auto& all =
            frame == CameraFrame::kLink ? menu_.link[sensor] : menu_.optical[sensor];
        std::vector<Eigen::Isometry3d> out;
        for (int i = 0; i < count; ++i)
            out.push_back(all[below(static_cast<int>(all.size()))]);
        return out;
    }
    CameraFrame frame() {
        return below(2) == 0 ? CameraFrame::kLink : CameraFrame::kOptical;
    }
    std::vector<std::string> elements(int count) {
        std::vector<std::string> out;
        for (int i = 0; i < count; ++i)
            out.push_back(menu_.elements[below(static_cast<int>(menu_.elements.size()))]);
        return out;
    }
    PlanOptions plan() {
        const std::vector<std::string> names = Engine::planners();
        PlanOptions options;
        options.planner = names[below(static_cast<int>(names.size()))];
        options.configuration = static_cast<Configuration>(below(3));
        options.distance = static_cast<TravelModel>(below(2));
        if (below(4) == 0) options.start = point();
        if (below(4) == 0) options.budget = 10.0 + below(40);
        return options;
    }
    const Menu& menu() const { return menu_; }

  private:
    const Menu& menu_;
    std::mt19937 rng_;
};

std::string describe(const PlanOptions& o) {
    std::ostringstream out;
    out << "plan_route(" << o.planner << ", " << to_string(o.configuration) << ", "
        << to_string(o.distance) << (o.start ? ", start" : "")
        << (o.budget ? ", budget" : "") << ")";
    return out.str();
}

Call score_one(Draw& draw) {
    const CameraFrame frame = draw.frame();
    const auto pose = draw.poses(1, frame);
    return {std::string("score_changes(1 pose, ") + to_string(frame) + ")",
            [pose, frame](const Engine& e) {
                Print p;
                p.add(e.score_changes(pose, frame));
                return p;
            }};
}

Call score_batch(Draw& draw) {
    const CameraFrame frame = draw.frame();
    const auto poses = draw.poses(2 + draw.below(7), frame);
    const PoseLayout layout =
        draw.below(2) == 0 ? PoseLayout::kMatrix4x4 : PoseLayout::kPositionQuaternion;
    const std::vector<double> values = layout == PoseLayout::kMatrix4x4
                                           ? test::row_major(poses)
                                           : test::position_quaternion(poses);
    return {"score_changes(" + std::to_string(poses.size()) + " poses, PoseArray " +
                (layout == PoseLayout::kMatrix4x4 ? "4x4, " : "x y z q, ") +
                to_string(frame) + ")",
            [values, layout, frame](const Engine& e) {
                Print p;
                p.add(e.score_changes(PoseArray{values, layout, frame}));
                return p;
            }};
}

Call score_elements(Draw& draw) {
    const auto ids = draw.elements(1 + draw.below(3));
    const CameraFrame frame = draw.frame();
    const auto poses = draw.poses(1 + draw.below(4), frame);
    if (draw.below(2) == 0) {
        return {"score_elements(isometries)", [ids, poses, frame](const Engine& e) {
                    Print p;
                    p.add(e.score_elements(ids, poses, frame));
                    return p;
                }};
    }
    const std::vector<double> values = test::position_quaternion(poses);
    return {"score_elements(PoseArray)", [ids, values, frame](const Engine& e) {
                Print p;
                p.add(e.score_elements(
                    ids, PoseArray{values, PoseLayout::kPositionQuaternion, frame}));
                return p;
            }};
}

Call distance(Draw& draw) {
    const Eigen::Vector2d a = draw.point();
    const Eigen::Vector2d b = draw.point();
    return {"distance", [a, b](const Engine& e) {
                Print p;
                const auto d = e.distance(a, b);
                p.add_int(d.has_value());
                p.add(d.value_or(0.0));
                return p;
            }};
}

Call distances(Draw& draw) {
    const Eigen::Vector2d a = draw.point();
    const auto to = draw.points(1 + draw.below(16));
    return {"distances", [a, to](const Engine& e) {
                Print p;
                for (const auto& d : e.distances(a, to)) {
                    p.add_int(d.has_value());
                    p.add(d.value_or(0.0));
                }
                return p;
            }};
}

Call distance_field(Draw& draw) {
    const Eigen::Vector2d a = draw.point();
    return {"distance_field", [a](const Engine& e) {
                Print p;
                const auto field = e.distance_field(a);
                p.add_int(field.has_value());
                if (field) {
                    p.add(field->origin);
                    p.add(field->resolution);
                    p.add_int(field->rows);
                    p.add_int(field->cols);
                    p.add(field->source);
                    p.add(field->snap);
                    p.arrays.emplace_back(*field->metres);
                    p.keep.push_back(field->metres);
                }
                return p;
            }};
}

Call driven_path(Draw& draw) {
    const Eigen::Vector2d a = draw.point();
    const Eigen::Vector2d b = draw.point();
    return {"driven_path", [a, b](const Engine& e) {
                Print p;
                const auto path = e.driven_path(a, b);
                p.add_int(path.has_value());
                if (path) p.add(*path);
                return p;
            }};
}

Call plan_route(Draw& draw) {
    const PlanOptions options = draw.plan();
    return {describe(options), [options](const Engine& e) {
                Print p;
                p.add(e.plan_route(options));
                return p;
            }};
}

Call plan_given(Draw& draw) {
    PlanOptions options = draw.plan();
    options.start.reset();
    const auto xy = draw.points(3 + draw.below(6));
    Eigen::MatrixXd visibility(4, static_cast<Eigen::Index>(xy.size()));
    for (Eigen::Index i = 0; i < visibility.size(); ++i)
        visibility.data()[i] = draw.below(1001) / 1000.0;
    return {
        describe(options) + " over " + std::to_string(xy.size()) + " given viewpoints",
        [options, xy, visibility](const Engine& e) {
            Print p;
            p.add(e.plan_route(visibility, xy, options));
            return p;
        }};
}

Call planner_visibility(Draw& draw) {
    const auto configuration = static_cast<Configuration>(draw.below(3));
    return {std::string("planner_visibility(") + to_string(configuration) + ")",
            [configuration](const Engine& e) {
                Print p;
                const Eigen::MatrixXd& v = e.planner_visibility(configuration);
                p.add_int(v.rows());
                p.add_int(v.cols());
                p.arrays.emplace_back(v.data(), static_cast<std::size_t>(v.size()));
                return p;
            }};
}

Call envelope(Draw&) {
    return {"envelope", [](const Engine& e) {
                Print p;
                p.add(e.envelope());
                return p;
            }};
}

Call travel_costs(Draw& draw) {
    const auto model = static_cast<TravelModel>(draw.below(2));
    if (draw.below(2) == 0) {
        const int site = draw.below(draw.menu().sites);
        return {std::string("travel_costs(") + to_string(model) + ").from_site",
                [model, site](const Engine& e) {
                    Print p;
                    const auto row = e.travel_costs(model).from_site(site);
                    p.arrays.emplace_back(*row);
                    p.keep.push_back(row);
                    return p;
                }};
    }
    const Eigen::Vector2d from = draw.point();
    return {std::string("travel_costs(") + to_string(model) + ").from_point",
            [model, from](const Engine& e) {
                Print p;
                for (const double c : e.travel_costs(model).from_point(from)) p.add(c);
                return p;
            }};
}

// A call's result, or the message of what it threw (the same either way, serially or
// not).
Print outcome(const Call& call, const Engine& engine) {
    try {
        return call.run(engine);
    } catch (const std::exception& error) {
        Print p;
        p.error = error.what();
        return p;
    }
}

// One thread's calls. The first touches a lazy part (which one depends on the thread,
// so each is raced by two threads); the rest follow the mix of the header comment.
std::vector<Call> calls_of(const Menu& menu, int thread) {
    Draw draw(menu, thread);
    std::vector<Call> calls;
    using Make = Call (*)(Draw&);
    const Make lazy[] = {planner_visibility, plan_route, envelope, travel_costs};
    calls.push_back(lazy[thread % 4](draw));
    const std::pair<int, Make> mix[] = {
        {150, score_one},         {150, score_batch}, {100, score_elements},
        {110, distance},          {100, distances},   {60, distance_field},
        {100, driven_path},       {90, plan_route},   {20, plan_given},
        {40, planner_visibility}, {30, envelope},     {50, travel_costs}};
    int total = 0;
    for (const auto& [weight, make] : mix) total += weight;
    while (static_cast<int>(calls.size()) < kCallsPerThread) {
        int pick = draw.below(total);
        for (const auto& [weight, make] : mix) {
            if (pick < weight) {
                calls.push_back(make(draw));
                break;
            }
            pick -= weight;
        }
    }
    return calls;
}

TEST(EngineSoak, EightThreadsGiveTheSerialResults) {
    const Engine serial = Engine::from_scene_folder(test::hall_b_dir());
    const Menu menu = make_menu(serial);
    std::vector<std::vector<Call>> calls;
    std::vector<std::vector<Print>> expected(kThreads);
    for (int t = 0; t < kThreads; ++t) {
        calls.push_back(calls_of(menu, t));
        for (const Call& call : calls[t]) expected[t].push_back(outcome(call, serial));
    }
    // The mix has only valid arguments: a serial error would make the soak test vacuous.
    for (int t = 0; t < kThreads; ++t)
        for (std::size_t i = 0; i < calls[t].size(); ++i)
            ASSERT_EQ(expected[t][i].error, "") << "serially: " << calls[t][i].what;

    const Engine engine =
        Engine::from_scene_folder(test::hall_b_dir());  // nothing lazy built
    std::latch start(kThreads);
    std::mutex mutex;
    std::vector<std::string> failures;
    int checked = 0;
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            std::vector<std::string> mine;
            start.arrive_and_wait();
            for (std::size_t i = 0; i < calls[t].size(); ++i) {
                if (!same(outcome(calls[t][i], engine), expected[t][i])) {
                    mine.push_back("thread " + std::to_string(t) + " call " +
                                   std::to_string(i) + " " + calls[t][i].what +
                                   ": differs from the serial result");
                }
            }
            const std::lock_guard lock(mutex);
            checked += static_cast<int>(calls[t].size());
            failures.insert(failures.end(), mine.begin(), mine.end());
        });
    }
    for (std::thread& thread : threads) thread.join();

    EXPECT_EQ(checked, kThreads * kCallsPerThread);
    std::string first;
    for (std::size_t i = 0; i < failures.size() && i < 10; ++i)
        first += failures[i] + "\n";
    EXPECT_TRUE(failures.empty())
        << failures.size() << " of " << checked << " calls differ, the first:\n"
        << first;
}

}  // namespace
}  // namespace deltaseek
