#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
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

}  // namespace deltaseek
