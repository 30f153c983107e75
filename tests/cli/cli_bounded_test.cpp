// Issue 19 section 3: every command works in bounded memory or refuses at once, in one
// line with the estimate and the option that raises the limit; errors that echo a
// value echo at most a few hundred characters of it; assimp's entity errors name
// their line; a start or a room outside the scene is said to be so (E8, E10).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>
#include <deltaseek/reports.h>
#include <gtest/gtest.h>

#include "sanitizers.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

constexpr const char* kOneGigabyte = "1073741824";

struct Timed {
    test::CommandResult result;
    double seconds = 0.0;
};

// The command under a 1 GB address-space limit (the bound every command keeps) and a
// 60 s timeout. Under AddressSanitizer no address-space limit can be set (its shadow
// memory reserves terabytes), so there the timeout alone guards the run: a refusal
// that came after the work would still take far longer than the 10 s allowed below.
Timed run_bounded(const std::string& args) {
    const auto begin = std::chrono::steady_clock::now();
    Timed timed;
    const std::string limit =
        test::kAsan ? std::string() : std::string("prlimit --as=") + kOneGigabyte + " ";
    timed.result =
        test::run_command(limit + "timeout 60 " + test::cli_path() + " " + args);
    timed.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return timed;
}

bool one_line(const std::string& text) {
    return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

struct Heavy {
    std::string args;
    std::string starts;  // the line's beginning
    std::string option;  // the option named as the way to raise the limit
};

// Each request took 3 to 8 GB before anything was said (issue 19's table); now each is
// refused at once, under 1 GB, in one line giving the estimate.
TEST(CliBounded, HeavyRequestsAreRefusedAtOnceWithTheEstimate) {
    const std::vector<Heavy> cases{
        {"paths --spacing 0.01 --quiet", "deltaseek paths: 583,287 positions",
         "(--max-pairs raises it)"},
        {"paths --yaws 360 --spacing 0.05 --quiet", "deltaseek paths: 23,338 positions",
         "(--max-pairs raises it)"},
        {"poses --yaws 360 --spacing 0.05 --json --quiet", "deltaseek poses: 23,338",
         "(--max-poses raises it)"},
        {"study --spacing 0.01 --quiet", "deltaseek study: 583,287 positions",
         "(--max-poses raises it)"},
        {"study --spacing 0.07 --quiet",
         "deltaseek study: 11,929 positions make 7.1e7 pairs", "(--max-pairs raises it)"},
        {"study --yaws 360 --spacing 0.05 --quiet", "deltaseek study: 23,338 positions",
         "(--max-poses raises it)"},
    };
    for (const Heavy& c : cases) {
        const Timed t = run_bounded(c.args);
        EXPECT_EQ(t.result.status, 2) << c.args << ": " << t.result.err;
        EXPECT_TRUE(one_line(t.result.err)) << c.args << ": " << t.result.err;
        EXPECT_EQ(t.result.err.rfind(c.starts, 0), 0u) << c.args << ": " << t.result.err;
        EXPECT_NE(t.result.err.find(c.option), std::string::npos) << t.result.err;
        EXPECT_NE(t.result.err.find(" at the measured "), std::string::npos)
            << t.result.err;
        EXPECT_TRUE(t.result.out.empty()) << c.args;
        EXPECT_LT(t.seconds, 10.0) << c.args;
    }
}

TEST(CliBounded, PathsRefusalGivesPairsBytesAndHours) {
    const Timed t = run_bounded("paths --spacing 0.01 --quiet");
    ASSERT_EQ(t.result.status, 2) << t.result.err;
    // 583,287 positions make 1.7e11 pairs: said at once, with the bytes and hours.
    EXPECT_NE(t.result.err.find("positions make 1.7e11 pairs (about 1.4 TB of ratios"),
              std::string::npos)
        << t.result.err;
    EXPECT_NE(t.result.err.find(", ~31 min at the measured "), std::string::npos)
        << t.result.err;
    EXPECT_NE(t.result.err.find("over the limit of 5e7 pairs (--max-pairs raises it)"),
              std::string::npos)
        << t.result.err;
}

// The text of `poses` counts the poses without holding them: 8.4 million base poses in
// well under 1 GB (it took 7.9 GB).
TEST(CliBounded, PosesTextCountsDenseGridsInBoundedMemory) {
    const Timed t = run_bounded("poses --yaws 360 --spacing 0.05 --quiet");
    ASSERT_EQ(t.result.status, 0) << t.result.err;
    EXPECT_NE(t.result.out.find("base poses  8401680\n"), std::string::npos)
        << t.result.out;
    EXPECT_NE(t.result.out.find("chassis     8401680 distinct camera poses\n"),
              std::string::npos)
        << t.result.out;
    EXPECT_NE(t.result.out.find("wrist       42008400 camera poses (5 postures)\n"),
              std::string::npos)
        << t.result.out;
}

TEST(CliBounded, TheLimitOptionsRaiseAndLowerTheLimits) {
    // 60 positions make 1770 pairs (the default study).
    const Timed under = run_bounded("paths --max-pairs 1770 --quiet");
    EXPECT_EQ(under.result.status, 0) << under.result.err;
    const Timed over = run_bounded("paths --max-pairs 1769 --quiet");
    EXPECT_EQ(over.result.status, 2);
    EXPECT_EQ(
        over.result.err,
        "deltaseek paths: 60 positions make 1,770 pairs (about 14 kB of ratios and "
        "59 distance fields of 48,689 cells, <1 s at the measured 9.4e7 pairs/s and "
        "3.6e8 field cells/s); "
        "over the limit of 1,769 pairs (--max-pairs raises it)\n");
    const Timed poses = run_bounded("poses --json --max-poses 239 --quiet");
    EXPECT_EQ(poses.result.status, 2);
    EXPECT_EQ(poses.result.err.rfind("deltaseek poses: 60 positions make 240 base poses "
                                     "(1,440 camera poses, about ",
                                     0),
              0u)
        << poses.result.err;
    const Timed study = run_bounded("study --max-poses 239 --quiet");
    EXPECT_EQ(study.result.status, 2);
    EXPECT_NE(study.result.err.find("over the limit of 239 base poses (--max-poses "
                                    "raises it)"),
              std::string::npos)
        << study.result.err;
    EXPECT_EQ(run_bounded("study --max-poses 240 --max-pairs 1770 --quiet").result.status,
              0);
    // Written as digits or as 5e7; a fraction or zero is no count.
    EXPECT_EQ(run_bounded("paths --max-pairs 1.77e3 --quiet").result.status, 0);
    const Timed bad = run_bounded("paths --max-pairs 0.5");
    EXPECT_EQ(bad.result.status, 2);
    EXPECT_EQ(bad.result.err,
              "--max-pairs: must be a whole number from 1 to 2e9 (digits or as 5e7), got "
              "'0.5'\n");
}

// poses --json writes pose by pose; the bytes are those it wrote as one document.
TEST(CliBounded, PosesJsonStreamsTheSameDocument) {
    const std::string file = test::write_temp_file("poses-streamed.json", "");
    std::filesystem::remove(file);
    const auto out = test::run_cli("poses --json --spacing 0.5 --yaws 16 --quiet");
    ASSERT_EQ(out.status, 0) << out.err;
    const auto to_file =
        test::run_cli("poses --json --spacing 0.5 --yaws 16 --quiet --out " + file);
    ASSERT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_EQ(test::read_file(file), out.out);
    // One document: the poses list closes it.
    EXPECT_EQ(out.out.substr(out.out.size() - 8), "}\n  ]\n}\n");
}

// The streamed document is byte for byte the one poses_json() builds in memory, for
// the default grid, a denser one and an empty one.
TEST(CliBounded, StreamedPosesJsonIsPosesJsonByteForByte) {
    const SceneBundle scene = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(test::robot_path());
    const Provenance source = provenance_of("poses", scene, robot);
    for (const double spacing : {1.0, 0.5}) {
        CandidateOptions options;
        options.spacing = spacing;
        options.yaws = spacing == 1.0 ? 4 : 16;
        options.inflation = robot.circumscribed_radius;
        options.room = scene.defaults.room;
        const CandidateSet candidates = generate_candidates(scene.nominal, options);
        ASSERT_FALSE(candidates.positions.empty());
        const std::string whole =
            poses_json(source, candidates, robot, chassis_poses(candidates, robot),
                       wrist_poses(candidates, robot));
        std::string streamed;
        int pieces = 0;
        std::int64_t last_done = -1;
        write_poses_json(
            source, candidates, robot,
            [&](std::string_view piece) {
                streamed.append(piece);
                ++pieces;
            },
            [&](std::int64_t done, std::int64_t) { last_done = done; });
        EXPECT_EQ(streamed, whole) << "spacing " << spacing;
        EXPECT_EQ(last_done, candidates.base_pose_count() * 6);
        if (spacing == 0.5) {
            EXPECT_GT(pieces, 2);  // 6.5 MB: written in pieces
        }
    }
    const CandidateSet none;
    std::string streamed;
    write_poses_json(source, none, robot,
                     [&](std::string_view piece) { streamed.append(piece); });
    EXPECT_EQ(streamed, poses_json(source, none, robot, {}, {}));
}

TEST(CliBounded, StudyStartOutsideTheSceneIsRefusedAsCompareDoes) {
    const auto result = test::run_cli("study --start 100 100 --quiet");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err,
              "--start: (100, 100) is outside every free cell of the occupancy grid\n");
    EXPECT_TRUE(result.out.empty());
    // Inside the scene it still snaps to the nearest candidate.
    const auto inside = test::run_cli("study --start 6.4 4.5 --quiet");
    EXPECT_EQ(inside.status, 0) << inside.err;
}

