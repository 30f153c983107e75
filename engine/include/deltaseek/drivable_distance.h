#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/occupancy_grid.h"

namespace deltaseek {

struct DrivableDistanceOptions {
    double snap_radius = 1.0;  // metres; docs/model.md §6
    // Distance fields kept, in bytes; the oldest go first. A field is stored as step
    // counts, 2 bytes a grid cell when no path in it has more than 255 edge or 254
    // diagonal steps (Hall B), else 4 (up to 65535), else 8; one that field() has
    // been called for adds 8 a cell.
    std::size_t cache_bytes = std::size_t{256} << 20;
};

// Where a query point enters the grid.
struct GridLocation {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // the query point, world frame
    GridCell cell;       // nearest cell centre; may be occupied or outside the grid
    GridCell free_cell;  // where driving starts: `cell` when free, else the snap target
    double snap = 0.0;   // |xy - centre(free_cell)| when snapped, else 0; metres
    bool snapped() const { return !(cell == free_cell); }
};

// The shortest drivable path between two points (docs/paths.md, "The driven path").
//
// points: the raw `from`, the centres of the cells from free_cell(from) to
// free_cell(to) along the path (8-neighbours, each free), the raw `to`; when both
// points have the same nearest cell, just [from, to].
//
// length is the drivable distance DrivableDistance::distance charges, exactly. It
// is NOT the sum of the segment lengths: a snap leg (raw point to the centre of the
// cell it snapped to) is charged its snap length, but the leg from a raw point that
// did not snap to the centre of its own cell is charged nothing. So
//   |sum of segment lengths - length| <= offset(from) + offset(to),
// offset(p) = |p - centre(cell(p))| for a point that did not snap, 0 for one that
// did (unpaid_offsets() below). Same cell: both are |from - to|.
//
// charged[i] is the charged length from points[0] to points[i]: 0 at the start,
// snap(from) at the first centre, snap(from) + D(first centre, centre i) (from the
// integer step counts, as distance() computes D) at each centre, and `length` at the
// last point; non-decreasing.
struct DrivenPath {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> charged;  // one per point
    double length = 0.0;
    // The in-cell offsets of the raw endpoints that `length` does not pay.
    double unpaid_offsets = 0.0;
    // Sum of |points[i + 1] - points[i]|.
    double geometric_length() const;
};

// A point on a driven path at a given charged arclength.
struct PathSample {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    double arclength = 0.0;  // charged metres from the path's start
    double yaw = 0.0;        // heading of travel, radians, atan2(dy, dx)
};

// Samples a driven path at charged arclengths 0, step, 2 * step, ... (k * step, not a
// running sum) below `length`, and at `length` itself (so a path gives at least one
// sample, and the last one's arclength == length exactly).
//
// Position: within a segment charged c > 0 the point moves linearly with the charged
// arclength (a cell-to-cell move is charged exactly its grid step, so there it is
// the geometric arclength); segments charged 0 (the in-cell offset legs, and moves
// between points that coincide) are passed in no arclength. The sample at 0 is
// points.front(), the one at `length` points.back().
// Yaw: the direction of the segment charged > 0 the sample lies on (at a boundary,
// the one ahead, except at the end: the last one); a sample's segment of zero
// geometric length takes the nearest non-degenerate segment ahead, then behind.
// A path with no segment of positive length (from == to) gives yaw 0.
// Throws std::invalid_argument when step is not finite and > 0, or the path is
// malformed (no points, or charged.size() != points.size()).
std::vector<PathSample> sample_path(const DrivenPath& path, double step);

// Drivable distance over an occupancy grid (docs/model.md §6), metres.
//
// distance(a, b), for a and b located as below:
//  - a or b cannot be located, or no 8-connected path joins their free cells:
//    std::nullopt;
//  - a and b have the same nearest cell: the straight line |a - b|;
//  - otherwise snap(a) + D(free_cell(a), free_cell(b)) + snap(b), where D is the
//    shortest 8-connected path over free cells with steps of resolution (edge) and
//    resolution * sqrt(2) (diagonal; corners may be cut). With no snapping this is
//    the grid distance between the two nearest cell centres: the offsets of a and b
//    from their cell centres (up to resolution / 2 per axis) are not paid.
//
// Locating a point: its nearest cell when that is free (no snap). Otherwise the
// square rings of Chebyshev radius 1, 2, ... cells around it are searched; a free
// cell whose centre is within snap_radius (Euclidean, from the query point) is a
// candidate; the first ring with a candidate gives the one nearest the query point,
// ties to the lowest row, then column. No candidate: the point cannot be located.
//
// D is computed as resolution * (edges + diagonals * sqrt(2)) from integer step
// counts, so it does not depend on summation order and D(p, q) == D(q, p) exactly.
// Distance fields (one Dijkstra run from a free cell to all cells) are cached per
// source cell. Every member is const and thread-safe (a mutex guards the cache).
class DrivableDistance {
  public:
    explicit DrivableDistance(OccupancyGrid grid, DrivableDistanceOptions options = {});
    ~DrivableDistance();
    DrivableDistance(DrivableDistance&&) noexcept;
    DrivableDistance& operator=(DrivableDistance&&) noexcept;

