#include "contact/elastic_foundation_contact.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/fork_join.h"
#include "contact/element_response.h"
#include "contact/rigid_shape.h"
#include "mesh/triangle_bvh.h"

namespace kneewear {


namespace {

// Layer subtrees the threads share out, each a traversal from the rigid
// tree's root: about one per 800 elements (each traversal from the root
// costs; too few leave a thread idle), and at least four per thread so that
// largest-first spreads the contact evenly (docs/decisions.md: a fixed 64).
int calcNumLayerSubtrees(int numElements, int numThreads) {
    return std::max(numElements / 800, 4 * numThreads);
}

// Below this many elements in reach (at the previous evaluation) one thread
// is faster: the hand-off and the second cache outweigh the split work
// (docs/benchmarks.md, the smallest sphere).
constexpr int kMinElementsInReachForThreads = 64;

// Rays per leaf of the layer tree. A gather's cost is mostly the dual
// traversal's pair visits, not the ray tests in the leaves, so leaves hold
// more than a few (docs/decisions.md: leaves of 4).
constexpr int kMaxSegmentsPerLeaf = 12;

// How far (m) A may move relative to B, at any point of a layer subtree's
// ray segments, before the subtree is searched afresh. Within it, each ray
// tests only its candidate triangles: a Newton step within a frame moves
// microns, a frame of the cycle millimetres.
constexpr double kCandidateMargin = 5e-5;

// What a layer subtree's last search afresh leaves for the next evaluations:
// each ray's candidates, every rigid triangle that could meet its segment
// while A moves by at most kCandidateMargin relative to B from X_AB. The
// segments end past the worn surface, so the lists hold for one damage field.
struct SubtreeCandidates {
    SimTK::Transform X_AB;
    std::uint64_t damageRevision = 0;
    std::vector<int> slots;      // rays with candidates, as slots of the layer tree's order
    std::vector<int> begin;      // slots[j]'s triangles are triangles[begin[j] .. begin[j + 1])
    std::vector<int> triangles;
};

// Per state (it may be updated at any stage): it changes the speed of a
// search, never its result. A copy of a state shares the subtrees' lists
// until either state gathers afresh (copy on write): the solver copies
// states at every frame, the lists change at about one evaluation in three.
struct SearchCache {
    std::vector<std::shared_ptr<const SubtreeCandidates>> subtrees;  // null: none gathered yet
    // Each subtree's lists of the gather before: a line search that halves a
    // failed step back towards where it started finds them valid again.
    std::vector<std::shared_ptr<const SubtreeCandidates>> older;
};

// Poses and velocities of A and B in G, and of B in A, at one state.
struct RelativePose {
    SimTK::Transform X_GA, X_GB, X_AB;
    SimTK::SpatialVec V_GA, V_GB;
};

RelativePose makeRelativePose(const SimTK::Transform& X_GA, const SimTK::Transform& X_GB,
                              const SimTK::SpatialVec& V_GA, const SimTK::SpatialVec& V_GB) {
    return {X_GA, X_GB, ~X_GA * X_GB, V_GA, V_GB};
}

// The report in the state's cache, with the motion of A and B it was computed
// at. Simbody's own validity check is not enough: in a copy of a copied
// State (std::vector<State>{s, s}, or a = b after b = s) it reports a lazy
// entry as realized after the q it was computed at has changed (Simbody
// 3.7; tests/contact: CopiesOfAStateShareCandidatesAndSearchConcurrently).
struct CachedReport {
    ContactReport report;
    RelativePose at;
};

// Scratch of one proximity search, sized once. Only entries of elements
// touched by the broad phase are written and reset, so an evaluation costs
// what the contact costs, not what the mesh does. It lives in the force
// element, not the state: states are copied often and need only the cache.
struct SearchScratch {
    struct Ray {
        SimTK::Vec3 origin, dir, invDir;  // in A
        RayHit best;
        bool touched = false;
        std::vector<int> candidates;  // rigid triangles within the margin of the segment
    };
    // What one worker thread writes: its own traversal stack, its own cache of
    // rigid tree boxes re-bounded in B (filled on first use per evaluation)
    // and the elements it found. Rays are shared: each belongs to one layer
    // subtree, so to one worker at a time.
    struct alignas(128) Worker {  // own cache lines: no false sharing between threads
        std::vector<std::pair<int, int>> stack;
        std::vector<int> touched;
        std::vector<Aabb> rigidBoxInB;
        std::vector<std::uint32_t> rigidBoxStamp;
        std::uint32_t stamp = 0;
        std::vector<ElementContact> found;
    };
    std::vector<Ray> rays;        // per slot of the layer tree's order
    std::vector<Worker> workers;
    std::vector<int> subtreeOrder;  // the order the workers take the subtrees in
    std::atomic<int> nextSubtree{0};
    int lastNumInReach = 0;       // elements found by the previous search
    std::vector<std::pair<int, const ElementContact*>> byElement;  // the workers' entries by element

