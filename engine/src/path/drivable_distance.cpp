#include "deltaseek/drivable_distance.h"

#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace deltaseek {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Field = std::vector<double>;

std::string cell_text(const GridCell& cell) {
    return "(" + std::to_string(cell.row) + ", " + std::to_string(cell.col) + ")";
}

// Dijkstra over free cells, 8-connected (reference-model §6). Path lengths are kept
// as integer counts of edge and diagonal steps and compared as edges + diagonals *
// sqrt(2): the shortest (edges, diagonals) pair is unique, so the field value is a
// function of the pair alone, whatever order the steps were summed in.
Field dijkstra(const OccupancyGrid& grid, const GridCell& source) {
    // A one-cell occupied border lets the inner loop skip bounds checks.
    const int rows = grid.rows();
    const int cols = grid.cols();
    const int width = cols + 2;
    const std::size_t padded = static_cast<std::size_t>(rows + 2) * width;
    std::vector<std::uint8_t> open(padded, 0);  // free and not yet settled
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            if (grid.is_free({row, col})) open[(row + 1) * width + col + 1] = 1;
        }
    }
    std::vector<double> key(padded, kInfinity);
    std::vector<std::int32_t> edges(padded, 0);
    std::vector<std::int32_t> diagonals(padded, 0);

    using Entry = std::pair<double, int>;  // key, padded index
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    const int start = (source.row + 1) * width + source.col + 1;
    key[start] = 0.0;
    queue.push({0.0, start});

    const int offsets[8] = {-width - 1, -width + 1, width - 1, width + 1,  // diagonals
                            -width,     -1,         1,         width};
    while (!queue.empty()) {
        const int index = queue.top().second;
        queue.pop();
        if (!open[index]) continue;  // settled earlier through a shorter entry
        open[index] = 0;
        for (int n = 0; n < 8; ++n) {
            const int j = index + offsets[n];
            if (!open[j]) continue;
            const std::int32_t e = edges[index] + (n < 4 ? 0 : 1);
            const std::int32_t d = diagonals[index] + (n < 4 ? 1 : 0);
            const double candidate =
                static_cast<double>(e) + static_cast<double>(d) * kSqrt2;
            if (candidate < key[j]) {
                key[j] = candidate;
                edges[j] = e;
                diagonals[j] = d;
                queue.push({candidate, j});
            }
        }
    }

    // Settled cells hold their key; free cells never reached and occupied cells
    // stay infinite.
    Field field(static_cast<std::size_t>(rows) * cols, kInfinity);
    const double resolution = grid.resolution();
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            const double k = key[(row + 1) * width + col + 1];
            if (k != kInfinity)
                field[static_cast<std::size_t>(row) * cols + col] = resolution * k;
        }
    }
    return field;
}

std::optional<double> distance_in_field(const OccupancyGrid& grid, const Field& field,
                                        const GridLocation& from,
                                        const GridLocation& to) {
    // reference-model §6: two points in the same cell cost their straight line.
    if (from.cell == to.cell) return (from.xy - to.xy).norm();
    if (!grid.contains(to.free_cell)) {
        throw std::invalid_argument("DrivableDistance: target cell " +
                                    cell_text(to.free_cell) + " is outside the grid");
    }
    const double d = field[static_cast<std::size_t>(grid.index(to.free_cell))];
    if (d == kInfinity) return std::nullopt;
    return from.snap + d + to.snap;
}

}  // namespace

struct DrivableDistance::Cache {
    std::mutex mutex;
    std::unordered_map<int, std::shared_ptr<const Field>> fields;
    std::deque<int> order;  // insertion order, oldest first
    std::size_t bytes = 0;
};

DrivableDistance::DrivableDistance(OccupancyGrid grid, DrivableDistanceOptions options)
    : grid_(std::move(grid)), options_(options), cache_(std::make_unique<Cache>()) {
    if (!(options_.snap_radius >= 0.0)) {
        throw std::invalid_argument("DrivableDistance: snap_radius must be non-negative");
    }
}

DrivableDistance::~DrivableDistance() = default;
DrivableDistance::DrivableDistance(DrivableDistance&&) noexcept = default;
DrivableDistance& DrivableDistance::operator=(DrivableDistance&&) noexcept = default;

