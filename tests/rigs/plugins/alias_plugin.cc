// A working rig plug-in for the command-line tests (tests/cli/plugin_consent.sh):
// rig "amti-alias", the built-in AMTI station under another name, so a run
// can name a rig that a plug-in library registered; its example study is
// given relative to the library.
#include "registry.h"

namespace {

void registerAlias() {
    kneewear::RigType alias = kneewear::findRigType([] {
        kneewear::Study amti;
        amti.rig = "amti";
        return amti;
    }());
    alias.name = "amti-alias";
    alias.description = "the AMTI station, registered by a test plug-in";
    alias.exampleStudy = "alias_example.toml";  // relative to the library: resolved by the registry
    const auto make = alias.make;
    alias.make = [make](const kneewear::Study& study, std::vector<std::string>* warnings) { return make(study, warnings); };
    kneewear::addRigType(alias);
}

}  // namespace

KNEEWEAR_RIG_PLUGIN(registerAlias)
