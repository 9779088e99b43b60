#include "contact/elastic_foundation_contact.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesh/triangle_bvh.h"

namespace kneewear {

ContactRegions ContactRegions::makeSingle(const SurfaceMesh& layer, const std::string& name) {
    return {{name}, std::vector<int>(layer.getNumElements(), 0)};
}

ContactRegions ContactRegions::splitByPlane(const SurfaceMesh& layer, const SimTK::Vec3& p_BP,
                                            const SimTK::UnitVec3& n_B,
                                            const std::string& negativeName,
                                            const std::string& positiveName) {
    ContactRegions r{{negativeName, positiveName}, {}};
    r.labels.reserve(layer.getNumElements());
    for (const SimTK::Vec3& c : layer.centroids)
        r.labels.push_back(SimTK::dot(c - p_BP, n_B) < 0 ? 0 : 1);
    return r;
}

const ElementContact* ContactReport::findElement(int element) const {
    auto it = std::lower_bound(proximity.begin(), proximity.end(), element,
                               [](const ElementContact& c, int e) { return c.element < e; });
    return it != proximity.end() && it->element == element ? &*it : nullptr;
}

namespace {

// Per-state scratch of the proximity search, sized once at topology. Only
// entries of elements touched by the broad phase are written and reset, so
// an evaluation costs what the contact costs, not what the mesh does.
struct ProximityWorkspace {
    struct Ray {
        SimTK::Vec3 origin, dir, invDir;  // in A
        RayHit best;
        int hint = -1;        // warm start: last triangle hit
        bool touched = false;
    };
    std::vector<Ray> rays;
    std::vector<int> touched;
    std::vector<std::pair<int, int>> stack;
    std::vector<std::pair<int, RayHit>> hits;  // (element, hit), reused between evaluations
    // Rigid tree boxes re-bounded in B, computed once per evaluation on first use.
    std::vector<Aabb> rigidBoxInB;
    std::vector<std::uint32_t> rigidBoxStamp;
    std::uint32_t stamp = 0;
};

}  // namespace

class ElasticFoundationContact::Impl : public SimTK::Force::Custom::Implementation {
public:
    Impl(SimTK::SubsystemIndex forces, const SimTK::MobilizedBody& rigidBody, SurfaceMesh rigid,
         const SimTK::MobilizedBody& layerBody, SurfaceMesh layer,
         ElasticFoundationParameters params)
        : m_forces(forces),
          m_rigidBody(rigidBody),
          m_layerBody(layerBody),
          m_rigid(std::move(rigid)),
          m_layer(std::move(layer)),
          m_params(withDefaultRegions(std::move(params), m_layer)),
          m_bvh(m_rigid),
          m_layerTree(calcValidSegmentBoxes(), 1e-9 * std::max(m_layer.calcExtent(), 1e-3)) {}

    void realizeTopology(SimTK::State& s) const override {
        m_reportIndex =
            s.allocateLazyCacheEntry(m_forces, SimTK::Stage::Velocity,
                                     new SimTK::Value<ContactReport>());
        // Warm-start hints live in the state, never in the force element, so
        // copies of a state do not share them. They may be updated at any
        // stage: they change speed, not results.
        ProximityWorkspace workspace;
        workspace.rays.resize(m_layer.getNumElements());
        workspace.rigidBoxInB.resize(m_bvh.getTree().getNodes().size());
        workspace.rigidBoxStamp.assign(m_bvh.getTree().getNodes().size(), 0);
        m_workspaceIndex = s.allocateCacheEntry(m_forces, SimTK::Stage::Topology,
                                                SimTK::Stage::Infinity,
                                                new SimTK::Value<ProximityWorkspace>(workspace));
    }

    const ContactReport& getReport(const SimTK::State& s) const {
        auto& report = SimTK::Value<ContactReport>::updDowncast(
                           s.updCacheEntry(m_forces, m_reportIndex))
                           .upd();
        if (!s.isCacheValueRealized(m_forces, m_reportIndex) ||
            report.damageRevision != getDamageRevision()) {
            auto& workspace = SimTK::Value<ProximityWorkspace>::updDowncast(
                                  s.updCacheEntry(m_forces, m_workspaceIndex))
                                  .upd();
            calcReport(s, &workspace, report);
            s.markCacheValueRealized(m_forces, m_reportIndex);
        }
        return report;
    }

