#pragma once

// One entry per loader for the libFuzzer targets (tests/fuzz/*_fuzz.cpp) and for the
// regression test that replays tests/fuzz/regressions/<target>/*. The loaders read
// paths, so each input is written to a file of the process's own temp folder first.
// Only deltaseek::InputError is caught: any other exception, a crash or a sanitizer
// report is a finding.
//
// Not covered yet: a trajectory loader (issue 9 lists one; deltaseek has none). Add
// its target here when it exists.

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <deltaseek/deltaseek.h>

#include "scene/ifc_step_scan.h"

namespace deltaseek::fuzz {

// The process's temp folder, made once: $TMPDIR/deltaseek-fuzz-PID.
inline const std::filesystem::path& work_dir() {
    static const std::filesystem::path dir = [] {
        std::filesystem::path base = std::filesystem::temp_directory_path() /
                                     ("deltaseek-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(base);
        return base;
    }();
    return dir;
}

inline std::string write_input(const std::filesystem::path& path,
                               const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path.string();
}

// The shipped data folder (scenes/), for the files an input refers to.
inline std::filesystem::path data_dir() {
    return std::filesystem::path(shipped_scenes_dir());
}

inline void call_manifest(const std::uint8_t* data, std::size_t size) {
    const std::string path = write_input(work_dir() / "manifest.yaml", data, size);
    try {
        (void)load_manifest(path);
    } catch (const InputError&) {
    }
}

inline void call_scenario(const std::uint8_t* data, std::size_t size) {
    static const Scene nominal =
        load_manifest((data_dir() / "hall_b" / "nominal.yaml").string());
    const std::string path = write_input(work_dir() / "changes.yaml", data, size);
    try {
        (void)load_scenario(path, nominal);
    } catch (const InputError&) {
    }
}

// scene.yaml in a folder laid out as the shipped one: nominal.yaml and changes.yaml
// beside it, ../robots/husky_a300_ur5e.yaml (links to the shipped files).
inline void call_scene(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path dir = [] {
        const std::filesystem::path root = work_dir() / "scene";
        std::filesystem::create_directories(root / "hall_b");
        std::filesystem::create_directories(root / "robots");
        std::error_code ignored;
        for (const char* name : {"nominal.yaml", "changes.yaml"}) {
            std::filesystem::create_symlink(data_dir() / "hall_b" / name,
                                            root / "hall_b" / name, ignored);
        }
        std::filesystem::create_symlink(data_dir() / "robots" / "husky_a300_ur5e.yaml",
                                        root / "robots" / "husky_a300_ur5e.yaml",
                                        ignored);
        return root / "hall_b";
    }();
    write_input(dir / "scene.yaml", data, size);
    try {
        (void)load_scene_folder(dir.string());
    } catch (const InputError&) {
    }
}

inline void call_robot(const std::uint8_t* data, std::size_t size) {
    const std::string path = write_input(work_dir() / "robot.yaml", data, size);
    try {
        (void)load_robot(path);
    } catch (const InputError&) {
    }
}

inline void call_overlay(const std::uint8_t* data, std::size_t size) {
    const std::string path = write_input(work_dir() / "overlay.yaml", data, size);
    try {
        (void)load_overlay(path);
    } catch (const InputError&) {
    }
}

inline void call_step_scan(const std::uint8_t* data, std::size_t size) {
    const std::string path = write_input(work_dir() / "input.ifc", data, size);
    try {
        (void)scan_ifc_step(path);
    } catch (const InputError&) {
    }
}

using LoaderCall = void (*)(const std::uint8_t*, std::size_t);

// The target named as its folder under tests/fuzz/regressions/; nullopt when unknown.
inline std::optional<LoaderCall> loader_named(std::string_view target) {
    if (target == "manifest") return call_manifest;
    if (target == "scenario") return call_scenario;
    if (target == "scene") return call_scene;
    if (target == "robot") return call_robot;
    if (target == "overlay") return call_overlay;
    if (target == "step_scan") return call_step_scan;
    return std::nullopt;
}

}  // namespace deltaseek::fuzz
