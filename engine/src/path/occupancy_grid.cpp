#include "deltaseek/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "deltaseek/error.h"
#include "deltaseek/footprint.h"

namespace deltaseek {
namespace {

// The grid keeps a byte a cell, and every thread running Dijkstra keeps ~9 bytes a
// cell of scratch, a stored field 4 to 8: at 5e7 cells that is 50 MB, 450 MB a
// thread (under 11 GB with 24 threads). Hall B at 0.06 m has 4e4 cells, a storey
// 300 m x 300 m 2.5e7.
constexpr double kMaxCells = 5e7;

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

// Axis-aligned half extents of the element's inflated yaw rectangle, the shape
// is_in_inflated_footprint tests; it bounds the cells worth testing.
Eigen::Vector2d inflated_footprint_half_extents(const Element& element,
                                                double inflation) {
    const double yaw = element.pose.rpy.z();
    const Eigen::Vector2d half = 0.5 * element.box_size().head<2>().array() + inflation;
    const double c = std::abs(std::cos(yaw));
    const double s = std::abs(std::sin(yaw));
    return {c * half.x() + s * half.y(), s * half.x() + c * half.y()};
}

}  // namespace

OccupancyGrid::OccupancyGrid(const Scene& nominal, const OccupancyGridOptions& options)
    : resolution_(options.resolution), inflation_(options.inflation) {
    if (nominal.elements.empty()) {
        // A manifest may list no elements; there is then nothing to drive around.
        throw InputError(nominal.path.empty() ? std::string("scene") : nominal.path,
                         "the scene has no elements to build an occupancy grid from");
    }
    if (!(options.resolution > 0.0) || !(options.margin >= 0.0) ||
        !(options.inflation >= 0.0)) {
        throw std::invalid_argument(
            "OccupancyGrid: resolution must be positive, margin and inflation "
            "non-negative");
    }
    // docs/model.md §6: extents over all elements (blocking or not).
    Eigen::Vector2d lo =
        Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const Element& element : nominal.elements) {
        const Eigen::Vector2d centre = element.pose.xyz.head<2>();
        const Eigen::Vector2d half = floor_half_extents_aabb(element);
        lo = lo.cwiseMin(centre - half);
        hi = hi.cwiseMax(centre + half);
    }
    lo.array() -= options.margin;
    hi.array() += options.margin;
    origin_ = lo;
    const double cols = std::ceil((hi.x() - lo.x()) / resolution_) + 1.0;
    const double rows = std::ceil((hi.y() - lo.y()) / resolution_) + 1.0;
    if (!(cols * rows <= kMaxCells)) {
        throw InputError(nominal.path.empty() ? std::string("scene") : nominal.path,
                         "the occupancy grid would have " + short_number(cols * rows) +
                             " cells (limit " + short_number(kMaxCells) +
                             "): the scene spans " + short_number(hi.x() - lo.x()) +
                             " m x " + short_number(hi.y() - lo.y()) + " m at " +
                             short_number(resolution_) + " m a cell");
    }
    cols_ = static_cast<int>(cols);
    rows_ = static_cast<int>(rows);
    occupied_.assign(static_cast<std::size_t>(rows_) * cols_, 0);

    for (const Element& element : nominal.elements) {
        if (!blocks_driving(element)) continue;
        const Eigen::Vector2d centre = element.pose.xyz.head<2>();
        const Eigen::Vector2d reach =
            inflated_footprint_half_extents(element, inflation_);
        // One cell of slack each side; the exact test below decides.
        const GridCell first = nearest_cell(centre - reach);
        const GridCell last = nearest_cell(centre + reach);
        const int row0 = std::max(first.row - 1, 0);
        const int row1 = std::min(last.row + 1, rows_ - 1);
        const int col0 = std::max(first.col - 1, 0);
        const int col1 = std::min(last.col + 1, cols_ - 1);
        for (int row = row0; row <= row1; ++row) {
            for (int col = col0; col <= col1; ++col) {
                std::uint8_t& cell =
                    occupied_[static_cast<std::size_t>(row) * cols_ + col];
                if (cell == 0 && is_in_inflated_footprint(
                                     element, cell_centre({row, col}), inflation_)) {
                    cell = 1;
                }
            }
        }
    }
}

OccupancyGrid OccupancyGrid::from_cells(const Eigen::Vector2d& origin, double resolution,
                                        int rows, int cols,
                                        std::vector<std::uint8_t> occupied) {
    if (rows <= 0 || cols <= 0 || !(resolution > 0.0)) {
        throw std::invalid_argument(
            "OccupancyGrid::from_cells: rows, cols and "
            "resolution must be positive");
    }
    const std::size_t expected = static_cast<std::size_t>(rows) * cols;
    if (occupied.size() != expected) {
        throw std::invalid_argument(
            "OccupancyGrid::from_cells: " + std::to_string(occupied.size()) +
            " cells given, " + std::to_string(rows) + " x " + std::to_string(cols) +
            " = " + std::to_string(expected) + " expected");
    }
    OccupancyGrid grid;
    grid.origin_ = origin;
    grid.resolution_ = resolution;
    grid.inflation_ = 0.0;
    grid.rows_ = rows;
    grid.cols_ = cols;
    grid.occupied_ = std::move(occupied);
    for (std::uint8_t& cell : grid.occupied_) cell = cell != 0 ? 1 : 0;
    return grid;
}

Eigen::Vector2d OccupancyGrid::cell_centre(const GridCell& cell) const {
    return origin_ + resolution_ * Eigen::Vector2d(cell.col, cell.row);
}

GridCell OccupancyGrid::nearest_cell(const Eigen::Vector2d& xy) const {
    // docs/model.md §6: nearest centre (round), not the cell the point falls in.
    // Clamped so a far-away point still gives an int (outside the grid).
    constexpr double kFar = 1e9;
    const Eigen::Vector2d t =
        ((xy - origin_) / resolution_).cwiseMax(-kFar).cwiseMin(kFar);
    return {static_cast<int>(std::lround(t.y())), static_cast<int>(std::lround(t.x()))};
}

bool OccupancyGrid::contains(const GridCell& cell) const {
    return cell.row >= 0 && cell.row < rows_ && cell.col >= 0 && cell.col < cols_;
}

bool OccupancyGrid::is_occupied(const GridCell& cell) const {
    return !contains(cell) || occupied_[static_cast<std::size_t>(index(cell))] != 0;
}

int OccupancyGrid::occupied_count() const {
    return static_cast<int>(std::count(occupied_.begin(), occupied_.end(), 1));
}

}  // namespace deltaseek
