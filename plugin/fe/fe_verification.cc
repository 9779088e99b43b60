#include "fe/fe_verification.h"

#include <chrono>
#include <cmath>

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

std::vector<RegionLoad> summarize(const LayerContact& c, const std::vector<int>& vertices, const NodeShares& shares,
                                  size_t numRegions) {
    std::vector<RegionLoad> out(numRegions + 1);
    for (size_t i = 0; i < vertices.size(); ++i) {
        if (!(c.force[i] > 0)) continue;
        const int v = vertices[i];
        for (const size_t k : {static_cast<size_t>(shares.region[v]), numRegions}) {
            out[k].force += c.force[i];
            out[k].contactArea += shares.area[v];
            out[k].peakPressure = std::max(out[k].peakPressure, c.force[i] / shares.area[v]);
        }
    }
    return out;
}

RegionLoad fromSummary(const ContactSummary& s, const SimTK::Rotation& R_IG) {
    return {-(R_IG * s.forceOnLayerInG)[2], s.contactArea, s.peakPressure};
}

}  // namespace

FeVerification verifyFoundation(const ElasticFoundationContact& contact, const SimTK::State& frame,
                                const std::vector<double>& depths, const FeVerificationOptions& options) {
    const SurfaceMesh& top = contact.getLayerSurface();
    const ContactRegions& regions = contact.getParameters().regions;
    const SimTK::Transform X_GI = contact.getLayerBody().getBodyTransform(frame);
    const SimTK::Transform X_GF = contact.getRigidBody().getBodyTransform(frame);
    FeVerification out;
    out.regions = regions.names;
    out.regions.push_back("total");
    const ContactReport report = contact.getContactReport(frame);
    for (const ContactSummary& s : report.regions) out.ef.push_back(fromSummary(s, ~X_GI.R()));
    out.ef.push_back(fromSummary(report.total, ~X_GI.R()));

    const LayerMesh mesh = extrudeLayer(top, depths, options.layers);
    const LinearElasticLayer layer(mesh, options.youngsModulus, options.poissonsRatio, WedgeIntegration::MeanDilatation,
                                   makeTraySupport(mesh, options.tray));
    out.factorSeconds = layer.getFactorSeconds();
    out.factorNonzeros = layer.getFactorNonzeros();
    out.freeDofs = layer.getNumFreeDofs();
    const auto start = std::chrono::steady_clock::now();
    std::vector<int> nodes;
    for (int v = 0; v < mesh.numVertices; ++v) nodes.push_back(mesh.getNode(v, 0));
    const std::vector<double> d = calcPenetrations(mesh, nodes, transformSurfaceMesh(contact.getRigidSurface(), ~X_GI * X_GF),
                                                   2 * options.candidateMargin + 1e-3);
    std::vector<int> candidates, vertices;
    std::vector<double> d0;
    for (int v = 0; v < mesh.numVertices; ++v)
        if (std::isfinite(d[v]) && d[v] > -options.candidateMargin) candidates.push_back(nodes[v]), vertices.push_back(v), d0.push_back(d[v]);
    out.numCandidates = static_cast<int>(candidates.size());
    const NodeShares shares = calcNodeShares(top, regions);
    const LayerContactProblem problem(layer, candidates, Eigen::VectorXd::Zero(3 * mesh.nodes.size()));
    out.feSamePose = summarize(problem.solve(d0), vertices, shares, regions.names.size());
    const auto [approach, matched] = problem.solveForForce(d0, out.ef.back().force);
    out.approach = approach;
    out.feLoadMatched = summarize(matched, vertices, shares, regions.names.size());
    out.solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace kneewear
