#pragma once

#include <limits>
#include <vector>

#include "deltaseek/occupancy_grid.h"

namespace deltaseek::test_support {

// An independent grid distance field for the path tests: relaxation to a fixed point
// (Bellman-Ford style) over plain double sums, 8-connected, edge steps of
// resolution and diagonal ones of resolution * sqrt(2). No Dijkstra, no cache, no
// step counts: nothing shared with the code under test. +infinity where unreachable.
inline std::vector<double> relaxed_field(const OccupancyGrid& grid,
                                         const GridCell& source) {
    constexpr double kSqrt2 = 1.41421356237309504880;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(grid.cell_count(), inf);
    d[grid.index(source)] = 0.0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int i = 0; i < grid.cell_count(); ++i) {
            const GridCell c = grid.cell_at(i);
            if (grid.is_occupied(c)) continue;
            for (int dr = -1; dr <= 1; ++dr) {
                for (int dc = -1; dc <= 1; ++dc) {
                    const GridCell n{c.row + dr, c.col + dc};
                    if ((dr == 0 && dc == 0) || grid.is_occupied(n)) continue;
                    const double step =
                        grid.resolution() * (dr != 0 && dc != 0 ? kSqrt2 : 1.0);
                    if (d[grid.index(n)] + step < d[i] - 1e-12) {
                        d[i] = d[grid.index(n)] + step;
                        changed = true;
                    }
                }
            }
        }
    }
    return d;
}

}  // namespace deltaseek::test_support
