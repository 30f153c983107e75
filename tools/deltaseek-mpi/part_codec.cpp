#include "part_codec.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace deltaseek::cli {
namespace {

class Reader {
  public:
    explicit Reader(std::span<const std::int64_t> data) : data_(data) {}

    std::int64_t next() {
        if (at_ >= data_.size())
            throw std::invalid_argument("sweep part array too short");
        return data_[at_++];
    }
    // A count of items still to come, each at least `width` values long.
    std::size_t count(std::size_t width) {
        const std::int64_t n = next();
        if (n < 0 || static_cast<std::uint64_t>(n) > (data_.size() - at_) / width) {
            throw std::invalid_argument("sweep part array: count " + std::to_string(n) +
                                        " out of range");
        }
        return static_cast<std::size_t>(n);
    }
    int small() {
        const std::int64_t v = next();
        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
            throw std::invalid_argument("sweep part array: sample count out of range");
        return static_cast<int>(v);
    }
    bool done() const { return at_ == data_.size(); }

  private:
    std::span<const std::int64_t> data_;
    std::size_t at_ = 0;
};

}  // namespace

std::vector<std::int64_t> encode_parts(const std::vector<SweepPart>& parts) {
    std::vector<std::int64_t> data{static_cast<std::int64_t>(parts.size())};
    for (const SweepPart& part : parts) {
        data.insert(data.end(), {static_cast<std::int64_t>(part.sensor), part.first_base,
                                 part.end_base, part.poses, part.stats.candidate_samples,
                                 part.stats.surviving_samples, part.stats.rays,
                                 part.stats.rejected_targets,
                                 static_cast<std::int64_t>(part.admissible.size())});
        if (part.best.size() != part.admissible.size())
            throw std::invalid_argument("sweep part: best and admissible sizes differ");
        data.insert(data.end(), part.admissible.begin(), part.admissible.end());
        for (const BestVisibility& best : part.best) data.push_back(best.visible);
        for (const BestVisibility& best : part.best) data.push_back(best.total);
    }
    return data;
}

std::vector<SweepPart> decode_parts(std::span<const std::int64_t> data) {
    Reader in(data);
    std::vector<SweepPart> parts(in.count(9));
    for (SweepPart& part : parts) {
        const std::int64_t sensor = in.next();
        if (sensor != static_cast<std::int64_t>(Sensor::kChassis) &&
            sensor != static_cast<std::int64_t>(Sensor::kWrist))
            throw std::invalid_argument("sweep part array: unknown sensor");
        part.sensor = static_cast<Sensor>(sensor);
        part.first_base = in.next();
        part.end_base = in.next();
        part.poses = in.next();
        part.stats.candidate_samples = in.next();
        part.stats.surviving_samples = in.next();
        part.stats.rays = in.next();
        part.stats.rejected_targets = in.next();
        const std::size_t changes = in.count(3);
        part.admissible.resize(changes);
        part.best.resize(changes);
        for (std::int64_t& admissible : part.admissible) admissible = in.next();
        for (BestVisibility& best : part.best) best.visible = in.small();
        for (BestVisibility& best : part.best) best.total = in.small();
    }
    if (!in.done()) throw std::invalid_argument("sweep part array too long");
    return parts;
}

}  // namespace deltaseek::cli
