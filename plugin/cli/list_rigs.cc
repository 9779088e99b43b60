// `kneewear rigs`: the registered simulator machines.
#include <iomanip>

#include "cli/commands.h"
#include "registry.h"

namespace kneewear::cli {

int runListRigs(std::ostream& out) {
    size_t width = 0;
    for (const RigType& t : getRigTypes()) width = std::max(width, t.name.size());
    for (const RigType& t : getRigTypes()) {
        out << std::left << std::setw(static_cast<int>(width) + 2) << t.name << t.description << '\n';
        if (!t.exampleStudy.empty()) out << std::string(width + 2, ' ') << "example: " << t.exampleStudy << '\n';
    }
    return 0;
}

}  // namespace kneewear::cli