    SearchScratch(int numElements, int numRigidNodes, int numWorkers)
        : rays(numElements), workers(numWorkers) {
        for (Worker& w : workers) {
            w.rigidBoxInB.resize(numRigidNodes);
            w.rigidBoxStamp.assign(numRigidNodes, 0);
        }
    }
};

// The layer tree cut into disjoint subtrees (node indices): the units of work
// the threads share. The largest is split until there are `count`, so work
// spreads evenly however the contact is placed.
std::vector<int> findLayerSubtrees(const AabbTree& tree, int count) {
    const auto& nodes = tree.getNodes();
    if (nodes.empty()) return {};
    auto size = [&](int i) {  // items under node i: pre-order, so the next sibling bounds them
        int n = 0, j = i, end = i + 1;
        for (; j < end; ++j)
            if (nodes[j].count > 0) n += nodes[j].count;
            else end = std::max(end, nodes[j].first + 1);
        return n;
    };
    std::vector<int> roots{0};
    while (static_cast<int>(roots.size()) < count) {
        auto largest = std::max_element(roots.begin(), roots.end(),
                                        [&](int a, int b) { return size(a) < size(b); });
        if (nodes[*largest].count > 0) break;  // every subtree is a leaf
        const int i = *largest;
        *largest = i + 1;
        roots.push_back(nodes[i].first);
    }
    std::sort(roots.begin(), roots.end());
    return roots;
}

}  // namespace

class ElasticFoundationContact::Impl : public SimTK::Force::Custom::Implementation {
public:
    Impl(SimTK::SubsystemIndex forces, const SimTK::MobilizedBody& rigidBody, SurfaceMesh rigid,
         const SimTK::MobilizedBody& layerBody, SurfaceMesh layer,
         ElasticFoundationParameters params, std::optional<RigidShape> shape = std::nullopt)
        : m_forces(forces),
          m_rigidBody(rigidBody),
          m_layerBody(layerBody),
          m_shape(std::move(shape)),
          m_rigid(std::move(rigid)),
          m_layer(std::move(layer)),
          m_params(withDefaultRegions(std::move(params), m_layer)),
          m_bvh(m_rigid),
          m_layerTree(calcValidSegmentBoxes(), 1e-9 * std::max(m_layer.calcExtent(), 1e-3),
                      kMaxSegmentsPerLeaf),
          m_numThreads(m_params.numThreads > 0 ? m_params.numThreads : ForkJoinPool::getNumProcessors()),
          m_layerSubtrees(
              findLayerSubtrees(m_layerTree, calcNumLayerSubtrees(m_layer.getNumElements(), m_numThreads))),
          m_candidateBoxes(calcCandidateBoxes()) {}

    void realizeTopology(SimTK::State& s) const override {
        m_reportIndex =
            s.allocateLazyCacheEntry(m_forces, SimTK::Stage::Velocity,
                                     new SimTK::Value<CachedReport>());
        // The search cache lives in the state, never in the force element:
        // a copy of a state shares its lists only until either gathers.
        m_searchCacheIndex = s.allocateCacheEntry(
            m_forces, SimTK::Stage::Topology, SimTK::Stage::Infinity,
            new SimTK::Value<SearchCache>(SearchCache{{m_layerSubtrees.size(), nullptr}, {m_layerSubtrees.size(), nullptr}}));
    }

    const ContactReport& getReport(const SimTK::State& s) const {
        auto& cached = SimTK::Value<CachedReport>::updDowncast(s.updCacheEntry(m_forces, m_reportIndex)).upd();
        // References on a hit (the common case: every force, energy and
        // report query of one state); the relative pose only on a miss.
        const SimTK::Transform& X_GA = m_rigidBody.getBodyTransform(s);
        const SimTK::Transform& X_GB = m_layerBody.getBodyTransform(s);
        const SimTK::SpatialVec& V_GA = m_rigidBody.getBodyVelocity(s);
        const SimTK::SpatialVec& V_GB = m_layerBody.getBodyVelocity(s);
        const RelativePose& at = cached.at;
        const bool samePoses = X_GA.p() == at.X_GA.p() && X_GA.R().asMat33() == at.X_GA.R().asMat33() &&
                               X_GB.p() == at.X_GB.p() && X_GB.R().asMat33() == at.X_GB.R().asMat33() &&
                               V_GA == at.V_GA && V_GB == at.V_GB;
        if (!s.isCacheValueRealized(m_forces, m_reportIndex) || !samePoses ||
            cached.report.damageRevision != getDamageRevision()) {
            auto& cache = SimTK::Value<SearchCache>::updDowncast(
                              s.updCacheEntry(m_forces, m_searchCacheIndex))
                              .upd();
            cached.at = makeRelativePose(X_GA, X_GB, V_GA, V_GB);
            calcReport(cached.at, &cache, cached.report);
            s.markCacheValueRealized(m_forces, m_reportIndex);
        }
        return cached.report;
    }

