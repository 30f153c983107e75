#include "cpu/sample_culling.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include "deltaseek/kernels/assert.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace deltaseek::kernels::cpu {
namespace {

// Relative slack of the whole-target and whole-group tests: they reject only what is
// clearly outside, so rounding (and a camera rotation orthonormal to ~1e-7, which
// validation allows) never makes them disagree with sample_passes. It costs nothing
// measurable: tens of micrometres of extra sphere radius at room scale.
constexpr double kSlack = 1e-6;

void bounding_sphere(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z, std::int32_t begin, std::int32_t end,
                     Eigen::Vector3d* center, double* radius) {
    Eigen::Vector3d lo =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (std::int32_t i = begin; i < end; ++i) {
        const Eigen::Vector3d p(x[i], y[i], z[i]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    *center = 0.5 * (lo + hi);
    double r2 = 0.0;
    for (std::int32_t i = begin; i < end; ++i) {
        r2 = std::max(r2, (Eigen::Vector3d(x[i], y[i], z[i]) - *center).squaredNorm());
    }
    *radius = std::sqrt(r2);
}

bool normal_less(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
}

// Where cull_camera writes survivors.
struct SurvivorWriter {
    double* x;
    double* y;
    double* z;
    std::int32_t* target;
    std::int32_t* excluded;
};

// Runs sample_passes over one group's samples and appends the passing ones at n;
// returns the new count. Branch-free compaction: every candidate is written, the count
// advances only on a pass (hence the one spare slot in Survivors).
using GroupCull = std::int32_t (*)(const CameraFrustum& f,
                                   const PreparedTargets& prepared,
                                   const SampleGroup& group, std::int32_t target,
                                   std::int32_t excluded, const SurvivorWriter& out,
                                   std::int32_t n);

std::int32_t cull_group_scalar(const CameraFrustum& f, const PreparedTargets& prepared,
                               const SampleGroup& group, std::int32_t target,
                               std::int32_t excluded, const SurvivorWriter& out,
                               std::int32_t n) {
    DS_ASSERT(0 <= group.begin && group.begin <= group.end &&
                  static_cast<std::size_t>(group.end) <= prepared.x.size(),
              "a group's samples lie inside the prepared arrays");
    const double* px = prepared.x.data();
    const double* py = prepared.y.data();
    const double* pz = prepared.z.data();
    const double nx = group.normal.x();
    const double ny = group.normal.y();
    const double nz = group.normal.z();
    for (std::int32_t i = group.begin; i < group.end; ++i) {
        const bool pass = sample_passes(f, px[i], py[i], pz[i], nx, ny, nz);
        out.x[n] = px[i];
        out.y[n] = py[i];
        out.z[n] = pz[i];
        out.target[n] = target;
        out.excluded[n] = excluded;
        n += pass ? 1 : 0;
    }
    return n;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define DELTASEEK_CULL_AVX 1
// (ax * bx + ay * by) + az * bz, lane-wise: the scalar rule's evaluation order.
__attribute__((target("avx"))) inline __m256d dot3(__m256d ax, __m256d ay, __m256d az,
                                                   __m256d bx, __m256d by, __m256d bz) {
    return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ax, bx), _mm256_mul_pd(ay, by)),
                         _mm256_mul_pd(az, bz));
}

// sample_passes four samples at a time. The same IEEE operations in the same order and
// no FMA (target "avx" only), so every decision is bit-identical to the scalar rule;
// the baseline x86-64 build has no AVX, hence the runtime dispatch.
__attribute__((target("avx"))) std::int32_t cull_group_avx(
    const CameraFrustum& f, const PreparedTargets& prepared, const SampleGroup& group,
    std::int32_t target, std::int32_t excluded, const SurvivorWriter& out,
    std::int32_t n) {
    const double* px = prepared.x.data();
    const double* py = prepared.y.data();
    const double* pz = prepared.z.data();
    const __m256d ox = _mm256_set1_pd(f.ox), oy = _mm256_set1_pd(f.oy),
                  oz = _mm256_set1_pd(f.oz);
    const __m256d fx = _mm256_set1_pd(f.fx), fy = _mm256_set1_pd(f.fy),
                  fz = _mm256_set1_pd(f.fz);
    const __m256d lx = _mm256_set1_pd(f.lx), ly = _mm256_set1_pd(f.ly),
                  lz = _mm256_set1_pd(f.lz);
    const __m256d ux = _mm256_set1_pd(f.ux), uy = _mm256_set1_pd(f.uy),
                  uz = _mm256_set1_pd(f.uz);
    const __m256d nx = _mm256_set1_pd(group.normal.x()),
                  ny = _mm256_set1_pd(group.normal.y()),
                  nz = _mm256_set1_pd(group.normal.z());
    const __m256d tan_h = _mm256_set1_pd(f.tan_half_hfov);
    const __m256d tan_v = _mm256_set1_pd(f.tan_half_vfov);
    const __m256d near = _mm256_set1_pd(f.near), far = _mm256_set1_pd(f.far);
    const __m256d min_cos = _mm256_set1_pd(f.min_cos_incidence);
    const __m256d sign = _mm256_set1_pd(-0.0);
    std::int32_t i = group.begin;
    for (; i + 4 <= group.end; i += 4) {
        const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(px + i), ox);
        const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(py + i), oy);
        const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(pz + i), oz);
        const __m256d forward = dot3(fx, fy, fz, dx, dy, dz);
        const __m256d left = dot3(lx, ly, lz, dx, dy, dz);
        const __m256d up = dot3(ux, uy, uz, dx, dy, dz);
        __m256d pass = _mm256_and_pd(_mm256_cmp_pd(forward, near, _CMP_GE_OQ),
                                     _mm256_cmp_pd(forward, far, _CMP_LE_OQ));
        pass =
            _mm256_and_pd(pass, _mm256_cmp_pd(_mm256_andnot_pd(sign, left),
                                              _mm256_mul_pd(forward, tan_h), _CMP_LE_OQ));
        pass =
            _mm256_and_pd(pass, _mm256_cmp_pd(_mm256_andnot_pd(sign, up),
                                              _mm256_mul_pd(forward, tan_v), _CMP_LE_OQ));
        // Blocks wholly outside the frustum (about 60% of those tested on Hall B) skip
        // the square root and the division, the long-latency part.
        if (_mm256_movemask_pd(pass) == 0) continue;
        const __m256d range = _mm256_sqrt_pd(dot3(dx, dy, dz, dx, dy, dz));
        const __m256d cos_incidence =
            _mm256_div_pd(_mm256_xor_pd(dot3(nx, ny, nz, dx, dy, dz), sign), range);
        pass = _mm256_and_pd(pass, _mm256_cmp_pd(cos_incidence, min_cos, _CMP_GE_OQ));
        const int mask = _mm256_movemask_pd(pass);
        for (int lane = 0; lane < 4; ++lane) {
            out.x[n] = px[i + lane];
            out.y[n] = py[i + lane];
            out.z[n] = pz[i + lane];
            out.target[n] = target;
            out.excluded[n] = excluded;
            n += (mask >> lane) & 1;
        }
    }
    // The last 0 to 3 samples, one at a time.
    SampleGroup tail = group;
    tail.begin = i;
    return cull_group_scalar(f, prepared, tail, target, excluded, out, n);
}
#endif