std::optional<GridLocation> DrivableDistance::locate(const Eigen::Vector2d& xy) const {
    if (!xy.allFinite()) return std::nullopt;
    const GridCell cell = grid_.nearest_cell(xy);
    if (grid_.is_free(cell)) return GridLocation{xy, cell, cell, 0.0};

    // reference-model §6: square rings of growing Chebyshev radius. A ring-k cell is
    // at least (k - 1/2) cells from the query point, so no ring past this can hold a
    // centre within the snap radius.
    const double radius = options_.snap_radius;
    const int last_ring =
        static_cast<int>(std::floor(radius / grid_.resolution() + 0.5)) + 1;
    for (int k = 1; k <= last_ring; ++k) {
        std::optional<GridCell> best;
        double best_distance = kInfinity;
        for (int row = cell.row - k; row <= cell.row + k; ++row) {
            if (row < 0 || row >= grid_.rows()) continue;
            const bool edge_row = row == cell.row - k || row == cell.row + k;
            const int step = edge_row ? 1 : 2 * k;
            // Rows, then columns, ascending with a strict `<`: ties keep the lowest.
            for (int col = cell.col - k; col <= cell.col + k; col += step) {
                const GridCell candidate{row, col};
                if (grid_.is_occupied(candidate)) continue;
                const double d = (grid_.cell_centre(candidate) - xy).norm();
                if (d <= radius && d < best_distance) {
                    best = candidate;
                    best_distance = d;
                }
            }
        }
        if (best) return GridLocation{xy, cell, *best, best_distance};
    }
    return std::nullopt;
}

std::shared_ptr<const std::vector<double>> DrivableDistance::field(
    const GridCell& source) const {
    if (grid_.is_occupied(source)) {
        throw std::invalid_argument("DrivableDistance::field: source cell " +
                                    cell_text(source) +
                                    " is occupied or outside the grid");
    }
    const int key = grid_.index(source);
    {
        std::lock_guard lock(cache_->mutex);
        const auto it = cache_->fields.find(key);
        if (it != cache_->fields.end()) return it->second;
    }
    // Computed outside the lock; a concurrent caller may compute the same field, and
    // both get identical values.
    auto computed = std::make_shared<const Field>(dijkstra(grid_, source));
    const std::size_t bytes = computed->size() * sizeof(double);
    std::lock_guard lock(cache_->mutex);
    const auto it = cache_->fields.find(key);
    if (it != cache_->fields.end()) return it->second;
    if (bytes > options_.cache_bytes) return computed;
    while (!cache_->order.empty() && cache_->bytes + bytes > options_.cache_bytes) {
        cache_->fields.erase(cache_->order.front());
        cache_->order.pop_front();
        cache_->bytes -= bytes;  // every field of one grid has the same size
    }
    cache_->fields.emplace(key, computed);
    cache_->order.push_back(key);
    cache_->bytes += bytes;
    return computed;
}

std::optional<double> DrivableDistance::distance(const Eigen::Vector2d& from,
                                                 const Eigen::Vector2d& to) const {
    const std::optional<GridLocation> a = locate(from);
    if (!a) return std::nullopt;
    const std::optional<GridLocation> b = locate(to);
    if (!b) return std::nullopt;
    return distance(*a, *b);
}

std::optional<double> DrivableDistance::distance(const GridLocation& from,
                                                 const GridLocation& to) const {
    if (from.cell == to.cell) return (from.xy - to.xy).norm();
    return distance_in_field(grid_, *field(from.free_cell), from, to);
}

std::vector<std::optional<double>> DrivableDistance::distances_from(
    const Eigen::Vector2d& from, std::span<const Eigen::Vector2d> to) const {
    std::vector<std::optional<double>> out(to.size());
    const std::optional<GridLocation> a = locate(from);
    if (!a) return out;
    const std::shared_ptr<const Field> f = field(a->free_cell);
    for (std::size_t i = 0; i < to.size(); ++i) {
        const std::optional<GridLocation> b = locate(to[i]);
        if (b) out[i] = distance_in_field(grid_, *f, *a, *b);
    }
    return out;
}

std::vector<std::optional<double>> DrivableDistance::distances_from(
    const GridLocation& from, std::span<const GridLocation> to) const {
    std::vector<std::optional<double>> out(to.size());
    const std::shared_ptr<const Field> f = field(from.free_cell);
    for (std::size_t i = 0; i < to.size(); ++i) {
        out[i] = distance_in_field(grid_, *f, from, to[i]);
    }
    return out;
}

std::size_t DrivableDistance::cached_fields() const {
    std::lock_guard lock(cache_->mutex);
    return cache_->fields.size();
}

void DrivableDistance::clear_cache() const {
    std::lock_guard lock(cache_->mutex);
    cache_->fields.clear();
    cache_->order.clear();
    cache_->bytes = 0;
}

}  // namespace deltaseek