    ContactReport calcReportUncached(const SimTK::State& s) const {
        ContactReport report;
        calcReport(s, nullptr, report);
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
    const ElasticFoundationParameters& getParams() const { return m_params; }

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
    double getRayStart(int e) const { return -(m_params.thickness[e] + m_params.reach); }

    void findHitsBroadPhase(const SimTK::Transform& X_AB, ProximityWorkspace& w,
                            std::vector<std::pair<int, RayHit>>& hits) const;
    void findHitsBruteForce(const SimTK::Transform& X_AB,
                            std::vector<std::pair<int, RayHit>>& hits) const;
    void calcReport(const SimTK::State& s, ProximityWorkspace* workspace, ContactReport& r) const;

    SimTK::SubsystemIndex m_forces;
    SimTK::MobilizedBody m_rigidBody, m_layerBody;
    SurfaceMesh m_rigid, m_layer;
    ElasticFoundationParameters m_params;
    TriangleBvh m_bvh;
    AabbTree m_layerTree;  // over element ray segments, in B
    mutable SimTK::CacheEntryIndex m_reportIndex, m_workspaceIndex;
};

// Dual traversal of the layer's segment tree (in B) and the rigid triangle
// tree (in A, boxes re-bounded in B): only element rays whose segment box
// overlaps a rigid leaf are cast, and only against that leaf's triangles.
// Every triangle a segment hits lies in an overlapping leaf, so the minimum
// (t, triangle) is the one the brute-force search finds.
void ElasticFoundationContact::Impl::findHitsBroadPhase(
    const SimTK::Transform& X_AB, ProximityWorkspace& w,
    std::vector<std::pair<int, RayHit>>& hits) const {
    const SimTK::Transform X_BA = ~X_AB;
    const SimTK::Mat33 absR_BA = X_BA.R().asMat33().abs();
    const auto& layerNodes = m_layerTree.getNodes();
    const auto& layerOrder = m_layerTree.getOrder();
    const auto& rigidNodes = m_bvh.getTree().getNodes();
    const auto& rigidOrder = m_bvh.getTree().getOrder();
    if (layerNodes.empty() || rigidNodes.empty()) return;

    if (++w.stamp == 0) {  // wrapped: forget every stamp
        std::fill(w.rigidBoxStamp.begin(), w.rigidBoxStamp.end(), 0);
        w.stamp = 1;
    }
    auto overlaps = [&](const Aabb& layerBox, int rigidNode) {
        Aabb& r = w.rigidBoxInB[rigidNode];
        if (w.rigidBoxStamp[rigidNode] != w.stamp) {
            w.rigidBoxStamp[rigidNode] = w.stamp;
            r.centre = X_BA * rigidNodes[rigidNode].box.centre;
            r.half = absR_BA * rigidNodes[rigidNode].box.half;
        }
        for (int k = 0; k < 3; ++k)
            if (std::abs(r.centre[k] - layerBox.centre[k]) > r.half[k] + layerBox.half[k])
                return false;
        return true;
    };
    auto touch = [&](int e) -> ProximityWorkspace::Ray& {
        ProximityWorkspace::Ray& ray = w.rays[e];
        if (ray.touched) return ray;
        ray.touched = true;
        w.touched.push_back(e);
        ray.origin = X_AB * m_layer.centroids[e];
        ray.dir = X_AB.R() * SimTK::Vec3(m_layer.normals[e]);
        for (int k = 0; k < 3; ++k)
            ray.invDir[k] = ray.dir[k] != 0 ? 1 / ray.dir[k] : SimTK::Infinity;
        ray.best = RayHit{};
        ray.best.t = m_params.reach;
        double t;  // warm start: the last hit usually still holds and bounds the search
        if (ray.hint >= 0 && m_bvh.intersectTriangle(ray.hint, ray.origin, ray.dir, getRayStart(e),
                                                     ray.best.t, RayFacing::Opposing, &t)) {
            ray.best.triangle = ray.hint;
            ray.best.t = t;
        }
        return ray;
    };

    w.stack.clear();
    w.stack.emplace_back(0, 0);
    while (!w.stack.empty()) {
        const auto [li, ri] = w.stack.back();
        w.stack.pop_back();
        const AabbTree::Node& L = layerNodes[li];
        const AabbTree::Node& R = rigidNodes[ri];
        if (!overlaps(L.box, ri)) continue;
        const bool layerLeaf = L.count > 0, rigidLeaf = R.count > 0;
        if (layerLeaf && rigidLeaf) {
            for (int i = L.first; i < L.first + L.count; ++i) {
                const int e = layerOrder[i];
                ProximityWorkspace::Ray& ray = touch(e);
                const double tMin = getRayStart(e);
                if (TriangleBvh::enterBox(R.box, ray.origin, ray.dir, ray.invDir, tMin, ray.best.t) ==
                    SimTK::Infinity)
                    continue;
                for (int j = R.first; j < R.first + R.count; ++j) {
                    const int tri = rigidOrder[j];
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
    for (int e : w.touched) {
        ProximityWorkspace::Ray& ray = w.rays[e];
        ray.touched = false;
        if (ray.best.triangle >= 0) {
            ray.hint = ray.best.triangle;
            hits.emplace_back(e, ray.best);
        }
    }
    w.touched.clear();
    std::sort(hits.begin(), hits.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
}

void ElasticFoundationContact::Impl::findHitsBruteForce(
    const SimTK::Transform& X_AB, std::vector<std::pair<int, RayHit>>& hits) const {
    for (int e = 0; e < m_layer.getNumElements(); ++e) {
        RayHit hit;
        if (m_bvh.findFirstHit(X_AB * m_layer.centroids[e],
                               X_AB.R() * SimTK::Vec3(m_layer.normals[e]), getRayStart(e),
                               m_params.reach, RayFacing::Opposing, -1, &hit))
            hits.emplace_back(e, hit);
    }
}

void ElasticFoundationContact::Impl::calcReport(const SimTK::State& s,
                                                ProximityWorkspace* workspace,
                                                ContactReport& r) const {
    const SimTK::Transform& X_GA = m_rigidBody.getBodyTransform(s);
    const SimTK::Transform& X_GB = m_layerBody.getBodyTransform(s);
    const SimTK::Transform X_AB = ~X_GA * X_GB;
    const SimTK::SpatialVec& V_GA = m_rigidBody.getBodyVelocity(s);
    const SimTK::SpatialVec& V_GB = m_layerBody.getBodyVelocity(s);
    const std::vector<double>* damage =
        m_params.damage ? &m_params.damage->getDamageDepths() : nullptr;
    const FoundationMaterial& mat = m_params.material;

    std::vector<std::pair<int, RayHit>> ownHits;
    std::vector<std::pair<int, RayHit>>& hits = workspace ? workspace->hits : ownHits;
    hits.clear();
    if (workspace) findHitsBroadPhase(X_AB, *workspace, hits);
    else findHitsBruteForce(X_AB, hits);

    r.damageRevision = getDamageRevision();
    r.proximity.clear();
    r.proximity.reserve(hits.size());
    r.numOverPenetrated = 0;
    r.total = ContactSummary{};
    r.regions.assign(m_params.regions.names.size(), ContactSummary{});
    std::vector<SimTK::Vec3> weightedPoint(r.regions.size() + 1, SimTK::Vec3(0));
    std::vector<double> weight(r.regions.size() + 1, 0.0);

    for (const auto& [e, hit] : hits) {
        ElementContact& c = r.proximity.emplace_back();
        c.element = e;
        c.triangle = hit.triangle;
        c.deflection = -hit.t;
        const double h = m_params.thickness[e];
        const double delta = damage ? (*damage)[e] : 0.0;
        const double d = c.deflection;
        const SimTK::Vec3 n_G = X_GB.R() * SimTK::Vec3(m_layer.normals[e]);
        c.contactPointInG = X_GB * m_layer.centroids[e] + hit.t * n_G;
        if (d <= delta) continue;
        if (d >= h) ++r.numOverPenetrated;  // strain (d - delta) / (h - delta) >= 1: through the layer

        const double strain = calcLayerStrain(d, delta, h);
        double p = calcPressureFromLayerStrain(mat, strain);
        const SimTK::Vec3& p_GQ = c.contactPointInG;
        const SimTK::Vec3 v_GQA = V_GA[1] + SimTK::cross(V_GA[0], p_GQ - X_GA.p());
        const SimTK::Vec3 v_GQB = V_GB[1] + SimTK::cross(V_GB[0], p_GQ - X_GB.p());
        const SimTK::Vec3 v_rel = v_GQA - v_GQB;
        const double v_n = SimTK::dot(v_rel, n_G);
        // Slip is tangent to the rigid surface: in contact the layer is pressed
        // into the rigid shape, so the interface is the rigid surface.
        const SimTK::Vec3 nRigid_G = X_GA.R() * SimTK::Vec3(m_rigid.normals[hit.triangle]);
        const SimTK::Vec3 v_t = v_rel - SimTK::dot(v_rel, nRigid_G) * nRigid_G;
        if (m_params.dampingCoefficient > 0)
            p = std::max(0.0, p * (1 - m_params.dampingCoefficient * v_n));
        if (p <= 0) continue;

        const double area = m_layer.areas[e];
        SimTK::Vec3 F = -p * area * n_G;
        const double speed = v_t.norm();
        if (m_params.frictionCoefficient > 0 && speed > 0)
            F += (m_params.frictionCoefficient * p * area *
                  std::tanh(speed / m_params.frictionTransitionSpeed) / speed) *
                 v_t;
        c.pressure = p;
        c.slipVelocityInB = ~X_GB.R() * v_t;
        c.forceOnLayerInG = F;

        const double energy = calcStrainEnergyDensity(mat, strain) * area * (h - delta);
        const int region = m_params.regions.labels[e];
        for (int k : {region, -1}) {
            ContactSummary& sum = k < 0 ? r.total : r.regions[k];
            const size_t wi = k < 0 ? r.regions.size() : static_cast<size_t>(k);
            sum.forceOnLayerInG += F;
            sum.momentOnLayerInG += SimTK::cross(p_GQ, F);
            sum.contactArea += area;
            sum.peakPressure = std::max(sum.peakPressure, p);
            sum.meanPressure += p * area;  // normalised below
            ++sum.numInContact;
            sum.strainEnergy += energy;
            weightedPoint[wi] += p * area * p_GQ;
            weight[wi] += p * area;
        }
    }
    for (size_t k = 0; k <= r.regions.size(); ++k) {
        ContactSummary& sum = k < r.regions.size() ? r.regions[k] : r.total;
        if (sum.contactArea > 0) {
            sum.meanPressure /= sum.contactArea;
            sum.centreOfPressureInG = weightedPoint[k] / weight[k];
        }
    }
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

const ElasticFoundationContact::Impl& ElasticFoundationContact::getImpl() const {
    return static_cast<const Impl&>(getImplementation());
}

int ElasticFoundationContact::getNumElements() const {
    return getImpl().getLayer().getNumElements();
}
const SurfaceMesh& ElasticFoundationContact::getLayerSurface() const { return getImpl().getLayer(); }
const SurfaceMesh& ElasticFoundationContact::getRigidSurface() const { return getImpl().getRigid(); }
const ElasticFoundationParameters& ElasticFoundationContact::getParameters() const {
    return getImpl().getParams();
}
const ContactReport& ElasticFoundationContact::getContactReport(const SimTK::State& s) const {
    return getImpl().getReport(s);
}
ContactReport ElasticFoundationContact::calcContactReportUncached(const SimTK::State& s) const {
    return getImpl().calcReportUncached(s);
}

}  // namespace kneewear
