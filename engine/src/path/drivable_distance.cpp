#include "deltaseek/drivable_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "deltaseek/error.h"
#include "deltaseek/kernels/assert.h"
#include "path/page_memory.h"

namespace deltaseek {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string cell_text(const GridCell& cell) {
    return "(" + std::to_string(cell.row) + ", " + std::to_string(cell.col) + ")";
}

// A path length as integer counts of edge and diagonal steps (docs/model.md §6).
// Lengths compare as edges + diagonals * sqrt(2); the shortest pair is unique because
// sqrt(2) is irrational, so a field value is a function of the pair alone, whatever
// order the cells were settled in, and D(p, q) == D(q, p) exactly.
struct Steps {
    std::int32_t edges;
    std::int32_t diagonals;
};
// Sentinels, in `edges`: a blocked cell (occupied, or the padding border) has the key
// -1, so no step into it is ever shorter; a free cell not reached yet has ~1e9.
constexpr std::int32_t kBlocked = -1;
constexpr std::int32_t kUnreached = std::int32_t{1} << 30;

// The expressions of the previous implementation, kept bit for bit: the key is
// double(edges) + double(diagonals) * sqrt(2), the field value resolution * key.
inline double steps_key(std::int32_t edges, std::int32_t diagonals) {
    return static_cast<double>(edges) + static_cast<double>(diagonals) * kSqrt2;
}
inline double steps_metres(double resolution, std::int32_t edges,
                           std::int32_t diagonals) {
    const double key = steps_key(edges, diagonals);
    return resolution * key;
}

using path_memory::FieldArena;
using path_memory::PageBlock;
using path_memory::round_up;

// ---- Fields ---------------------------------------------------------------------------

// The grid with a one-cell blocked border, row-major with width cols + 2, as the
// initial step counts of a field run. Built once per DrivableDistance, so a run
// starts from a copy and its inner loop needs no bounds checks.
struct PaddedGrid {
    int rows = 0;
    int cols = 0;
    int width = 0;
    std::size_t size = 0;  // (rows + 2) * width
    std::unique_ptr<PageBlock> block;
    const Steps* initial() const { return reinterpret_cast<const Steps*>(block->data()); }
};

PaddedGrid padded_grid(const OccupancyGrid& grid) {
    PaddedGrid padded;
    padded.rows = grid.rows();
    padded.cols = grid.cols();
    padded.width = padded.cols + 2;
    padded.size = static_cast<std::size_t>(padded.rows + 2) * padded.width;
    padded.block = std::make_unique<PageBlock>(padded.size * sizeof(Steps));
    Steps* initial = reinterpret_cast<Steps*>(padded.block->data());
    std::fill(initial, initial + padded.size, Steps{kBlocked, 0});
    for (int row = 0; row < padded.rows; ++row) {
        for (int col = 0; col < padded.cols; ++col) {
            if (grid.is_free({row, col}))
                initial[static_cast<std::size_t>(row + 1) * padded.width + col + 1] =
                    Steps{kUnreached, 0};
        }
    }
    return padded;
}

// One distance field as stored in the cache: the step counts of every cell
// (row-major, grid size), packed as small as the field allows: 2 bytes a cell on
// Hall B, against 8 for a double.
struct StoredField {
    enum class Format : std::uint8_t {
        kPairs8,   // uint16 (edges << 8) | diagonals; edges <= 255, diagonals <= 254
        kPairs16,  // uint32 (edges << 16) | diagonals; edges <= 65535, diagonals <= 65534
        kMetres,   // double, the value itself; +infinity: none
    };
    static constexpr std::uint16_t kNone8 = 0xFFFF;  // unreachable or blocked
    static constexpr std::uint32_t kNone16 = 0xFFFFFFFF;

    Format format = Format::kMetres;
    double resolution = 0.0;
    std::size_t cells = 0;
    std::shared_ptr<const PageBlock> block;  // owns `codes`
    const void* codes = nullptr;

    std::size_t bytes() const {
        const std::size_t each = format == Format::kPairs8    ? sizeof(std::uint16_t)
                                 : format == Format::kPairs16 ? sizeof(std::uint32_t)
                                                              : sizeof(double);
        return cells * each;
    }

