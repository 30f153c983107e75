// IFC import + clip + BVH build of the reference building: the whole storey and
// Hall B, as boxes and as meshes. The BVH is the study's: a VisibilityEngine over
// the imported scene (Embree, one thread), meshes taken from memory. Peak memory is
// getrusage's ru_maxrss, the process's high water mark so far: the benchmarks are
// registered smallest first, so each figure bounds that case from above.
#include <sys/resource.h>

#include <filesystem>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "deltaseek/ifc_import.h"
#include "deltaseek/visibility.h"
#include "scene/ifc_step_scan.h"

namespace deltaseek {
namespace {

std::string ers_ifc() {
    return std::string(DELTASEEK_SOURCE_DIR) +
           "/../shared/reference/deltaseek/ERS_B_STRUCT.ifc";
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

IfcImportOptions options_for(IfcGeometry geometry, bool hall_b) {
    IfcImportOptions options;
    options.geometry = geometry;
    if (hall_b) {
        SceneRoom room;
        room.id = "hall_b";
        room.bounds = {2.7, -6.55, 10.1, 6.5};
        room.z_range = {-0.2, 2.55};
        options.room = room;
    }
    return options;
}

class IfcImport : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State& state) override {
        path_ = ers_ifc();
        available_ = std::filesystem::exists(path_);
        if (available_) {
            options_ = options_for(static_cast<IfcGeometry>(state.range(0)),
                                   state.range(1) != 0);
            elements_ = import_ifc(path_, options_).scene.elements.size();  // warm-up
        }
    }

  protected:
    void run(benchmark::State& state) {
        if (!available_) {
            state.SkipWithError(("reference IFC not found: " + path_).c_str());
            return;
        }
        std::size_t triangles = 0;
        for (auto _ : state) {
            IfcImportResult result = import_ifc(path_, options_);
            triangles = 0;
            std::map<std::string, TriangleMesh> files;
            for (std::size_t i = 0; i < result.meshes.size(); ++i) {
                triangles += result.meshes[i].triangles.size();
                files.emplace(result.scene.elements[i].geometry.mesh_file,
                              std::move(result.meshes[i]));
            }
            const VisibilityEngine engine(result.scene, std::move(files));
            benchmark::DoNotOptimize(engine.element_count());
        }
        state.SetItemsProcessed(state.iterations() * static_cast<long>(elements_));
        state.counters["elements"] = static_cast<double>(elements_);
        state.counters["triangles"] = static_cast<double>(triangles);
        state.counters["peak_rss_MB"] = peak_rss_mb();
    }

    std::string path_;
    bool available_ = false;
    IfcImportOptions options_;
    std::size_t elements_ = 0;
};

// Baseline: the STEP text scan alone (units, names, completeness).
void BM_StepScan(benchmark::State& state) {
    const std::string path = ers_ifc();
    if (!std::filesystem::exists(path)) {
        state.SkipWithError(("reference IFC not found: " + path).c_str());
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(scan_ifc_step(path));
    state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_StepScan)->Unit(benchmark::kMillisecond);

BENCHMARK_DEFINE_F(IfcImport, Import)(benchmark::State& state) { run(state); }
// Args: geometry (0 obb, 1 aabb, 2 mesh), room (0 whole storey, 1 Hall B).
BENCHMARK_REGISTER_F(IfcImport, Import)
    ->ArgNames({"geometry", "hall_b"})
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 1})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