    long getNumEvaluations() const { return m_numEvaluations; }
    long getNumSubtreeSearches() const { return m_numSubtreeSearches; }
    long getNumSubtreeReuses() const { return m_numSubtreeReuses; }
    double getEvaluationSeconds() const { return 1e-9 * m_evaluationNanoseconds; }

    ContactReport calcReportUncached(const SimTK::State& s) const {
        ContactReport report;
        calcReport(makeRelativePose(m_rigidBody.getBodyTransform(s), m_layerBody.getBodyTransform(s),
                                    m_rigidBody.getBodyVelocity(s), m_layerBody.getBodyVelocity(s)),
                   nullptr, report);
        return report;
    }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        const ContactSummary& total = getReport(s).total;
        const SimTK::Vec3& F = total.forceOnLayerInG;
        const SimTK::Vec3& M_Go = total.momentOnLayerInG;
        // Shift the moment from the ground origin to each body origin.
        const SimTK::Vec3& p_GB = m_layerBody.getBodyOriginLocation(s);
        const SimTK::Vec3& p_GA = m_rigidBody.getBodyOriginLocation(s);
        bodyForces[m_layerBody.getMobilizedBodyIndex()] +=
            SimTK::SpatialVec(M_Go - SimTK::cross(p_GB, F), F);
        bodyForces[m_rigidBody.getMobilizedBodyIndex()] -=
            SimTK::SpatialVec(M_Go - SimTK::cross(p_GA, F), F);
    }

    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
        return getReport(s).total.strainEnergy;
    }

    const SurfaceMesh& getLayer() const { return m_layer; }
    const SurfaceMesh& getRigid() const { return m_rigid; }
    const RigidShape* getShape() const { return m_shape ? &*m_shape : nullptr; }
    const ElasticFoundationParameters& getParams() const { return m_params; }
    const SimTK::MobilizedBody& getRigidBody() const { return m_rigidBody; }
    const SimTK::MobilizedBody& getLayerBody() const { return m_layerBody; }

