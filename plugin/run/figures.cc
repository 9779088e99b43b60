// The plotting scripts, started without a shell (issue 11: a folder name
// must never reach one).
#include <stdexcept>

#include "run/figures.h"

#include "common/installation.h"
#include "common/subprocess.h"

namespace kneewear {

void makeFigures(const std::string& script, const std::string& outDir) {
    const std::string python = "/usr/bin/python3", path = getDataDirectory() + "/scripts/" + script;
    const ProcessResult r = runProcess({python, path, outDir});
    if (r.succeeded()) return;
    std::string tail = r.output;
    if (tail.size() > 2000) tail = "..." + tail.substr(tail.size() - 2000);
    while (!tail.empty() && tail.back() == '\n') tail.pop_back();
    throw std::runtime_error("figures were not made: " + python + " " + path + " " + r.describeEnd() +
                             (tail.empty() ? std::string() : ":\n" + tail) +
                             "\n(the result files are written; make the figures later with that command, or run "
                             "with --no-figures)");
}

}  // namespace kneewear
