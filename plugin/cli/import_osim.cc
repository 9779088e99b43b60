// `kneewear import osim`: a study from an OpenSim JAM knee model
// (io/osim/osim_import.h), with the rig's example waveforms by default.
#include <iostream>

#include "cli/commands.h"
#include "common/input_error.h"
#include "io/osim/osim_import.h"
#include "registry.h"

namespace kneewear::cli {

int runImportOsim(const std::string& modelPath, const std::string& studyPath, OsimImportOptions options,
                  std::ostream& out) {
    if (options.waveforms.empty()) {
        Study probe;
        probe.rig = options.rig;
        probe.source = "--rig";
        const RigType& rig = findRigType(probe);
        if (rig.exampleStudy.empty())
            throw InputError("--rig " + options.rig, "has no example study to take waveforms from",
                             "Give --waveforms FILE");
        options.waveforms = readStudy(rig.exampleStudy).waveformsFile;
    }
    out << importOsimModel(modelPath, studyPath, options) << "\nnext: kneewear check " << studyPath << '\n';
    return 0;
}

}  // namespace kneewear::cli