private:
    std::uint64_t getDamageRevision() const {
        return m_params.damage ? m_params.damage->getRevision() : 0;
    }

    void validate() const {
        const int n = m_layer.getNumElements();
        auto fail = [](const std::string& what) {
            throw std::invalid_argument("ElasticFoundationContact: " + what);
        };
        m_params.material.validate();
        if (static_cast<int>(m_params.thickness.size()) != n)
            fail("parameters.thickness has " + std::to_string(m_params.thickness.size()) +
                 " values; the layer mesh has " + std::to_string(n) + " elements");
        for (int e = 0; e < n; ++e)
            if (!(m_params.thickness[e] > 0) || !std::isfinite(m_params.thickness[e]))
                fail("parameters.thickness[" + std::to_string(e) + "] = " +
                     std::to_string(m_params.thickness[e]) + " m; expected > 0");
        if (!(m_params.reach > 0)) fail("parameters.reach must be > 0 m");
        if (m_params.numThreads < 0)
            fail("parameters.numThreads = " + std::to_string(m_params.numThreads) +
                 "; expected >= 0 (0: one per processor)");
        if (!(m_params.dampingCoefficient >= 0)) fail("parameters.dampingCoefficient must be >= 0 s/m");
        if (!(m_params.frictionCoefficient >= 0)) fail("parameters.frictionCoefficient must be >= 0");
        if (!(m_params.frictionTransitionSpeed > 0))
            fail("parameters.frictionTransitionSpeed must be > 0 m/s");
        if (static_cast<int>(m_params.regions.labels.size()) != n)
            fail("parameters.regions labels " + std::to_string(m_params.regions.labels.size()) +
                 " elements; the layer has " + std::to_string(n));
        for (int label : m_params.regions.labels)
            if (label < 0 || label >= static_cast<int>(m_params.regions.names.size()))
                fail("parameters.regions has label " + std::to_string(label) + " outside [0, " +
                     std::to_string(m_params.regions.names.size()) + ")");
        if (m_params.damage && m_params.damage->getNumElements() != n)
            fail("parameters.damage has " + std::to_string(m_params.damage->getNumElements()) +
                 " elements; the layer has " + std::to_string(n));
    }

    static ElasticFoundationParameters withDefaultRegions(ElasticFoundationParameters p,
                                                          const SurfaceMesh& layer) {
        if (p.regions.names.empty()) p.regions = ContactRegions::makeSingle(layer);
        return p;
    }

    // Ray segment of element e in B: t in [-(h + reach), reach] along n.
    // Validates the parameters first: the segments are built from them.
    std::vector<Aabb> calcValidSegmentBoxes() const {
        validate();
        std::vector<Aabb> boxes;
        for (int e = 0; e < m_layer.getNumElements(); ++e) {
            const SimTK::Vec3 n = SimTK::Vec3(m_layer.normals[e]);
            const SimTK::Vec3 a = m_layer.centroids[e] - (m_params.thickness[e] + m_params.reach) * n;
            const SimTK::Vec3 b = m_layer.centroids[e] + m_params.reach * n;
            boxes.push_back({0.5 * (a + b), 0.5 * (b - a).abs()});
        }
        return boxes;
    }
    BoxCorners calcCandidateBoxes() const {
        std::vector<Aabb> boxes;
        for (int tri : m_bvh.getTree().getOrder()) {
            boxes.push_back(m_bvh.getTriangleBox(tri));
            boxes.back().half += SimTK::Vec3(kCandidateMargin);
        }
        return BoxCorners(boxes);
    }
    double getRayStart(int e) const { return -(m_params.thickness[e] + m_params.reach); }
    // Past the worn surface, not the unworn one: an element carries load only
    // where d > delta_e, so the rays of a wear scar stop short of the femur
    // gliding over it (flat-on-flat AMTI in-vivo-like: 280 of the 1150
    // elements in reach an evaluation were such, with no force).
    double getRayEnd(int e) const {
        return m_params.reach - (m_params.damage ? std::max(0.0, m_params.damage->getDamageDepths()[e]) : 0.0);
    }

    std::unique_ptr<SearchScratch> makeSearchScratch(int numWorkers) const {
        return std::make_unique<SearchScratch>(
            m_layer.getNumElements(), static_cast<int>(m_bvh.getTree().getNodes().size()), numWorkers);
    }
    void searchSubtree(int subtree, const RelativePose& k, SearchScratch& ws, SearchScratch::Worker& w,
                       SearchCache& cache) const;
    void gatherCandidates(int subtree, const RelativePose& k, SearchScratch& ws, SearchScratch::Worker& w,
                          SearchCache& cache) const;
    void testCandidates(const SubtreeCandidates& c, const RelativePose& k, SearchScratch::Worker& w) const;
    void findContactsBroadPhase(const RelativePose& k, SearchCache& cache,
                                std::vector<ElementContact>& found) const;
    void findContactsBruteForce(const RelativePose& k, std::vector<ElementContact>& found) const;
    void findContactsOnShape(const RelativePose& k, std::vector<ElementContact>& found) const;
    ElementContact calcElementContact(int e, const RayHit& hit, const SimTK::Vec3& rigidNormalInA,
                                      const RelativePose& k) const;
    /// cache null: the reference search (brute force, no warm starts).
    void calcReport(const RelativePose& k, SearchCache* cache, ContactReport& r) const;

    SimTK::SubsystemIndex m_forces;
    SimTK::MobilizedBody m_rigidBody, m_layerBody;
    std::optional<RigidShape> m_shape;  // an analytic counterface; m_rigid is then its tessellation
    SurfaceMesh m_rigid, m_layer;
    ElasticFoundationParameters m_params;
    TriangleBvh m_bvh;
    AabbTree m_layerTree;  // over element ray segments, in B
    int m_numThreads;
    std::vector<int> m_layerSubtrees;  // work units of the threads
    // The rigid triangles' boxes widened by kCandidateMargin, in A, in the
    // order of the rigid tree's leaves: a gather reads them in sequence.
    BoxCorners m_candidateBoxes;
    // The search scratch and threads, for one evaluation at a time; started on
    // first use. An evaluation that finds them busy (a second state realized
    // concurrently) searches alone with its own scratch, to the same result.
    mutable std::unique_ptr<SearchScratch> m_scratch;
    mutable std::unique_ptr<ForkJoinPool> m_pool;
    mutable std::mutex m_scratchMutex;
    mutable SimTK::CacheEntryIndex m_reportIndex, m_searchCacheIndex;
    mutable std::atomic<long> m_numEvaluations{0}, m_numSubtreeSearches{0}, m_numSubtreeReuses{0};
    mutable std::atomic<long long> m_evaluationNanoseconds{0};
};

void ElasticFoundationContact::Impl::searchSubtree(int subtree, const RelativePose& k, SearchScratch& ws,
                                                   SearchScratch::Worker& w, SearchCache& cache) const {
    const Aabb& segments_B = m_layerTree.getNodes()[m_layerSubtrees[subtree]].box;
    const auto isValid = [&](const std::shared_ptr<const SubtreeCandidates>& c) {
        return c && c->damageRevision == getDamageRevision() &&
               calcMaxDisplacement(c->X_AB, k.X_AB, segments_B) <= kCandidateMargin;
    };
    std::shared_ptr<const SubtreeCandidates>&current = cache.subtrees[subtree], &older = cache.older[subtree];
    if (!isValid(current)) std::swap(current, older);  // the older lists, or the buffer to gather into
    if (isValid(current)) {
        ++m_numSubtreeReuses;
        testCandidates(*current, k, w);
    } else {
        ++m_numSubtreeSearches;
        gatherCandidates(subtree, k, ws, w, cache);
    }
}

