#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/footprint.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// Paper-mode defaults (docs/model.md §6).
struct OccupancyGridOptions {
    double resolution = 0.06;  // cell pitch, metres
    double margin = 1.5;       // grown around the elements' floor extents, metres
    double inflation = kDefaultInflation;  // robot circumscribed radius, metres
};

// A cell by row (world y) and column (world x). May lie outside a grid.
struct GridCell {
    int row = 0;
    int col = 0;
    friend bool operator==(const GridCell&, const GridCell&) = default;
};

// A 2-D occupancy grid over the floor (docs/model.md §6). Cell (row, col) has its
// centre at origin + (col, row) * resolution, world frame, metres. A cell is
// occupied when its centre lies inside the inflated footprint of any element that
// blocks driving (footprint.h). Immutable once built; every member is const and
// thread-safe.
class OccupancyGrid {
  public:
    // Spans lo = min over all elements of (centre_xy - |R_xy| * half_xy) - margin to
    // hi (likewise with +), with ceil((hi - lo) / resolution) + 1 cells per axis; the
    // origin is lo. Throws std::invalid_argument for a scene without elements or a
    // non-positive resolution.
    explicit OccupancyGrid(const Scene& nominal,
                           const OccupancyGridOptions& options = {});

    // A grid given cell by cell, row-major (index = row * cols + col), nonzero =
    // occupied; inflation() reads 0. Throws std::invalid_argument when
    // occupied.size() != rows * cols or a size is not positive.
    static OccupancyGrid from_cells(const Eigen::Vector2d& origin, double resolution,
                                    int rows, int cols,
                                    std::vector<std::uint8_t> occupied);

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    int cell_count() const { return rows_ * cols_; }
    double resolution() const { return resolution_; }
    double inflation() const { return inflation_; }
    const Eigen::Vector2d& origin() const { return origin_; }  // centre of cell (0, 0)

    // Centre of a cell, world xy; defined for cells outside the grid too.
    Eigen::Vector2d cell_centre(const GridCell& cell) const;

    // The cell whose centre is nearest to xy (each axis rounded half away from zero,
    // not floored). May lie outside the grid. xy must be finite.
    GridCell nearest_cell(const Eigen::Vector2d& xy) const;

    bool contains(const GridCell& cell) const;

    // Row-major index of a cell inside the grid.
    int index(const GridCell& cell) const { return cell.row * cols_ + cell.col; }
    GridCell cell_at(int index) const { return {index / cols_, index % cols_}; }

    // Cells outside the grid count as occupied.
    bool is_occupied(const GridCell& cell) const;
    bool is_free(const GridCell& cell) const { return !is_occupied(cell); }

    int occupied_count() const;

  private:
    OccupancyGrid() = default;

    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    double resolution_ = 0.06;
    double inflation_ = 0.0;
    int rows_ = 0;
    int cols_ = 0;
    std::vector<std::uint8_t> occupied_;  // row-major, 1 = occupied
};

}  // namespace deltaseek