GroupCull select_group_cull() {
#ifdef DELTASEEK_CULL_AVX
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx")) return cull_group_avx;
#endif
    return cull_group_scalar;
}

}  // namespace

PreparedTargets prepare_targets(std::span<const TargetSamples> targets) {
    PreparedTargets out;
    std::int64_t total = 0;
    for (const TargetSamples& t : targets)
        total += static_cast<std::int64_t>(t.points.size());
    out.total_samples = total;
    out.targets.reserve(targets.size());
    out.x.reserve(total);
    out.y.reserve(total);
    out.z.reserve(total);

    std::vector<std::int32_t> order;
    for (const TargetSamples& samples : targets) {
        const auto count = static_cast<std::int32_t>(samples.points.size());
        PreparedTarget prepared;
        prepared.sample_count = count;
        prepared.excluded_geometry = samples.excluded_geometry;
        prepared.group_begin = static_cast<std::int32_t>(out.groups.size());
        const auto first_sample = static_cast<std::int32_t>(out.x.size());

        // Group samples with identical normals (box faces): one plane test per face.
        order.resize(count);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
            return normal_less(samples.normals[a], samples.normals[b]);
        });
        for (std::int32_t i = 0; i < count;) {
            const Eigen::Vector3d& normal = samples.normals[order[i]];
            SampleGroup group;
            group.normal = normal;
            group.begin = static_cast<std::int32_t>(out.x.size());
            group.min_offset = std::numeric_limits<double>::infinity();
            std::int32_t j = i;
            for (; j < count && samples.normals[order[j]] == normal; ++j) {
                const Eigen::Vector3d& p = samples.points[order[j]];
                out.x.push_back(p.x());
                out.y.push_back(p.y());
                out.z.push_back(p.z());
                group.min_offset = std::min(group.min_offset, normal.dot(p));
            }
            group.end = static_cast<std::int32_t>(out.x.size());
            group.normal_norm = normal.norm();
            bounding_sphere(out.x, out.y, out.z, group.begin, group.end, &group.center,
                            &group.radius);
            out.groups.push_back(group);
            i = j;
        }
        prepared.group_end = static_cast<std::int32_t>(out.groups.size());
        DS_ASSERT(static_cast<std::int32_t>(out.x.size()) - first_sample == count,
                  "the groups of a target hold each of its samples once");
        if (count > 0) {
            bounding_sphere(out.x, out.y, out.z, first_sample, first_sample + count,
                            &prepared.center, &prepared.radius);
        }
        out.targets.push_back(prepared);
    }
    return out;
}