    const OccupancyGrid& grid() const { return grid_; }
    const DrivableDistanceOptions& options() const { return options_; }

    // std::nullopt when xy is not finite or no free cell lies within snap_radius.
    std::optional<GridLocation> locate(const Eigen::Vector2d& xy) const;

    std::optional<double> distance(const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to) const;
    std::optional<double> distance(const GridLocation& from,
                                   const GridLocation& to) const;

    // The shortest drivable path from `from` to `to` (DrivenPath above), with
    // length == distance(from, to) exactly; std::nullopt exactly when distance()
    // gives std::nullopt. The cell path is walked back from free_cell(to) through the
    // distance field of free_cell(from) (the field distance() reads): at each cell
    // the next one is the first neighbour, in the order W, E, S, N (column - 1,
    // column + 1, row - 1, row + 1: edge moves), then SW, SE, NW, NE (diagonal
    // moves), whose step counts plus the move's step equal the cell's counts. So
    // the path is deterministic, and path(a, b) is not in general path(b, a)
    // reversed (the fields differ; the lengths do not).
    std::optional<DrivenPath> path(const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to) const;
    std::optional<DrivenPath> path(const GridLocation& from,
                                   const GridLocation& to) const;

    // Distances from one point to many, with one distance field; element i is
    // distance(from, to[i]). All std::nullopt when `from` cannot be located.
    std::vector<std::optional<double>> distances_from(
        const Eigen::Vector2d& from, std::span<const Eigen::Vector2d> to) const;
    std::vector<std::optional<double>> distances_from(
        const GridLocation& from, std::span<const GridLocation> to) const;

    // Grid distance D from a free cell to every cell, row-major; +infinity for
    // occupied and unreachable cells. Cached (the doubles are made from the compact
    // field on the first call and kept with it); throws std::invalid_argument when
    // `source` is occupied or outside the grid. distance() and distances_from() read
    // the compact field and do not need this.
    std::shared_ptr<const std::vector<double>> field(const GridCell& source) const;

    std::size_t cached_fields() const;
    void clear_cache() const;

  private:
    struct Cache;

    OccupancyGrid grid_;
    DrivableDistanceOptions options_;
    std::unique_ptr<Cache> cache_;
};

// The rule for a start point a user gives (study --start, compare --start): it must
// lie in a free cell of `distance`'s occupancy grid, or within reach of one as
// locate() finds it. Throws InputError(argument, "(X, Y) is outside every free cell
// of the occupancy grid") otherwise: a point far outside the scene is never snapped
// to the nearest candidate without a word.
void require_free_start(const DrivableDistance& distance, const Eigen::Vector2d& start,
                        const std::string& argument = "--start");

}  // namespace deltaseek