TEST(CliBounded, RoomOutsideTheSceneSaysSoWithTheExtent) {
    const auto result = test::run_cli("poses --room 100 100 110 110");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err.rfind("--room: the room rectangle 100 100 110 110 lies outside "
                               "the scene's extent (x ",
                               0),
              0u)
        << result.err;
    EXPECT_EQ(result.err.find("clear of every obstacle"), std::string::npos)
        << result.err;
    EXPECT_TRUE(one_line(result.err)) << result.err;
}

// A 6 MB value in an error is cut to a few hundred characters.
TEST(CliBounded, ErrorsEchoAtMostAFewHundredCharactersOfAValue) {
    const std::string huge(6 * 1024 * 1024, 'a');
    const std::string hall_b = test::hall_b_dir();
    const std::filesystem::path dir =
        std::filesystem::path(test::write_temp_file("huge-scene.keep", ""))
            .parent_path() /
        "huge-scene";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "scene.yaml")
        << "schema_version: 1\nname: huge\nmanifest: " << hall_b
        << "/nominal.yaml\nscenario: " << huge << "\n";
    const auto scene = test::run_cli("study --quiet --scene " + dir.string());
    EXPECT_EQ(scene.status, 2);
    EXPECT_TRUE(one_line(scene.err));
    EXPECT_LT(scene.err.size(), 600u) << scene.err.substr(0, 600);
    EXPECT_NE(scene.err.find("scene.yaml:4: 'scenario' is not a file name: 'aaaa"),
              std::string::npos)
        << scene.err.substr(0, 600);
    EXPECT_NE(scene.err.find("...' (6291456 characters)"), std::string::npos)
        << scene.err.substr(0, 600);

    // A number that is 6 MB of text.
    const std::string manifest = test::read_file(hall_b + "/nominal.yaml");
    const std::size_t at = manifest.find("schema_version: 1");
    ASSERT_NE(at, std::string::npos);
    std::string broken = manifest;
    broken.replace(at, std::string("schema_version: 1").size(),
                   "schema_version: " + huge);
    const std::string path = test::write_temp_file("huge-number.yaml", broken);
    const auto number = test::run_cli("poses --manifest " + path);
    EXPECT_EQ(number.status, 2);
    EXPECT_TRUE(one_line(number.err));
    EXPECT_LT(number.err.size(), 600u) << number.err.substr(0, 600);

    // A command-line value.
    const auto option = test::run_cli("poses --spacing " + std::string(5000, '9') + "x");
    EXPECT_EQ(option.status, 2);
    EXPECT_LT(option.err.size(), 600u) << option.err.substr(0, 600);
    EXPECT_NE(option.err.find("(5001 characters)"), std::string::npos) << option.err;
    // CLI11's own messages echo the value too: cut the same way.
    for (const char* name :
         {"study --config ", "poses --manifest ", "study --planner "}) {
        const auto member = test::run_cli(name + std::string(10000, 'a'));
        EXPECT_EQ(member.status, 2) << name;
        EXPECT_TRUE(one_line(member.err)) << name;
        EXPECT_LT(member.err.size(), 600u) << member.err.substr(0, 600);
        EXPECT_NE(member.err.find("... (10000 characters)"), std::string::npos)
            << member.err.substr(0, 600);
    }
}

TEST(CliBounded, AssimpEntityErrorsNameTheirLine) {
    const std::string out = test::write_temp_file("entity-error.keep", "") + ".out";
    const std::string ifc =
        test::source_dir() + "/scenes/fixtures/ifc/entity_type_error.ifc";
    const auto result = test::run_cli("import --quiet --ifc " + ifc + " --out " + out);
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err.rfind(ifc + ":39: assimp could not read the file: (entity #106) "
                                     "type error",
                               0),
              0u)
        << result.err;
    EXPECT_TRUE(one_line(result.err)) << result.err;
}

}  // namespace
}  // namespace deltaseek
