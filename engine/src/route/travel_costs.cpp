#include "deltaseek/travel_costs.h"

#include <exception>
#include <mutex>
#include <optional>

#include "deltaseek/error.h"

namespace deltaseek {

const char* to_string(TravelModel model) {
    return model == TravelModel::kGrid ? "grid" : "euclidean";
}

TravelModel travel_model_from_string(const std::string& name) {
    if (name == "grid") return TravelModel::kGrid;
    if (name == "euclidean") return TravelModel::kEuclidean;
    throw ArgumentError("distance", "unknown '" + name + "' (known: grid, euclidean)");
}

struct TravelCosts::Impl {
    TravelModel model = TravelModel::kGrid;
    std::vector<Eigen::Vector2d> sites;
    const DrivableDistance* distance = nullptr;        // kGrid
    std::vector<std::optional<GridLocation>> located;  // kGrid: per site
    std::vector<GridLocation> located_sites;           // the sites that located
    std::vector<int> located_index;                    // their site indices

    mutable std::mutex mutex;
    mutable std::vector<std::shared_ptr<const std::vector<double>>> rows;

    std::vector<double> costs_from(const std::optional<GridLocation>& from,
                                   const Eigen::Vector2d& xy) const {
        std::vector<double> row(sites.size(), kUnreachable);
        if (model == TravelModel::kEuclidean) {
            for (std::size_t i = 0; i < sites.size(); ++i)
                row[i] = (sites[i] - xy).norm();
            return row;
        }
        if (!from) return row;
        const std::vector<std::optional<double>> d =
            distance->distances_from(*from, located_sites);
        for (std::size_t k = 0; k < d.size(); ++k)
            if (d[k]) row[located_index[k]] = *d[k];
        return row;
    }
};

TravelCosts::TravelCosts(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
    impl_->rows.resize(impl_->sites.size());
}
TravelCosts::~TravelCosts() = default;
TravelCosts::TravelCosts(TravelCosts&&) noexcept = default;
TravelCosts& TravelCosts::operator=(TravelCosts&&) noexcept = default;

TravelCosts TravelCosts::grid(std::vector<Eigen::Vector2d> sites,
                              const DrivableDistance& distance) {
    auto impl = std::make_unique<Impl>();
    impl->model = TravelModel::kGrid;
    impl->distance = &distance;
    for (std::size_t i = 0; i < sites.size(); ++i) {
        impl->located.push_back(distance.locate(sites[i]));
        if (impl->located.back()) {
            impl->located_sites.push_back(*impl->located.back());
            impl->located_index.push_back(static_cast<int>(i));
        }
    }
    impl->sites = std::move(sites);
    return TravelCosts(std::move(impl));
}

TravelCosts TravelCosts::euclidean(std::vector<Eigen::Vector2d> sites) {
    auto impl = std::make_unique<Impl>();
    impl->model = TravelModel::kEuclidean;
    impl->sites = std::move(sites);
    return TravelCosts(std::move(impl));
}

TravelModel TravelCosts::model() const { return impl_->model; }
const std::vector<Eigen::Vector2d>& TravelCosts::sites() const { return impl_->sites; }
int TravelCosts::size() const { return static_cast<int>(impl_->sites.size()); }

std::shared_ptr<const std::vector<double>> TravelCosts::from_site(
    std::int64_t from) const {
    check_index("from", from, size());
    {
        const std::lock_guard lock(impl_->mutex);
        if (impl_->rows[from]) return impl_->rows[from];
    }
    const std::optional<GridLocation> none;
    auto row = std::make_shared<const std::vector<double>>(impl_->costs_from(
        impl_->model == TravelModel::kGrid ? impl_->located[from] : none,
        impl_->sites[from]));
    const std::lock_guard lock(impl_->mutex);
    if (!impl_->rows[from]) impl_->rows[from] = std::move(row);
    return impl_->rows[from];
}

std::vector<double> TravelCosts::from_point(const Eigen::Vector2d& from) const {
    if (impl_->model == TravelModel::kEuclidean)
        return impl_->costs_from(std::nullopt, from);
    return impl_->costs_from(impl_->distance->locate(from), from);
}

void TravelCosts::precompute(int threads) const {
    const int n = size();
    std::vector<std::exception_ptr> failed(n);  // no exception leaves the region
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int i = 0; i < n; ++i) {
        try {
            from_site(i);
        } catch (...) {
            failed[i] = std::current_exception();
        }
    }
    for (const std::exception_ptr& f : failed)
        if (f) std::rethrow_exception(f);
}

}  // namespace deltaseek