    // Grid distance D to a cell (row-major index), metres; +infinity if unreachable.
    double at(std::size_t cell) const {
        switch (format) {
            case Format::kPairs8: {
                const std::uint16_t v = static_cast<const std::uint16_t*>(codes)[cell];
                if (v == kNone8) return kInfinity;
                return steps_metres(resolution, v >> 8, v & 0xFF);
            }
            case Format::kPairs16: {
                const std::uint32_t v = static_cast<const std::uint32_t*>(codes)[cell];
                if (v == kNone16) return kInfinity;
                return steps_metres(resolution, static_cast<std::int32_t>(v >> 16),
                                    static_cast<std::int32_t>(v & 0xFFFF));
            }
            case Format::kMetres:
                break;
        }
        return static_cast<const double*>(codes)[cell];
    }

    // The step counts to a cell (row-major index); false when unreachable or
    // blocked. Only for kPairs8 and kPairs16 (kMetres keeps no counts).
    bool steps_at(std::size_t cell, Steps& out) const {
        if (format == Format::kPairs8) {
            const std::uint16_t v = static_cast<const std::uint16_t*>(codes)[cell];
            if (v == kNone8) return false;
            out = Steps{v >> 8, v & 0xFF};
            return true;
        }
        const std::uint32_t v = static_cast<const std::uint32_t*>(codes)[cell];
        if (v == kNone16) return false;
        out = Steps{static_cast<std::int32_t>(v >> 16),
                    static_cast<std::int32_t>(v & 0xFFFF)};
        return true;
    }
};

// Per-thread scratch for field runs, kept so that a run touches no fresh memory.
struct Workspace {
    std::unique_ptr<PageBlock> block;  // steps, then settled flags
    Steps* steps = nullptr;
    std::uint8_t* settled = nullptr;
    std::array<std::vector<std::int32_t>, 4> buckets;  // circular, by floor(key)