// Each ray against its candidates only. Every triangle the segment can hit
// is one (see gatherCandidates), and the (t, triangle) minimum does not
// depend on the order of the tests, so the result is the full search's.
void ElasticFoundationContact::Impl::testCandidates(const SubtreeCandidates& c, const RelativePose& k,
                                                    SearchScratch::Worker& w) const {
    const auto& layerOrder = m_layerTree.getOrder();
    for (size_t j = 0; j < c.slots.size(); ++j) {
        const int slot = c.slots[j], e = layerOrder[slot];
        const SimTK::Vec3 origin = k.X_AB * m_layer.centroids[e];
        const SimTK::Vec3 dir = k.X_AB.R() * SimTK::Vec3(m_layer.normals[e]);
        const double tMin = getRayStart(e);
        RayHit best;
        best.t = getRayEnd(e);
        for (int i = c.begin[j]; i < c.begin[j + 1]; ++i) {
            const int tri = c.triangles[i];
            double t;
            if (m_bvh.intersectTriangle(tri, origin, dir, tMin, best.t, RayFacing::Opposing, &t) &&
                TriangleBvh::isBetter(t, tri, best)) {
                best.triangle = tri;
                best.t = t;
            }
        }
        if (best.triangle >= 0) w.found.push_back(calcElementContact(e, best, m_rigid.normals[best.triangle], k));
    }
}

// Dual traversal of the layer's segment tree (in B) from the subtree's root
// and the rigid triangle tree (in A, boxes re-bounded in B), every box
// widened by the margin m: only element rays whose segment box overlaps a
// rigid leaf are cast, and only against that leaf's triangles, and a
// triangle whose box widened by m meets the segment is a candidate. Why that
// holds while A moves by d <= m relative to B, at every segment point (so in
// A the segment moves by d, in B the rigid surface does): a triangle the
// segment then hits, at a point x, lay within d of the segment at the
// gathering pose, so its box widened by m met the segment there, and so did
// its leaf's (in A) and, re-bounded in B, the widened segment boxes above
// the ray. At the gathering pose (d = 0) the minimum (t, triangle) over the
// candidates is the one the brute-force search finds.
void ElasticFoundationContact::Impl::gatherCandidates(int subtree, const RelativePose& k, SearchScratch& ws,
                                                      SearchScratch::Worker& w, SearchCache& cache) const {
    const SimTK::Transform X_BA = ~k.X_AB;
    const SimTK::Mat33 absR_BA = X_BA.R().asMat33().abs();
    const auto& layerNodes = m_layerTree.getNodes();
    const auto& layerOrder = m_layerTree.getOrder();
    const auto& rigidNodes = m_bvh.getTree().getNodes();
    const auto& rigidOrder = m_bvh.getTree().getOrder();
    const double m = kCandidateMargin;
    auto widen = [m](Aabb box) {
        box.half += SimTK::Vec3(m);
        return box;
    };

    auto overlaps = [&](const Aabb& layerBox, int rigidNode) {
        Aabb& r = w.rigidBoxInB[rigidNode];
        if (w.rigidBoxStamp[rigidNode] != w.stamp) {
            w.rigidBoxStamp[rigidNode] = w.stamp;
            r.centre = X_BA * rigidNodes[rigidNode].box.centre;
            r.half = absR_BA * rigidNodes[rigidNode].box.half;
        }
        for (int i = 0; i < 3; ++i)
            if (std::abs(r.centre[i] - layerBox.centre[i]) > r.half[i] + layerBox.half[i] + m)
                return false;
        return true;
    };
    // Rays are indexed by position in the layer tree's order (slot),
    // not by element: a subtree's slots are contiguous, so two threads never
    // write the same cache line but at the ends of their subtrees.
    auto touch = [&](int slot, int e) -> SearchScratch::Ray& {
        SearchScratch::Ray& ray = ws.rays[slot];
        if (ray.touched) return ray;
        ray.touched = true;
        w.touched.push_back(slot);
        ray.origin = k.X_AB * m_layer.centroids[e];
        ray.dir = k.X_AB.R() * SimTK::Vec3(m_layer.normals[e]);
        for (int i = 0; i < 3; ++i)
            ray.invDir[i] = ray.dir[i] != 0 ? 1 / ray.dir[i] : SimTK::Infinity;
        ray.best = RayHit{};
        ray.best.t = getRayEnd(e);
        ray.candidates.clear();
        return ray;
    };

    w.stack.clear();
    w.stack.emplace_back(m_layerSubtrees[subtree], 0);
    while (!w.stack.empty()) {
        const auto [li, ri] = w.stack.back();
        w.stack.pop_back();
        const AabbTree::Node& L = layerNodes[li];
        const AabbTree::Node& R = rigidNodes[ri];
        if (!overlaps(L.box, ri)) continue;
        const bool layerLeaf = L.count > 0, rigidLeaf = R.count > 0;
        if (layerLeaf && rigidLeaf) {
            const Aabb leafBox = widen(R.box);
            for (int i = L.first; i < L.first + L.count; ++i) {
                const int e = layerOrder[i];
                SearchScratch::Ray& ray = touch(i, e);
                const double tMin = getRayStart(e), tMax = getRayEnd(e);
                if (TriangleBvh::enterBox(leafBox, ray.origin, ray.dir, ray.invDir, tMin, tMax) ==
                    SimTK::Infinity)
                    continue;
                double slack[TriangleBvh::kMaxTrianglesPerLeaf];
                m_candidateBoxes.findRayOverlaps(R.first, R.count, ray.origin, ray.dir, ray.invDir, tMin,
                                                 tMax, slack);
                for (int j = R.first; j < R.first + R.count; ++j) {
                    if (!(slack[j - R.first] >= 0)) continue;
                    const int tri = rigidOrder[j];
                    ray.candidates.push_back(tri);
                    double t;
                    if (m_bvh.intersectTriangle(tri, ray.origin, ray.dir, tMin, ray.best.t,
                                                RayFacing::Opposing, &t) &&
                        TriangleBvh::isBetter(t, tri, ray.best)) {
                        ray.best.triangle = tri;
                        ray.best.t = t;
                    }
                }
            }
            continue;
        }
        // Split the node spread wider (or the only inner one). Spread, not box
        // size: a layer box is as tall as its rays are long, whatever its width.
        const bool splitLayer = !layerLeaf && (rigidLeaf || L.spread >= R.spread);
        if (splitLayer) {
            w.stack.emplace_back(L.first, ri);
            w.stack.emplace_back(li + 1, ri);
        } else {
            w.stack.emplace_back(li, R.first);
            w.stack.emplace_back(li, ri + 1);
        }
    }
    // In place if no other state shares the lists (their buffers are grown).
    std::shared_ptr<const SubtreeCandidates>& shared = cache.subtrees[subtree];
    std::shared_ptr<SubtreeCandidates> own = shared.use_count() == 1
                                                 ? std::const_pointer_cast<SubtreeCandidates>(shared)
                                                 : std::make_shared<SubtreeCandidates>();
    SubtreeCandidates& c = *own;
    c.X_AB = k.X_AB;
    c.damageRevision = getDamageRevision();
    c.slots.clear();
    c.triangles.clear();
    c.begin.assign(1, 0);
    for (int slot : w.touched) {
        SearchScratch::Ray& ray = ws.rays[slot];
        ray.touched = false;
        if (!ray.candidates.empty()) {
            c.slots.push_back(slot);
            c.triangles.insert(c.triangles.end(), ray.candidates.begin(), ray.candidates.end());
            c.begin.push_back(static_cast<int>(c.triangles.size()));
        }
        if (ray.best.triangle >= 0)
            w.found.push_back(calcElementContact(layerOrder[slot], ray.best, m_rigid.normals[ray.best.triangle], k));
    }
    w.touched.clear();
    shared = std::move(own);
}

