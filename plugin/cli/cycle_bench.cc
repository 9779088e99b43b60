// `kneewear bench cycle`: cost of one simulated cycle of the AMTI station
// (static pose + 50 quasi-static frames) and of one contact evaluation, on
// the default implant geometry with inserts of about 4k, 16k and 64k
// elements (the femoral mesh as shipped), with peak memory.
#include <sys/resource.h>

#include <chrono>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "amti/amti_study.h"
#include "cli/commands.h"
#include "mesh/implant_geometry.h"
#include "mesh/layer_thickness.h"

namespace kneewear::cli {
namespace {

double getSeconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int runCycleBench(bool json, double secondsPerCase, std::ostream& out) {
    const Study study = readStudy(KNEEWEAR_SOURCE_DIR "/rigs/amti/default.toml");
    const AmtiStationSpec base = makeAmtiStationSpec(study);
    const int frames = 50;
    if (!json)
        out << "kneewear bench cycle: AMTI station, default implant geometry and waveforms, " << frames
            << " quasi-static frames; one evaluation = set q + realize(Dynamics)\n"
            << std::setw(10) << "elements" << std::setw(12) << "in_contact" << std::setw(12) << "cycle_s"
            << std::setw(12) << "static_s" << std::setw(12) << "eval_us" << std::setw(16) << "us_per_contact"
            << std::setw(14) << "evals/cycle" << std::setw(14) << "peak_rss_MB" << '\n';
    for (const int cellsMl : {56, 110, 220}) {
        CruciateRetainingImplantSpec implant;
        implant.insertCellsMl = cellsMl;
        implant.insertCellsAp = cellsMl * 2 / 3;
        const ImplantMeshes meshes = makeCruciateRetainingImplant(implant);
        AmtiStationSpec spec = base;
        spec.insertInI = meshes.insertSurface;
        spec.thickness = calcThicknessToBacking(meshes.insertSurface, meshes.insertBacking);
        spec.regions = ContactRegions::splitByPlane(meshes.insertSurface, SimTK::Vec3(0), SimTK::UnitVec3(0, 1, 0),
                                                    "medial", "lateral");
        AmtiStation station(spec);

        auto start = std::chrono::steady_clock::now();
        const SimTK::State pose = station.findStaticPose();
        const double staticSeconds = getSeconds(start);
        start = std::chrono::steady_clock::now();
        const std::vector<SimTK::State> cycle = station.simulateCycle(pose, frames);
        const double cycleSeconds = getSeconds(start) + staticSeconds;
        double inContact = 0;
        for (const SimTK::State& s : cycle) inContact += station.getContact().getContactReport(s).total.numInContact;
        inContact /= frames;

        // One evaluation at the frame of peak load, q nudged so the cache is recomputed.
        SimTK::State s = cycle[frames * 13 / 100];
        const double q0 = s.getQ()[0];  // the flexion angle: moves the femur against the insert
        int evaluations = 0;
        start = std::chrono::steady_clock::now();
        do {
            s.updQ()[0] = q0 + (evaluations % 2 ? 1e-7 : -1e-7);
            station.getSystem().realize(s, SimTK::Stage::Dynamics);
            ++evaluations;
        } while (getSeconds(start) < secondsPerCase);
        const double evalSeconds = getSeconds(start) / evaluations;
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        const double peakMb = usage.ru_maxrss / 1024.0;
        const int elements = meshes.insertSurface.getNumElements();
        if (json) {
            out << nlohmann::json{{"elements", elements},           {"in_contact_mean", inContact},
                                  {"cycle_seconds", cycleSeconds},  {"static_seconds", staticSeconds},
                                  {"evaluation_us", evalSeconds * 1e6},
                                  {"us_per_element_in_contact", evalSeconds * 1e6 / inContact},
                                  {"evaluations_per_cycle", cycleSeconds / evalSeconds},
                                  {"peak_rss_MB", peakMb}}
                       .dump()
                << '\n';
        } else {
            out << std::fixed << std::setw(10) << elements << std::setw(12) << std::setprecision(0) << inContact
                << std::setw(12) << std::setprecision(3) << cycleSeconds << std::setw(12) << staticSeconds
                << std::setw(12) << std::setprecision(0) << evalSeconds * 1e6 << std::setw(16)
                << std::setprecision(3) << evalSeconds * 1e6 / inContact << std::setw(14) << std::setprecision(0)
                << cycleSeconds / evalSeconds << std::setw(14) << std::setprecision(1) << peakMb << '\n';
        }
    }
    return 0;
}

}  // namespace kneewear::cli