    void reserve(std::size_t size) {
        const std::size_t bytes = size * (sizeof(Steps) + 1);
        if (!block || block->size() < bytes) {
            block.reset();
            block = std::make_unique<PageBlock>(bytes);
        }
        steps = reinterpret_cast<Steps*>(block->data());
        settled = reinterpret_cast<std::uint8_t*>(block->data() + size * sizeof(Steps));
    }
};

Workspace& thread_workspace() {
    static thread_local Workspace workspace;
    return workspace;
}

template <typename Code, typename Encode>
void encode_field(const Steps* steps, const PaddedGrid& padded, Code none, Encode encode,
                  Code* out) {
    for (int row = 0; row < padded.rows; ++row) {
        const Steps* in = steps + static_cast<std::size_t>(row + 1) * padded.width + 1;
        Code* o = out + static_cast<std::size_t>(row) * padded.cols;
        for (int col = 0; col < padded.cols; ++col) {
            const Steps s = in[col];
            o[col] = s.edges >= 0 && s.edges < kUnreached ? encode(s) : none;
        }
    }
}

// Dijkstra over free cells, 8-connected (docs/model.md §6), on integer step counts.
//
// The queue is a bucket queue of width 1 (Dinitz): bucket b holds the cells with a
// tentative key in [b, b + 1). Every step costs at least 1, so no cell of bucket b can
// improve another cell of bucket b: when bucket b comes up, the keys in it are final
// and it is settled in any order. A step from bucket b lands in bucket b + 1 (edge,
// + 1) or b + 1 / b + 2 (diagonal, + 1.414), so four circular buckets suffice.
// floor(key) is exact here: the fractional part of d * sqrt(2) is never within
// rounding error of an integer for any d a grid can hold, so an edge step always
// moves exactly one bucket on. The result equals the binary-heap Dijkstra's bit for
// bit (both find the unique shortest step counts; a test compares them).
// Runs the field into the thread's workspace and returns its step counts (padded
// layout: reached cells their final counts, unreached ones kUnreached, blocked ones
// kBlocked); the largest counts reached go to max_edges and max_diagonals.
const Steps* run_steps(const PaddedGrid& padded, const GridCell& source,
                       std::int32_t& max_edges_out, std::int32_t& max_diagonals_out) {
    const int width = padded.width;
    Workspace& ws = thread_workspace();
    ws.reserve(padded.size);
    std::copy(padded.initial(), padded.initial() + padded.size, ws.steps);
    std::fill(ws.settled, ws.settled + padded.size, std::uint8_t{0});
    for (auto& bucket : ws.buckets) bucket.clear();
    Steps* const steps = ws.steps;
    std::uint8_t* const settled = ws.settled;

    DS_ASSERT(0 <= source.row && source.row < padded.rows && 0 <= source.col &&
                  source.col < padded.cols,
              "the field's source is a cell of the grid");
    const std::int32_t start = (source.row + 1) * width + source.col + 1;
    steps[start] = Steps{0, 0};
    ws.buckets[0].push_back(start);
    std::size_t pending = 1;  // entries in the buckets, stale ones included
    std::int32_t max_edges = 0;
    std::int32_t max_diagonals = 0;

    const std::int32_t orthogonal[4] = {-width, -1, 1, width};
    const std::int32_t diagonal[4] = {-width - 1, -width + 1, width - 1, width + 1};
    for (std::size_t b = 0; pending > 0; ++b) {
        std::vector<std::int32_t>& bucket = ws.buckets[b & 3];
        // Steps never land in this bucket, so it does not grow while it is read.
        for (const std::int32_t index : bucket) {
            if (settled[index]) continue;  // a stale or repeated entry
            // The blocked border ring is never settled, so all 8 neighbours of a
            // settled cell lie inside the padded grid.
            DS_ASSERT(index > width &&
                          static_cast<std::size_t>(index) + width + 1 < padded.size,
                      "a settled cell is inside the blocked border");
            settled[index] = 1;
            const Steps s = steps[index];
            max_edges = std::max(max_edges, s.edges);
            max_diagonals = std::max(max_diagonals, s.diagonals);
            const Steps by_edge{s.edges + 1, s.diagonals};
            const Steps by_diagonal{s.edges, s.diagonals + 1};
            const double edge_key = steps_key(by_edge.edges, by_edge.diagonals);
            const double diagonal_key =
                steps_key(by_diagonal.edges, by_diagonal.diagonals);
            DS_ASSERT(static_cast<std::size_t>(edge_key) == b + 1,
                      "an edge step moves exactly one bucket on");
            DS_ASSERT(static_cast<std::size_t>(diagonal_key) == b + 1 ||
                          static_cast<std::size_t>(diagonal_key) == b + 2,
                      "a diagonal step moves one or two buckets on");
            std::vector<std::int32_t>& edge_bucket =
                ws.buckets[static_cast<std::size_t>(edge_key) & 3];
            std::vector<std::int32_t>& diagonal_bucket =
                ws.buckets[static_cast<std::size_t>(diagonal_key) & 3];
            // Blocked cells hold key -1 and settled cells their final key, so the
            // comparison alone rejects both.
            for (const std::int32_t offset : orthogonal) {
                const std::int32_t j = index + offset;
                if (edge_key < steps_key(steps[j].edges, steps[j].diagonals)) {
                    steps[j] = by_edge;
                    edge_bucket.push_back(j);
                    ++pending;
                }
            }
            for (const std::int32_t offset : diagonal) {
                const std::int32_t j = index + offset;
                if (diagonal_key < steps_key(steps[j].edges, steps[j].diagonals)) {
                    steps[j] = by_diagonal;
                    diagonal_bucket.push_back(j);
                    ++pending;
                }
            }
        }
        pending -= bucket.size();
        bucket.clear();
    }
    max_edges_out = max_edges;
    max_diagonals_out = max_diagonals;
    return steps;
}

StoredField dijkstra(const PaddedGrid& padded, double resolution, FieldArena& arena,
                     const GridCell& source) {
    std::int32_t max_edges = 0;
    std::int32_t max_diagonals = 0;
    const Steps* const steps = run_steps(padded, source, max_edges, max_diagonals);

    StoredField field;
    field.resolution = resolution;
    field.cells = static_cast<std::size_t>(padded.rows) * padded.cols;
    if (max_edges <= 0xFF && max_diagonals < 0xFF) {
        field.format = StoredField::Format::kPairs8;
    } else if (max_edges <= 0xFFFF && max_diagonals < 0xFFFF) {
        field.format = StoredField::Format::kPairs16;
    }
    FieldArena::Piece piece = arena.allocate(field.bytes());
    field.block = std::move(piece.block);
    field.codes = piece.data;
    switch (field.format) {
        case StoredField::Format::kPairs8:
            encode_field(
                steps, padded, StoredField::kNone8,
                [](const Steps& s) {
                    return static_cast<std::uint16_t>((s.edges << 8) | s.diagonals);
                },
                reinterpret_cast<std::uint16_t*>(piece.data));
            break;
        case StoredField::Format::kPairs16:
            encode_field(
                steps, padded, StoredField::kNone16,
                [](const Steps& s) {
                    return (static_cast<std::uint32_t>(s.edges) << 16) |
                           static_cast<std::uint32_t>(s.diagonals);
                },
                reinterpret_cast<std::uint32_t*>(piece.data));
            break;
        case StoredField::Format::kMetres:
            encode_field(
                steps, padded, kInfinity,
                [resolution](const Steps& s) {
                    return steps_metres(resolution, s.edges, s.diagonals);
                },
                reinterpret_cast<double*>(piece.data));
            break;
    }
    return field;
}

std::optional<double> distance_in_field(const OccupancyGrid& grid,
                                        const StoredField& field,
                                        const GridLocation& from,
                                        const GridLocation& to) {
    // docs/model.md §6: two points in the same cell cost their straight line.
    if (from.cell == to.cell) return (from.xy - to.xy).norm();
    if (!grid.contains(to.free_cell)) {
        throw std::invalid_argument("DrivableDistance: target cell " +
                                    cell_text(to.free_cell) + " is outside the grid");
    }
    const double d = field.at(static_cast<std::size_t>(grid.index(to.free_cell)));
    if (d == kInfinity) return std::nullopt;
    return from.snap + d + to.snap;
}

// The cells of the shortest path from the field's source to `target`, source
// first, walked back from `target` (docs/paths.md, "The driven path"). `counts(row,
// col, out)` gives a cell's step counts (false: outside the grid, blocked or
// unreachable). At each cell the previous one is the first neighbour, edge moves W,
// E, S, N then diagonal moves SW, SE, NW, NE, whose counts plus the move's step are
// the cell's: the shortest step counts are unique (sqrt(2) is irrational), so the
// Dijkstra predecessor is always such a neighbour and the walk never fails.
template <typename Counts>
std::vector<std::pair<GridCell, Steps>> walk_back(const GridCell& target,
                                                  Counts&& counts) {
    static constexpr int kMoves[8][2] = {{0, -1},  {0, 1},  {-1, 0}, {1, 0},
                                         {-1, -1}, {-1, 1}, {1, -1}, {1, 1}};
    std::vector<std::pair<GridCell, Steps>> cells;
    GridCell at = target;
    Steps s{};
    if (!counts(at.row, at.col, s)) return cells;
    cells.push_back({at, s});
    while (s.edges != 0 || s.diagonals != 0) {
        bool moved = false;
        for (int m = 0; m < 8 && !moved; ++m) {
            const bool diagonal = m >= 4;
            const Steps want{s.edges - (diagonal ? 0 : 1),
                             s.diagonals - (diagonal ? 1 : 0)};
            if (want.edges < 0 || want.diagonals < 0) continue;
            const GridCell next{at.row + kMoves[m][0], at.col + kMoves[m][1]};
            Steps got{};
            if (!counts(next.row, next.col, got)) continue;
            if (got.edges == want.edges && got.diagonals == want.diagonals) {
                at = next;
                s = got;
                moved = true;
            }
        }
        if (!moved) {
            throw std::logic_error("DrivableDistance::path: no predecessor of cell " +
                                   cell_text(at));
        }
        cells.push_back({at, s});
    }
    std::reverse(cells.begin(), cells.end());
    return cells;
}

}  // namespace