void ElasticFoundationContact::Impl::findContactsBroadPhase(const RelativePose& k, SearchCache& cache,
                                                            std::vector<ElementContact>& found) const {
    if (m_layerSubtrees.empty() || m_bvh.getTree().getNodes().empty()) return;
    std::unique_lock<std::mutex> lock(m_scratchMutex, std::try_to_lock);
    std::unique_ptr<SearchScratch> own;
    if (lock.owns_lock() && !m_scratch) {
        m_scratch = makeSearchScratch(m_numThreads);
        if (m_numThreads > 1) m_pool = std::make_unique<ForkJoinPool>(m_numThreads);
    }
    if (!lock.owns_lock()) own = makeSearchScratch(1);
    SearchScratch& ws = own ? *own : *m_scratch;

    // Largest first (by last evaluation's candidates), so neither thread is
    // left with a big subtree at the end: the contact is in a few of them.
    ws.subtreeOrder.resize(m_layerSubtrees.size());
    std::iota(ws.subtreeOrder.begin(), ws.subtreeOrder.end(), 0);
    std::sort(ws.subtreeOrder.begin(), ws.subtreeOrder.end(), [&](int a, int b) {
        auto size = [&](int i) { return cache.subtrees[i] ? cache.subtrees[i]->triangles.size() : 0; };
        const size_t na = size(a), nb = size(b);
        return na != nb ? na > nb : a < b;
    });
    ws.nextSubtree = 0;
    for (SearchScratch::Worker& w : ws.workers) w.found.clear();
    // One worker: takes layer subtrees from the shared counter until none is left.
    auto search = [&](int worker) {
        SearchScratch::Worker& w = ws.workers[worker];
        if (++w.stamp == 0) {  // wrapped: forget every stamp
            std::fill(w.rigidBoxStamp.begin(), w.rigidBoxStamp.end(), 0);
            w.stamp = 1;
        }
        for (int i; (i = ws.nextSubtree.fetch_add(1)) < static_cast<int>(m_layerSubtrees.size());)
            searchSubtree(ws.subtreeOrder[i], k, ws, w, cache);
    };
    if (!own && m_pool && ws.lastNumInReach >= kMinElementsInReachForThreads) m_pool->run(search);
    else search(0);
    // Which worker found an element depends on timing; the report's order
    // must not. Sorted as (element, entry) keys, then copied once: sorting the
    // entries themselves (160 bytes each) was 4 % of a flat-on-flat run.
    ws.byElement.clear();
    for (const SearchScratch::Worker& w : ws.workers)
        for (const ElementContact& c : w.found) ws.byElement.emplace_back(c.element, &c);
    std::sort(ws.byElement.begin(), ws.byElement.end());  // elements are unique: a total order
    found.reserve(ws.byElement.size());
    for (const auto& [e, c] : ws.byElement) found.push_back(*c);
    ws.lastNumInReach = static_cast<int>(found.size());
    // Which worker takes which subtree depends on timing, so give each room
    // for all of a search like this one: then a warm search never allocates.
    size_t stack = 0, touched = 0;
    for (const SearchScratch::Worker& w : ws.workers) {
        stack = std::max(stack, w.stack.capacity());      // per subtree
        touched = std::max(touched, w.touched.capacity());// per subtree
    }
    for (SearchScratch::Worker& w : ws.workers) {
        w.stack.reserve(stack);
        w.touched.reserve(touched);
        w.found.reserve(found.size());  // over all subtrees
    }
}

