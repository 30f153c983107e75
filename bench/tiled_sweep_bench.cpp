// The dense Hall B chassis sweep (0.1 m grid, 72 yaws: about 420,000 poses), the
// materialised sweep_capability() against the tiled sweep_tiled(), in the same run.
// Each runs in a child process of its own, so its peak RSS (wait4's ru_maxrss) and
// page faults are its own; the parent checks the two give the same counts and best V.
// Run: build/release/bench/tiled_sweep_bench [old|new] [threads] [spacing] [yaws]
//   (no mode: both, one after the other; a mode: that one in this process, for perf).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>

namespace {

using namespace deltaseek;

struct Settings {
    int threads = 2;
    double spacing = 0.1;
    int yaws = 72;
};

CandidateSet dense_candidates(const SceneBundle& scene, const Robot& robot,
                              const Settings& settings) {
    CandidateOptions options;
    options.spacing = settings.spacing;
    options.yaws = settings.yaws;
    options.room = scene.defaults.room;
    options.start_hint = *scene.defaults.start;
    options.inflation = robot.circumscribed_radius;
    return generate_candidates(scene.nominal, options);
}

// One sweep; prints "mode poses seconds counts... | best..." on one line.
std::string run(const std::string& mode, const Settings& settings) {
    const SceneBundle scene = load_scene_folder(default_scene_dir());
    const Robot robot = load_robot(default_robot_path());
    const CandidateSet candidates = dense_candidates(scene, robot, settings);
    const VisibilityOptions visibility{VisibilityBackend::kEmbree, settings.threads};
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::int64_t> counts;
    std::vector<double> best;
    std::int64_t poses = 0;
    std::int64_t rays = 0;
    if (mode == "old") {
        const VisibilityEngine actual(scene.actual, visibility);
        const Capability c = sweep_capability(scene, robot, candidates, Sensor::kChassis,
                                              actual, robot.camera);
        counts.assign(c.admissible_counts.begin(), c.admissible_counts.end());
        best = c.best;
        poses = static_cast<std::int64_t>(c.poses.size());
        rays = c.stats.rays;
    } else {
        const ChangeScorer scorer(scene, {VisibilityBackend::kEmbree, 1});
        TiledSweepOptions options;
        options.threads = settings.threads;
        const SweepPart part = sweep_tiled(scorer, robot, candidates, Sensor::kChassis,
                                           robot.camera, options);
        counts = part.admissible;
        best = part.best_values();
        poses = part.poses;
        rays = part.stats.rays;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string line = mode + " poses " + std::to_string(poses) + " rays " +
                       std::to_string(rays) + " sweep_s " + std::to_string(seconds) +
                       " counts";
    for (const std::int64_t c : counts) line += " " + std::to_string(c);
    line += " best";
    char buffer[32];
    for (const double b : best) {
        std::snprintf(buffer, sizeof buffer, " %.17g", b);
        line += buffer;
    }
    return line;
}

struct Child {
    std::string line;
    double wall = 0.0;
    long max_rss_kb = 0;
    long major_faults = 0;
    long minor_faults = 0;
};

Child run_child(const std::string& mode, const Settings& settings) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) std::exit(1);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        close(pipe_fds[0]);
        const std::string line = run(mode, settings) + "\n";
        if (write(pipe_fds[1], line.data(), line.size()) < 0) _exit(1);
        _exit(0);
    }
    close(pipe_fds[1]);
    Child child;
    char buffer[4096];
    for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
        child.line.append(buffer, static_cast<std::size_t>(n));
    close(pipe_fds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "%s sweep failed\n", mode.c_str());
        std::exit(1);
    }
    child.wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    child.max_rss_kb = usage.ru_maxrss;
    child.major_faults = usage.ru_majflt;
    child.minor_faults = usage.ru_minflt;
    if (!child.line.empty() && child.line.back() == '\n') child.line.pop_back();
    return child;
}

// The line without its timing, to compare results.
std::string results_of(const std::string& line) {
    const std::size_t mode_end = line.find(' ');
    const std::size_t timing = line.find(" sweep_s ");
    const std::size_t counts = line.find(" counts");
    return line.substr(mode_end, timing - mode_end) + line.substr(counts);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    Settings settings;
    if (argc > 2) settings.threads = std::atoi(argv[2]);
    if (argc > 3) settings.spacing = std::atof(argv[3]);
    if (argc > 4) settings.yaws = std::atoi(argv[4]);
    if (mode == "old" || mode == "new") {
        std::printf("%s\n", run(mode, settings).c_str());
        return 0;
    }
    std::printf("Hall B chassis sweep, spacing %.3g m, %d yaws, %d threads\n",
                settings.spacing, settings.yaws, settings.threads);
    const Child old_run = run_child("old", settings);
    const Child new_run = run_child("new", settings);
    for (const Child* c : {&old_run, &new_run}) {
        std::printf(
            "%s\n  process wall %.3f s, peak RSS %.1f MB, minor faults %ld, major %ld\n",
            c->line.c_str(), c->wall, c->max_rss_kb / 1024.0, c->minor_faults,
            c->major_faults);
    }
    const bool same = results_of(old_run.line) == results_of(new_run.line);
    std::printf("results identical: %s\n", same ? "yes" : "NO");
    return same ? 0 : 1;
}
