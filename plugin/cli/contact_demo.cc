#include <iomanip>

#include "cli/commands.h"
#include "numerics/root_finding.h"
#include "indenter/sphere_indenter.h"

namespace kneewear::cli {

int runContactDemo(double load, int cells, std::ostream& out) {
    SphereIndenterSpec spec;
    spec.layerCells = cells;
    out << std::setprecision(5)
        << "kneewear contact demo: rigid sphere R = " << spec.sphereRadius * 1e3
        << " mm on a UHMWPE layer " << spec.layerThickness * 1e3 << " mm thick, "
        << spec.layerSize * 1e3 << " mm square, " << 2 * cells * cells << " elements, load "
        << load << " N\n\n"
        << std::left << std::setw(10) << "material" << std::right << std::setw(16)
        << "indent_mm" << std::setw(16) << "closed_form_mm" << std::setw(14) << "force_N"
        << std::setw(14) << "area_mm2" << std::setw(14) << "peak_MPa" << std::setw(14)
        << "mean_MPa" << std::setw(10) << "elements" << '\n';
    for (const FoundationMaterial& material :
         {FoundationMaterial::linearUhmwpe(), FoundationMaterial::nonlinearUhmwpe()}) {
        spec.material = material;
        const SphereIndenter rig(spec);
        const double indentation = rig.findIndentationForLoad(load);
        const ContactSummary sum = rig.getContact().getContactReport(rig.makeState(indentation)).total;
        const bool linear = material.law == FoundationMaterial::Law::Linear;
        const double K = calcConfinedModulus(material.youngsModulus, material.poissonsRatio);
        out << std::left << std::setw(10) << (linear ? "linear" : "nonlinear") << std::right
            << std::setw(16) << indentation * 1e3 << std::setw(16);
        if (linear)  // closed form: F(delta) = load
            out << 1e3 * findRoot([&](double d) {
                       return calcSphereOnLayerForce(K, spec.layerThickness, spec.sphereRadius, d) - load;
                   }, 0, spec.layerThickness, "closed-form sphere indentation");
        else out << "-";
        out << std::setw(14) << -sum.forceOnLayerInG[2] << std::setw(14) << sum.contactArea * 1e6
            << std::setw(14) << sum.peakPressure * 1e-6 << std::setw(14)
            << sum.meanPressure * 1e-6 << std::setw(10) << sum.numInContact << '\n';
    }
    return 0;
}

}  // namespace kneewear::cli