struct DrivableDistance::Cache {
    struct Entry {
        std::shared_ptr<const StoredField> field;
        // field() as one double per cell, made on the first call and kept with the
        // entry, so a reference to it lives as long as the entry.
        std::shared_ptr<const std::vector<double>> doubles;
        std::size_t bytes = 0;  // both, as counted against the budget
    };

    PaddedGrid padded;  // immutable after construction
    FieldArena arena;
    std::mutex mutex;  // guards the members below
    std::unordered_map<int, Entry> fields;
    std::deque<int> order;  // insertion order, oldest first
    std::size_t bytes = 0;

    // The field from a free cell, cached. Throws std::invalid_argument when `source`
    // is occupied or outside the grid.
    std::shared_ptr<const StoredField> get(const OccupancyGrid& grid, std::size_t budget,
                                           const GridCell& source) {
        if (grid.is_occupied(source)) {
            throw std::invalid_argument("DrivableDistance::field: source cell " +
                                        cell_text(source) +
                                        " is occupied or outside the grid");
        }
        const int key = grid.index(source);
        {
            std::lock_guard lock(mutex);
            const auto it = fields.find(key);
            if (it != fields.end()) return it->second.field;
        }
        // Computed outside the lock; a concurrent caller may compute the same field,
        // and both get identical values.
        auto computed = std::make_shared<const StoredField>(
            dijkstra(padded, grid.resolution(), arena, source));
        const std::size_t size = computed->bytes();
        std::lock_guard lock(mutex);
        const auto it = fields.find(key);
        if (it != fields.end()) return it->second.field;
        if (size > budget) return computed;
        while (!order.empty() && bytes + size > budget) {
            const auto oldest = fields.find(order.front());
            bytes -= oldest->second.bytes;
            fields.erase(oldest);
            order.pop_front();
        }
        fields.emplace(key, Entry{computed, nullptr, size});
        order.push_back(key);
        bytes += size;
        return computed;
    }