CameraFrustum make_frustum(const Eigen::Isometry3d& world_from_camera,
                           const CameraModel& camera) noexcept {
    const Eigen::Matrix3d rotation = world_from_camera.linear();
    const Eigen::Vector3d origin = world_from_camera.translation();
    CameraFrustum f;
    f.ox = origin.x();
    f.oy = origin.y();
    f.oz = origin.z();
    f.fx = rotation(0, 0);
    f.fy = rotation(1, 0);
    f.fz = rotation(2, 0);
    f.lx = rotation(0, 1);
    f.ly = rotation(1, 1);
    f.lz = rotation(2, 1);
    f.ux = rotation(0, 2);
    f.uy = rotation(1, 2);
    f.uz = rotation(2, 2);
    f.tan_half_hfov = camera.tan_half_hfov;
    f.tan_half_vfov = camera.tan_half_vfov;
    f.near = camera.near;
    f.far = camera.far;
    f.min_cos_incidence = camera.min_cos_incidence;
    f.inv_side_h = 1.0 / std::sqrt(1.0 + camera.tan_half_hfov * camera.tan_half_hfov);
    f.inv_side_v = 1.0 / std::sqrt(1.0 + camera.tan_half_vfov * camera.tan_half_vfov);
    return f;
}

bool sphere_may_touch_frustum(const CameraFrustum& f, const Eigen::Vector3d& center,
                              double radius) noexcept {
    const double dx = center.x() - f.ox;
    const double dy = center.y() - f.oy;
    const double dz = center.z() - f.oz;
    const double forward = f.fx * dx + f.fy * dy + f.fz * dz;
    const double left = f.lx * dx + f.ly * dy + f.lz * dz;
    const double up = f.ux * dx + f.uy * dy + f.uz * dz;
    const double r =
        radius + kSlack * (radius + std::abs(dx) + std::abs(dy) + std::abs(dz) + f.far);
    // The frustum is the intersection of six half-spaces: near and far planes along +x,
    // and four side planes through the origin, |left| <= forward * tan. A sphere wholly
    // outside any one of them misses it.
    return forward + r >= f.near && forward - r <= f.far &&
           (std::abs(left) - forward * f.tan_half_hfov) * f.inv_side_h <= r &&
           (std::abs(up) - forward * f.tan_half_vfov) * f.inv_side_v <= r;
}