void ElasticFoundationContact::Impl::findContactsBruteForce(const RelativePose& k,
                                                            std::vector<ElementContact>& found) const {
    for (int e = 0; e < m_layer.getNumElements(); ++e) {
        RayHit hit;
        if (m_bvh.findFirstHit(k.X_AB * m_layer.centroids[e],
                               k.X_AB.R() * SimTK::Vec3(m_layer.normals[e]), getRayStart(e),
                               getRayEnd(e), RayFacing::Opposing, -1, &hit))
            found.push_back(calcElementContact(e, hit, m_rigid.normals[hit.triangle], k));
    }
}

// Every element's ray against the shape: exact, and cheap enough that no
// broad phase pays (one quadratic per element).
void ElasticFoundationContact::Impl::findContactsOnShape(const RelativePose& k, std::vector<ElementContact>& found) const {
    for (int e = 0; e < m_layer.getNumElements(); ++e) {
        RayHit hit;
        SimTK::Vec3 normal;
        if (intersectRigidShape(*m_shape, k.X_AB * m_layer.centroids[e], k.X_AB.R() * SimTK::Vec3(m_layer.normals[e]),
                                getRayStart(e), getRayEnd(e), &hit.t, &normal)) {
            hit.triangle = -1;
            found.push_back(calcElementContact(e, hit, normal, k));
        }
    }
}

ElementContact ElasticFoundationContact::Impl::calcElementContact(int e, const RayHit& hit,
                                                                  const SimTK::Vec3& rigidNormalInA,
                                                                  const RelativePose& k) const {
    ElementContact c;
    c.element = e;
    c.triangle = hit.triangle;
    c.deflection = -hit.t;
    const double h = m_params.thickness[e];
    const double delta = m_params.damage ? m_params.damage->getDamageDepths()[e] : 0.0;
    const SimTK::Vec3 n_G = k.X_GB.R() * SimTK::Vec3(m_layer.normals[e]);
    c.contactPointInG = k.X_GB * m_layer.centroids[e] + hit.t * n_G;
    c.layerNormalInG = n_G;
    c.rigidNormalInG = k.X_GA.R() * rigidNormalInA;
    if (c.deflection <= delta) return c;
    const SimTK::Vec3& p_GQ = c.contactPointInG;
    const SimTK::Vec3 v_GQA = k.V_GA[1] + SimTK::cross(k.V_GA[0], p_GQ - k.X_GA.p());
    const SimTK::Vec3 v_GQB = k.V_GB[1] + SimTK::cross(k.V_GB[0], p_GQ - k.X_GB.p());
    const ElementLaw law{m_params.material, m_params.dampingCoefficient, m_params.frictionCoefficient,
                         m_params.frictionTransitionSpeed};
    calcElementResponse(law, m_layer.areas[e], h, delta, v_GQA - v_GQB, ~k.X_GB.R(), c);
    return c;
}