    // The same field as one double per cell, kept with the cache entry.
    std::shared_ptr<const std::vector<double>> doubles(const OccupancyGrid& grid,
                                                       std::size_t budget,
                                                       const GridCell& source) {
        const std::shared_ptr<const StoredField> stored = get(grid, budget, source);
        const int key = grid.index(source);
        {
            std::lock_guard lock(mutex);
            const auto it = fields.find(key);
            if (it != fields.end() && it->second.field == stored && it->second.doubles)
                return it->second.doubles;
        }
        auto out = std::make_shared<std::vector<double>>(stored->cells);
        for (std::size_t i = 0; i < out->size(); ++i) (*out)[i] = stored->at(i);
        std::lock_guard lock(mutex);
        const auto it = fields.find(key);
        if (it == fields.end() || it->second.field != stored) return out;  // not kept
        if (!it->second.doubles) {
            const std::size_t size = out->size() * sizeof(double);
            it->second.doubles = std::move(out);
            it->second.bytes += size;
            bytes += size;
        }
        return it->second.doubles;
    }
};

DrivableDistance::DrivableDistance(OccupancyGrid grid, DrivableDistanceOptions options)
    : grid_(std::move(grid)), options_(options), cache_(std::make_unique<Cache>()) {
    if (!(options_.snap_radius >= 0.0)) {
        throw std::invalid_argument("DrivableDistance: snap_radius must be non-negative");
    }
    cache_->padded = padded_grid(grid_);
}

DrivableDistance::~DrivableDistance() = default;
DrivableDistance::DrivableDistance(DrivableDistance&&) noexcept = default;
DrivableDistance& DrivableDistance::operator=(DrivableDistance&&) noexcept = default;

std::optional<GridLocation> DrivableDistance::locate(const Eigen::Vector2d& xy) const {
    if (!xy.allFinite()) return std::nullopt;
    const GridCell cell = grid_.nearest_cell(xy);
    if (grid_.is_free(cell)) return GridLocation{xy, cell, cell, 0.0};

    // docs/model.md §6: square rings of growing Chebyshev radius. A ring-k cell is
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
    return cache_->doubles(grid_, options_.cache_bytes, source);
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
    return distance_in_field(
        grid_, *cache_->get(grid_, options_.cache_bytes, from.free_cell), from, to);
}

