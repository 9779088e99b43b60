#include "fe/fe_verification.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fe/stress_invariants.h"

namespace kneewear {
namespace {

// Per top node: its share of the surface's area (a third of each triangle
// around it) and its region (its first element's).
struct NodeShares {
    std::vector<double> area;
    std::vector<int> region;
};

NodeShares calcNodeShares(const SurfaceMesh& surface, const ContactRegions& regions) {
    NodeShares s{std::vector<double>(surface.vertices.size(), 0.0), std::vector<int>(surface.vertices.size(), -1)};
    for (int e = 0; e < surface.getNumElements(); ++e)
        for (int v : surface.triangles[e]) {
            s.area[v] += surface.areas[e] / 3;
            if (s.region[v] < 0) s.region[v] = regions.labels[e];
        }
    return s;
}

void finishLoads(std::vector<RegionLoad>& loads, const std::vector<SimTK::Vec2>& weightedPosition) {
    for (size_t k = 0; k < loads.size(); ++k) {
        RegionLoad& r = loads[k];
        if (!(r.force > 0)) continue;
        r.meanPressure = r.force / r.contactArea;
        r.centreOfPressure = weightedPosition[k] / r.force;
    }
}

FeContactField summarize(const LayerContact& c, const std::vector<int>& vertices, const SurfaceMesh& top,
                         const NodeShares& shares, size_t numRegions) {
    FeContactField out{std::vector<RegionLoad>(numRegions + 1), std::vector<double>(top.vertices.size(), 0.0),
                       std::vector<double>(top.triangles.size(), 0.0)};
    std::vector<SimTK::Vec2> weighted(numRegions + 1, SimTK::Vec2(0));
    for (size_t i = 0; i < vertices.size(); ++i) {
        if (!(c.force[i] > 0)) continue;
        const int v = vertices[i];
        const double p = c.force[i] / shares.area[v];
        out.nodalPressure[v] = p;
        for (const size_t k : {static_cast<size_t>(shares.region[v]), numRegions}) {
            out.loads[k].force += c.force[i];
            out.loads[k].contactArea += shares.area[v];
            out.loads[k].peakPressure = std::max(out.loads[k].peakPressure, p);
            weighted[k] += c.force[i] * SimTK::Vec2(top.vertices[v][0], top.vertices[v][1]);
        }
    }
    finishLoads(out.loads, weighted);
    for (size_t e = 0; e < top.triangles.size(); ++e)
        for (int v : top.triangles[e]) out.elementPressure[e] += out.nodalPressure[v] / 3;
    return out;
}

RegionLoad fromSummary(const ContactSummary& s, const SimTK::Transform& X_IG) {
    RegionLoad r{-(X_IG.R() * s.forceOnLayerInG)[2], s.contactArea, s.peakPressure, s.meanPressure, SimTK::Vec2(SimTK::NaN)};
    if (s.numInContact > 0) {
        const SimTK::Vec3 p_IC = X_IG * s.centreOfPressureInG;
        r.centreOfPressure = SimTK::Vec2(p_IC[0], p_IC[1]);
    }
    return r;
}

// Each wedge's von Mises and maximum shear stress at its centre, how deep
// that centre is, and the maxima per region and in total.
void calcSubsurfaceStress(const LinearElasticLayer& layer, const Eigen::VectorXd& u, const ContactRegions& regions,
                          FeLayerVerification& out) {
    const LayerMesh& mesh = layer.getMesh();
    const size_t numWedges = mesh.wedges.size();
    out.wedgeVonMises.resize(numWedges), out.wedgeMaxShear.resize(numWedges), out.wedgeDepth.resize(numWedges);
    out.subsurface.assign(regions.names.size() + 1, SubsurfaceStress{});
    for (size_t w = 0; w < numWedges; ++w) {
        const Voigt s = layer.calcStress(static_cast<int>(w), u);
        SimTK::Vec3 centre(0);
        double top = 0;
        for (int n : mesh.wedges[w]) {
            centre += mesh.nodes[n] / 6;
            top += mesh.nodes[mesh.getNode(n % mesh.numVertices, 0)][2] / 6;
        }
        const double vm = calcVonMisesStress(s), tau = calcMaximumShearStress(s), depth = top - centre[2];
        out.wedgeVonMises[w] = vm, out.wedgeMaxShear[w] = tau, out.wedgeDepth[w] = depth;
        for (const size_t k : {static_cast<size_t>(regions.labels[mesh.wedgeElement[w]]), regions.names.size()}) {
            SubsurfaceStress& m = out.subsurface[k];
            if (vm > m.vonMises) m.vonMises = vm, m.vonMisesDepth = depth, m.vonMisesAt = centre;
            if (tau > m.maxShear) m.maxShear = tau, m.maxShearDepth = depth;
        }
    }
}

// Throws when a top node left out of the candidates (farther than the
// margin from the rigid surface) ends up through it: the contact outgrew the
// candidate set and its answer would be wrong.
void checkOutsideCandidates(const LayerMesh& mesh, const std::vector<double>& d, const std::vector<char>& isCandidate,
                            const LayerContact& c, double approach, const char* pose) {
    int through = 0;
    double deepest = 0;
    for (int v = 0; v < mesh.numVertices; ++v) {
        if (isCandidate[v] || !std::isfinite(d[v])) continue;
        const double penetration = c.u(3 * mesh.getNode(v, 0) + 2) + d[v] + approach;
        if (penetration > 1e-9) ++through, deepest = std::max(deepest, penetration);
    }
    if (through > 0)
        throw std::runtime_error("verifyFeLayer: at the " + std::string(pose) + " pose " + std::to_string(through) +
                                 " nodes outside the candidates are pressed through the rigid surface (up to " +
                                 std::to_string(deepest * 1e3) + " mm): the contact outgrew the candidate margin");
}

}  // namespace

FoundationField summarizeFoundation(const ElasticFoundationContact& contact, const SimTK::State& frame) {
    const SimTK::Transform X_IG = ~contact.getLayerBody().getBodyTransform(frame);
    const ContactReport& report = contact.getContactReport(frame);
    FoundationField out;
    for (const ContactSummary& s : report.regions) out.loads.push_back(fromSummary(s, X_IG));
    out.loads.push_back(fromSummary(report.total, X_IG));
    out.elementPressure.assign(contact.getNumElements(), 0.0);
    for (const ElementContact& e : report.proximity) out.elementPressure[e.element] = e.pressure;
    return out;
}

SurfaceMesh findRigidSurfaceInLayer(const ElasticFoundationContact& contact, const SimTK::State& frame) {
    const SimTK::Transform X_GI = contact.getLayerBody().getBodyTransform(frame);
    const SimTK::Transform X_GF = contact.getRigidBody().getBodyTransform(frame);
    return transformSurfaceMesh(contact.getRigidSurface(), ~X_GI * X_GF);
}

FeLayerVerification verifyFeLayer(const SurfaceMesh& topInI, const ContactRegions& regions,
                                  const std::vector<double>& depths, const SurfaceMesh& rigidInI, double load,
                                  const FeVerificationOptions& options) {
    FeLayerVerification out;
    out.tray = options.tray;
    out.mesh = extrudeLayer(topInI, depths, options.layers);
    const LayerMesh& mesh = out.mesh;
    const LinearElasticLayer layer(mesh, options.youngsModulus, options.poissonsRatio, WedgeIntegration::MeanDilatation,
                                   makeTraySupport(mesh, options.tray));
    out.factorSeconds = layer.getFactorSeconds();
    out.factorNonzeros = layer.getFactorNonzeros();
    out.freeDofs = layer.getNumFreeDofs();
    const auto start = std::chrono::steady_clock::now();
    std::vector<int> nodes;
    for (int v = 0; v < mesh.numVertices; ++v) nodes.push_back(mesh.getNode(v, 0));
    const std::vector<double> d = calcPenetrations(mesh, nodes, rigidInI, 2 * options.candidateMargin + 1e-3);
    std::vector<int> candidates, vertices;
    std::vector<double> d0;
    std::vector<char> isCandidate(mesh.numVertices, 0);
    double deepest = -SimTK::Infinity;
    for (int v = 0; v < mesh.numVertices; ++v) {
        if (std::isfinite(d[v])) deepest = std::max(deepest, d[v]);
        if (!std::isfinite(d[v]) || d[v] <= -options.candidateMargin) continue;
        candidates.push_back(nodes[v]), vertices.push_back(v), d0.push_back(d[v]), isCandidate[v] = 1;
    }
    if (candidates.empty())
        throw std::runtime_error("verifyFeLayer: no node of the articular surface is within " +
                                 std::to_string(options.candidateMargin * 1e3) + " mm of the rigid surface (" +
                                 (std::isfinite(deepest) ? "the closest is " + std::to_string(-deepest * 1e3) + " mm away"
                                                         : "no vertical line from it meets the rigid surface") +
                                 ")");
    out.numCandidates = static_cast<int>(candidates.size());
    const NodeShares shares = calcNodeShares(topInI, regions);
    const LayerContactProblem problem(layer, candidates, Eigen::VectorXd::Zero(3 * mesh.nodes.size()));
    const LayerContact same = problem.solve(d0);
    checkOutsideCandidates(mesh, d, isCandidate, same, 0, "same");
    out.samePose = summarize(same, vertices, topInI, shares, regions.names.size());
    const auto [approach, matched] = problem.solveForForce(d0, load);
    checkOutsideCandidates(mesh, d, isCandidate, matched, approach, "load-matched");
    out.approach = approach;
    out.loadMatched = summarize(matched, vertices, topInI, shares, regions.names.size());
    calcSubsurfaceStress(layer, matched.u, regions, out);
    out.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace kneewear
