#include "measure/point_index.h"

#include <nanoflann.hpp>

namespace kneewear {

// nanoflann's dataset adaptor over the points.
struct PointIndex::Impl {
    struct Cloud {
        std::vector<SimTK::Vec3> points;
        size_t kdtree_get_point_count() const { return points.size(); }
        double kdtree_get_pt(size_t i, size_t d) const { return points[i][static_cast<int>(d)]; }
        template <class Box>
        bool kdtree_get_bbox(Box&) const {
            return false;
        }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, size_t>;

    explicit Impl(std::vector<SimTK::Vec3> p) : cloud{std::move(p)}, tree(3, cloud, {10}) { tree.buildIndex(); }
    Cloud cloud;
    Tree tree;
};

PointIndex::PointIndex(std::vector<SimTK::Vec3> points) : m_impl(std::make_unique<Impl>(std::move(points))) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;

std::pair<int, double> PointIndex::findNearest(const SimTK::Vec3& query) const {
    size_t index = 0;
    double distanceSquared = 0;
    const double q[3] = {query[0], query[1], query[2]};
    if (m_impl->tree.knnSearch(q, 1, &index, &distanceSquared) == 0) return {-1, SimTK::Infinity};
    return {static_cast<int>(index), distanceSquared};
}

std::vector<int> PointIndex::findWithin(const SimTK::Vec3& query, double radius) const {
    std::vector<std::pair<size_t, double>> found;
    const double q[3] = {query[0], query[1], query[2]};
    nanoflann::SearchParams params;
    params.sorted = false;
    m_impl->tree.radiusSearch(q, radius * radius, found, params);  // L2_Simple: squared radius
    std::vector<int> out;
    out.reserve(found.size());
    for (const auto& f : found) out.push_back(static_cast<int>(f.first));
    return out;
}

const std::vector<SimTK::Vec3>& PointIndex::getPoints() const { return m_impl->cloud.points; }

}  // namespace kneewear
