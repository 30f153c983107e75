#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/drivable_distance.h"

namespace deltaseek {

// How a planner measures travel between base positions (reference-pipeline §9:
// `cost_fn`): around the nominal obstacles on the occupancy grid, or in a straight line.
enum class TravelModel { kGrid, kEuclidean };
const char* to_string(TravelModel model);                       // "grid", "euclidean"
TravelModel travel_model_from_string(const std::string& name);  // ArgumentError

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Travel costs between a fixed set of sites (the distinct base positions of a
// viewpoint set) and from any point to them, metres; kUnreachable where no path exists.
// Grid: DrivableDistance::distance (snaps included), each row one distance field, built
// on first use and kept, so every planner and seed over the same sites shares them.
// Euclidean: |a - b|. Immutable but for the row cache; every member is thread-safe.
class TravelCosts {
  public:
    // `distance` must outlive the costs.
    static TravelCosts grid(std::vector<Eigen::Vector2d> sites,
                            const DrivableDistance& distance);
    static TravelCosts euclidean(std::vector<Eigen::Vector2d> sites);

    ~TravelCosts();
    TravelCosts(TravelCosts&&) noexcept;
    TravelCosts& operator=(TravelCosts&&) noexcept;

    TravelModel model() const;
    const std::vector<Eigen::Vector2d>& sites() const;
    int size() const;

    // Costs from site `from` to every site (index order). ArgumentError "from: 5 is
    // out of range [0, 3)" for a bad index.
    std::shared_ptr<const std::vector<double>> from_site(std::int64_t from) const;
    // Costs from any point to every site.
    std::vector<double> from_point(const Eigen::Vector2d& from) const;
    // Builds every row now, with `threads` threads (a comparison over many planners
    // and seeds), instead of on first use.
    void precompute(int threads = 1) const;

  private:
    struct Impl;
    explicit TravelCosts(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace deltaseek