bool group_may_pass_incidence(const CameraFrustum& f, const SampleGroup& group) noexcept {
    const double dx = f.ox - group.center.x();
    const double dy = f.oy - group.center.y();
    const double dz = f.oz - group.center.z();
    const double origin_offset =
        group.normal.x() * f.ox + group.normal.y() * f.oy + group.normal.z() * f.oz;
    // Every sample s has normal.dot(c - s) <= max_dot, and |c - s| >= distance - radius
    // (distance from the camera to the group's sphere centre).
    const double max_dot = origin_offset - group.min_offset;
    const double slack = kSlack * (std::abs(origin_offset) + std::abs(group.min_offset) +
                                   group.normal_norm * (std::abs(dx) + std::abs(dy) +
                                                        std::abs(dz) + group.radius)) +
                         1e-12;
    const double limit = f.min_cos_incidence;
    if (limit <= 0.0) return limit < 0.0 || max_dot >= -slack;
    // A sample passes only if max_dot >= limit * (distance - radius): camera in front of
    // the face plane and not too oblique to all of the face. Squared, so no sqrt.
    const double lhs = max_dot + limit * group.radius + slack;
    if (lhs < 0.0) return false;
    return lhs * lhs >= limit * limit * (dx * dx + dy * dy + dz * dz);
}

void Survivors::reserve(const PreparedTargets& prepared) {
    // One slot of slack: cull_camera writes each candidate before deciding to keep it.
    const auto capacity = static_cast<std::size_t>(prepared.total_samples) + 1;
    x.resize(capacity);
    y.resize(capacity);
    z.resize(capacity);
    target.resize(capacity);
    excluded.resize(capacity);
    count = 0;
}

void cull_camera(const PreparedTargets& prepared, const CameraFrustum& frustum,
                 Survivors* out, CullCounters* counters) noexcept {
    static const GroupCull cull_group = select_group_cull();
    const SurvivorWriter writer{out->x.data(), out->y.data(), out->z.data(),
                                out->target.data(), out->excluded.data()};
    std::int32_t n = 0;
    std::int64_t rejected = 0;
    std::int64_t candidates = 0;

    const auto target_count = static_cast<std::int32_t>(prepared.targets.size());
    for (std::int32_t t = 0; t < target_count; ++t) {
        const PreparedTarget& target = prepared.targets[t];
        candidates += target.sample_count;
        if (target.sample_count == 0) continue;
        if (!sphere_may_touch_frustum(frustum, target.center, target.radius)) {
            ++rejected;
            continue;
        }
        DS_ASSERT(
            0 <= target.group_begin && target.group_begin <= target.group_end &&
                static_cast<std::size_t>(target.group_end) <= prepared.groups.size(),
            "a target's groups lie inside PreparedTargets::groups");
        const bool one_group = target.group_end - target.group_begin == 1;
        bool tested = false;
        for (std::int32_t g = target.group_begin; g < target.group_end; ++g) {
            const SampleGroup& group = prepared.groups[g];
            if (!group_may_pass_incidence(frustum, group)) continue;
            if (!one_group && group.end - group.begin > 1 &&
                !sphere_may_touch_frustum(frustum, group.center, group.radius)) {
                continue;
            }
            tested = true;
            // Every candidate is written before it is kept: the group needs its size
            // plus the one spare slot of Survivors::reserve.
            DS_ASSERT(
                static_cast<std::size_t>(n) + (group.end - group.begin) < out->x.size(),
                "Survivors were reserved for these prepared targets");
            n = cull_group(frustum, prepared, group, t, target.excluded_geometry, writer,
                           n);
        }
        if (!tested) ++rejected;
    }
    out->count = n;
    counters->candidate_samples += candidates;
    counters->surviving_samples += n;
    counters->rejected_targets += rejected;
}

}  // namespace deltaseek::kernels::cpu