void ElasticFoundationContact::Impl::calcReport(const RelativePose& k, SearchCache* cache,
                                                ContactReport& r) const {
    ++m_numEvaluations;
    const auto start = std::chrono::steady_clock::now();

    r.damageRevision = getDamageRevision();
    r.proximity.clear();
    if (m_shape) findContactsOnShape(k, r.proximity);
    else if (cache) findContactsBroadPhase(k, *cache, r.proximity);
    else findContactsBruteForce(k, r.proximity);

    // Sums in element order, on one thread: the totals do not depend on threads.
    r.numOverPenetrated = 0;
    r.total = ContactSummary{};
    r.regions.assign(m_params.regions.names.size(), ContactSummary{});
    // Accumulated as sums of p A Q and p A, normalised below.
    r.total.centreOfPressureInG = SimTK::Vec3(0);
    for (ContactSummary& sum : r.regions) sum.centreOfPressureInG = SimTK::Vec3(0);
    const std::vector<double>* damage =
        m_params.damage ? &m_params.damage->getDamageDepths() : nullptr;
    for (const ElementContact& c : r.proximity) {
        const int e = c.element;
        // strain (d - delta) / (h - delta) >= 1: pressed through what is left of the layer
        if (c.deflection > (damage ? (*damage)[e] : 0.0) && c.deflection >= m_params.thickness[e])
            ++r.numOverPenetrated;
        if (!c.isInContact()) continue;
        const double area = m_layer.areas[e];
        const double p = c.pressure;
        const SimTK::Vec3& F = c.forceOnLayerInG;
        const SimTK::Vec3& p_GQ = c.contactPointInG;
        const int region = m_params.regions.labels[e];
        for (int j : {region, -1}) {
            ContactSummary& sum = j < 0 ? r.total : r.regions[j];
            sum.forceOnLayerInG += F;
            sum.momentOnLayerInG += SimTK::cross(p_GQ, F);
            sum.contactArea += area;
            sum.peakPressure = std::max(sum.peakPressure, p);
            sum.meanPressure += p * area;
            ++sum.numInContact;
            sum.strainEnergy += c.strainEnergy;
            sum.centreOfPressureInG += p * area * p_GQ;
        }
    }
    for (size_t j = 0; j <= r.regions.size(); ++j) {
        ContactSummary& sum = j < r.regions.size() ? r.regions[j] : r.total;
        if (sum.contactArea > 0) {
            sum.centreOfPressureInG /= sum.meanPressure;  // still sum p A here
            sum.meanPressure /= sum.contactArea;
        } else {
            sum.centreOfPressureInG = SimTK::Vec3(SimTK::NaN);
        }
    }
    m_evaluationNanoseconds +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
}

ElasticFoundationContact::ElasticFoundationContact(SimTK::GeneralForceSubsystem& forces,
                                                   const SimTK::MobilizedBody& rigidBody,
                                                   SurfaceMesh rigidSurfaceInA,
                                                   const SimTK::MobilizedBody& layerBody,
                                                   SurfaceMesh layerSurfaceInB,
                                                   ElasticFoundationParameters parameters)
    : SimTK::Force::Custom(forces, new Impl(forces.getMySubsystemIndex(), rigidBody,
                                            std::move(rigidSurfaceInA), layerBody,
                                            std::move(layerSurfaceInB), std::move(parameters))) {}

ElasticFoundationContact::ElasticFoundationContact(SimTK::GeneralForceSubsystem& forces,
                                                   const SimTK::MobilizedBody& rigidBody, RigidShape rigidShapeInA,
                                                   const SimTK::MobilizedBody& layerBody, SurfaceMesh layerSurfaceInB,
                                                   ElasticFoundationParameters parameters, double drawnExtent)
    : SimTK::Force::Custom(forces, new Impl(forces.getMySubsystemIndex(), rigidBody,
                                            tessellateRigidShape(rigidShapeInA, drawnExtent), layerBody,
                                            std::move(layerSurfaceInB), std::move(parameters), rigidShapeInA)) {}

const ElasticFoundationContact::Impl& ElasticFoundationContact::getImpl() const {
    return static_cast<const Impl&>(getImplementation());
}

int ElasticFoundationContact::getNumElements() const {
    return getImpl().getLayer().getNumElements();
}
const SurfaceMesh& ElasticFoundationContact::getLayerSurface() const { return getImpl().getLayer(); }
const SurfaceMesh& ElasticFoundationContact::getRigidSurface() const { return getImpl().getRigid(); }
const RigidShape* ElasticFoundationContact::getRigidShape() const { return getImpl().getShape(); }
const ElasticFoundationParameters& ElasticFoundationContact::getParameters() const {
    return getImpl().getParams();
}
const SimTK::MobilizedBody& ElasticFoundationContact::getRigidBody() const { return getImpl().getRigidBody(); }
const SimTK::MobilizedBody& ElasticFoundationContact::getLayerBody() const { return getImpl().getLayerBody(); }
const ContactReport& ElasticFoundationContact::getContactReport(const SimTK::State& s) const {
    return getImpl().getReport(s);
}

SimTK::Mat66 ElasticFoundationContact::calcStiffnessInG(const SimTK::State& s) const {
    return calcContactStiffnessInG(getContactReport(s));
}

long ElasticFoundationContact::getNumEvaluations() const { return getImpl().getNumEvaluations(); }
long ElasticFoundationContact::getNumSubtreeSearches() const { return getImpl().getNumSubtreeSearches(); }
long ElasticFoundationContact::getNumSubtreeReuses() const { return getImpl().getNumSubtreeReuses(); }
double ElasticFoundationContact::getEvaluationSeconds() const { return getImpl().getEvaluationSeconds(); }
ContactReport ElasticFoundationContact::calcContactReportUncached(const SimTK::State& s) const {
    return getImpl().calcReportUncached(s);
}

}  // namespace kneewear