std::optional<DrivenPath> DrivableDistance::path(const Eigen::Vector2d& from,
                                                 const Eigen::Vector2d& to) const {
    const std::optional<GridLocation> a = locate(from);
    if (!a) return std::nullopt;
    const std::optional<GridLocation> b = locate(to);
    if (!b) return std::nullopt;
    return path(*a, *b);
}

std::optional<DrivenPath> DrivableDistance::path(const GridLocation& from,
                                                 const GridLocation& to) const {
    DrivenPath out;
    if (from.cell == to.cell) {
        out.points = {from.xy, to.xy};
        out.length = (from.xy - to.xy).norm();
        out.charged = {0.0, out.length};
        return out;
    }
    const std::shared_ptr<const StoredField> field =
        cache_->get(grid_, options_.cache_bytes, from.free_cell);
    const std::optional<double> length = distance_in_field(grid_, *field, from, to);
    if (!length) return std::nullopt;

    const int rows = grid_.rows();
    const int cols = grid_.cols();
    std::vector<std::pair<GridCell, Steps>> cells;
    if (field->format != StoredField::Format::kMetres) {
        cells = walk_back(to.free_cell, [&](int row, int col, Steps& s) {
            if (row < 0 || row >= rows || col < 0 || col >= cols) return false;
            return field->steps_at(static_cast<std::size_t>(row) * cols + col, s);
        });
    } else {
        // Fields this long keep no step counts: run the counts again (not cached).
        std::int32_t max_edges = 0;
        std::int32_t max_diagonals = 0;
        const Steps* steps =
            run_steps(cache_->padded, from.free_cell, max_edges, max_diagonals);
        const int width = cache_->padded.width;
        cells = walk_back(to.free_cell, [&](int row, int col, Steps& s) {
            if (row < 0 || row >= rows || col < 0 || col >= cols) return false;
            const Steps v = steps[static_cast<std::size_t>(row + 1) * width + col + 1];
            if (v.edges < 0 || v.edges >= kUnreached) return false;
            s = v;
            return true;
        });
    }

    const double resolution = grid_.resolution();
    out.points.reserve(cells.size() + 2);
    out.charged.reserve(cells.size() + 2);
    out.points.push_back(from.xy);
    out.charged.push_back(0.0);
    for (const auto& [cell, s] : cells) {
        out.points.push_back(grid_.cell_centre(cell));
        out.charged.push_back(from.snap + steps_metres(resolution, s.edges, s.diagonals));
    }
    out.points.push_back(to.xy);
    out.charged.push_back(*length);
    out.length = *length;
    for (const GridLocation* p : {&from, &to}) {
        if (!p->snapped())
            out.unpaid_offsets += (p->xy - grid_.cell_centre(p->cell)).norm();
    }
    return out;
}

std::vector<std::optional<double>> DrivableDistance::distances_from(
    const Eigen::Vector2d& from, std::span<const Eigen::Vector2d> to) const {
    std::vector<std::optional<double>> out(to.size());
    const std::optional<GridLocation> a = locate(from);
    if (!a) return out;
    const std::shared_ptr<const StoredField> f =
        cache_->get(grid_, options_.cache_bytes, a->free_cell);
    for (std::size_t i = 0; i < to.size(); ++i) {
        const std::optional<GridLocation> b = locate(to[i]);
        if (b) out[i] = distance_in_field(grid_, *f, *a, *b);
    }
    return out;
}

std::vector<std::optional<double>> DrivableDistance::distances_from(
    const GridLocation& from, std::span<const GridLocation> to) const {
    std::vector<std::optional<double>> out(to.size());
    const std::shared_ptr<const StoredField> f =
        cache_->get(grid_, options_.cache_bytes, from.free_cell);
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

void require_free_start(const DrivableDistance& distance, const Eigen::Vector2d& start,
                        const std::string& argument) {
    const OccupancyGrid& grid = distance.grid();
    if (grid.contains(grid.nearest_cell(start)) && distance.locate(start)) return;
    char text[160];
    std::snprintf(text, sizeof text,
                  "(%g, %g) is outside every free cell of the occupancy grid", start.x(),
                  start.y());
    throw InputError(argument, text);
}

}  // namespace deltaseek
