// Nearest-neighbour search over a fixed set of points (nanoflann's k-d tree,
// Debian's libnanoflann-dev: a header-only, well-kept library that beats a
// hand-written tree for the scan registration's millions of queries).
#pragma once

#include <memory>
#include <vector>

#include "common/simbody.h"

namespace kneewear {

class PointIndex {
public:
    /// Indexes `points` (copied), in any unit.
    explicit PointIndex(std::vector<SimTK::Vec3> points);
    ~PointIndex();
    PointIndex(PointIndex&&) noexcept;

    /// The index of the point nearest `query`, and its squared distance.
    std::pair<int, double> findNearest(const SimTK::Vec3& query) const;
    /// The indices of the points within `radius` of `query`, in no order.
    std::vector<int> findWithin(const SimTK::Vec3& query, double radius) const;
    const std::vector<SimTK::Vec3>& getPoints() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace kneewear
