#include "sweep/sweep_design.h"

#include <boost/math/distributions/normal.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <random>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "io/study_section.h"

namespace kneewear {
namespace {

using nlohmann::json;

const char* kExample = "rigs/amti/sweeps/evolution_methods.toml";

[[noreturn]] void failSweep(const std::string& file, const std::string& field, const std::string& what,
                            const std::string& fix) {
    throw InputError(file, "field '" + field + "' " + what, fix);
}

// A values-list entry as a --set value (TOML) and as its results.csv text.
SweepCase makeValueCase(const std::string& file, const std::string& where, const std::string& field, const json& v) {
    std::string value, label;
    if (v.is_number()) {
        value = label = formatTomlNumber(v.get<double>());
    } else if (v.is_boolean()) {
        value = label = v.get<bool>() ? "true" : "false";
    } else if (v.is_string()) {
        value = v.dump();  // a JSON string is a TOML basic string
        label = v.get<std::string>();
    } else {
        failSweep(file, where, "holds " + v.dump(), "Give numbers, strings or true/false");
    }
    return {label, {field + "=" + value}};
}

SweepVariable readVariable(const json& j, const std::string& file, size_t index) {
    const std::string where = "variables[" + std::to_string(index) + "]";
    StudySection s(j, where, file);
    SweepVariable v;
    const std::string field = s.text("field", "");
    v.name = s.text("name", field);
    if (v.name.empty())
        failSweep(file, where, "has no 'field' or 'name'", "Name the study field it sets, e.g. field = \"wear.factor_mm3_per_Nm\"");
    const json values = s.sub("values"), cases = s.sub("cases");
    const std::string distribution = s.text("distribution", "", {"", "uniform", "normal", "log-normal"});
    const int kinds = !values.is_null() + !cases.is_null() + !distribution.empty();
    if (kinds != 1)
        failSweep(file, where, "gives " + std::to_string(kinds) + " of 'values', 'cases' and 'distribution'",
                  "Give exactly one");
    if (!values.is_null()) {
        if (field.empty()) failSweep(file, where + ".field", "is missing", "'values' set a study field: name it");
        if (!values.is_array() || values.empty())
            failSweep(file, where + ".values", "is not a non-empty array", "e.g. values = [0.25, 0.5, 1.0]");
        for (const json& e : values) v.cases.push_back(makeValueCase(file, where + ".values", field, e));
    } else if (!cases.is_null()) {
        if (!cases.is_array() || cases.empty())
            failSweep(file, where + ".cases", "is not a non-empty array of tables",
                      "e.g. cases = [{ label = \"none\", set = [\"evolution.method=none\"] }]");
        for (size_t k = 0; k < cases.size(); ++k) {
            StudySection c(cases[k], where + ".cases[" + std::to_string(k) + "]", file);
            SweepCase sc{c.text("label", ""), c.texts("set")};
            if (sc.label.empty() || sc.overrides.empty())
                failSweep(file, c.path("label"), "or 'set' is missing", "Each case needs a label and its SECTION.FIELD=VALUE list");
            c.rejectUnknown();
            v.cases.push_back(std::move(sc));
        }
    } else {
        if (field.empty()) failSweep(file, where + ".field", "is missing", "A distribution draws a study field: name it");
        v.random = true;
        SweepDistribution& d = v.distribution;
        if (distribution == "uniform") {
            d.kind = SweepDistribution::Kind::Uniform;
            d.a = s.number("min", NAN, -1e300, 1e300);
            d.b = s.number("max", NAN, -1e300, 1e300);
            if (!(d.b > d.a)) failSweep(file, where, "needs min < max", "Give min and max in the field's units");
        } else {
            d.kind = distribution == "normal" ? SweepDistribution::Kind::Normal : SweepDistribution::Kind::LogNormal;
            d.a = s.number("mean", NAN, -1e300, 1e300);
            d.b = s.number("sd", NAN, 0, 1e300);
            if (!std::isfinite(d.a) || !(d.b > 0) || (d.kind == SweepDistribution::Kind::LogNormal && !(d.a > 0)))
                failSweep(file, where, "needs a mean and an sd > 0 (and a mean > 0 for log-normal)",
                          "Give them in the field's units");
            // Parameters near the ends of the doubles draw 0, infinity or
            // subnormals (a wear factor of 0 in every variant): refused.
            for (const double u : {calcUnitInterval(0), 0.5, calcUnitInterval(~std::uint64_t(0))}) {
                const double x = d.calcQuantile(u);
                if (!std::isfinite(x) || (d.kind == SweepDistribution::Kind::LogNormal && !std::isnormal(x)))
                    failSweep(file, where, "draws " + formatTomlNumber(x) + " at probability " + formatTomlNumber(u),
                              "Its mean and sd are beyond what a double holds: give them in the field's units");
            }
        }
        v.cases = {{"", {field + "="}}};  // the value is appended per draw
    }
    s.rejectUnknown();
    return v;
}

}  // namespace

double SweepDistribution::calcQuantile(double u) const {
    if (kind == Kind::Uniform) return a + (b - a) * u;
    const double z = boost::math::quantile(boost::math::normal(), u);
    if (kind == Kind::Normal) return a + b * z;
    const double sigma2 = std::log1p(b * b / (a * a));
    return std::exp(std::log(a) - 0.5 * sigma2 + std::sqrt(sigma2) * z);
}

double calcUnitInterval(std::uint64_t bits) { return (static_cast<double>(bits >> 12) + 0.5) * 0x1p-52; }

std::string formatTomlNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    std::string s = buffer;
    if (s.find_first_of(".eni") == std::string::npos) s += ".0";  // a float, not an integer
    return s;
}

namespace {

// The fields a variable sets, over all its cases ("wear.factor_mm3_per_Nm").
std::set<std::string> findFieldsSet(const SweepVariable& v) {
    std::set<std::string> fields;
    for (const SweepCase& c : v.cases)
        for (const std::string& o : c.overrides) fields.insert(o.substr(0, o.find('=')));
    return fields;
}

// Two variables that set one field (or a table and a field inside it) would
// attribute the effect of the last one applied to both: refused.
void checkVariablesSetDistinctFields(const SweepSpec& spec) {
    auto within = [](const std::string& a, const std::string& b) {
        return a == b || (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '.');
    };
    for (size_t i = 0; i < spec.variables.size(); ++i)
        for (size_t k = i + 1; k < spec.variables.size(); ++k)
            for (const std::string& a : findFieldsSet(spec.variables[i]))
                for (const std::string& b : findFieldsSet(spec.variables[k]))
                    if (within(a, b) || within(b, a))
                        failSweep(spec.source, "variables[" + std::to_string(k) + "]",
                                  "sets '" + b + "', which variables[" + std::to_string(i) + "] sets too ('" + a + "')",
                                  "Each field belongs to one variable (results.csv attributes its effect to it): "
                                  "merge them into one variable's cases");
}

// Every design is capped as random ones are (samples <= kMaxSweepVariants):
// a grid's count is the product of its lists', checked without overflow.
void checkVariantCount(const SweepSpec& spec) {
    double count = 1;
    if (spec.design == SweepSpec::Design::List) count = static_cast<double>(spec.variables[0].cases.size());
    else if (spec.design == SweepSpec::Design::Grid)
        for (const SweepVariable& v : spec.variables) count *= static_cast<double>(v.cases.size());
    else count = spec.samples;
    if (count > kMaxSweepVariants) {
        std::ostringstream n;
        n << std::setprecision(15) << count;
        failSweep(spec.source, "variables", "make " + n.str() + " variants",
                  "A sweep holds at most " + std::to_string(kMaxSweepVariants) +
                      " variants; split it, or use a random design with fewer samples");
    }
}

}  // namespace

SweepSpec readSweep(const std::string& path) {
    namespace fs = std::filesystem;
    const json root = readTableFile(path, "sweep", kExample);
    SweepSpec spec;
    spec.source = path;
    StudySection top(root, "", path);
    const std::string study = top.text("study", "");
    if (study.empty()) failSweep(path, "study", "is missing", "Name the base study, relative to the sweep file");
    spec.study = (fs::absolute(path).parent_path() / study).lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(spec.study, ec))
        failSweep(path, "study", "= \"" + study + "\": " + spec.study + " is not a file", "Paths are relative to the sweep file");
    spec.overrides = top.texts("set");
    const std::string design = top.text("design", "grid", {"list", "grid", "monte-carlo", "latin-hypercube"});
    spec.design = design == "list"          ? SweepSpec::Design::List
                  : design == "grid"        ? SweepSpec::Design::Grid
                  : design == "monte-carlo" ? SweepSpec::Design::MonteCarlo
                                            : SweepSpec::Design::LatinHypercube;
    const bool random = spec.design == SweepSpec::Design::MonteCarlo || spec.design == SweepSpec::Design::LatinHypercube;
    spec.samples = top.integer("samples", 0, 0, kMaxSweepVariants);
    if (random != (spec.samples > 0))
        failSweep(path, "samples", "= " + std::to_string(spec.samples) + " with design \"" + design + "\"",
                  random ? "A random design needs samples >= 1" : "Only monte-carlo and latin-hypercube take samples");
    spec.seed = static_cast<std::uint64_t>(top.integer("seed", 1, 0, 2147483647));
    spec.timeLimit = top.number("time_limit_s", 0, 0, 1e9);
    spec.figures = top.flag("figures", false);
    const json variables = top.sub("variables");
    if (!variables.is_array() || variables.empty())
        failSweep(path, "variables", "is missing or empty", "Add [[variables]] tables (see " + std::string(kExample) + ")");
    for (size_t i = 0; i < variables.size(); ++i) {
        spec.variables.push_back(readVariable(variables[i], path, i));
        const SweepVariable& v = spec.variables.back();
        if (v.random != random)
            failSweep(path, "variables[" + std::to_string(i) + "]",
                      v.random ? "is a distribution in a \"" + design + "\" design"
                               : "is a list in a \"" + design + "\" design",
                      "list and grid designs take values or cases; monte-carlo and latin-hypercube take distributions");
        if (spec.design == SweepSpec::Design::List && v.cases.size() != spec.variables[0].cases.size())
            failSweep(path, "variables[" + std::to_string(i) + "]",
                      "has " + std::to_string(v.cases.size()) + " values, variables[0] " +
                          std::to_string(spec.variables[0].cases.size()),
                      "A list design takes the lists together: give them equal lengths (or use design = \"grid\")");
    }
    checkVariantCount(spec);
    checkVariablesSetDistinctFields(spec);
    const json slurm = top.sub("slurm");
    StudySection s(slurm, "slurm", path);
    spec.slurm.partition = s.text("partition", "");
    spec.slurm.account = s.text("account", "");
    spec.slurm.timePerTaskMinutes = s.number("time_per_task_min", 60, 1, 1e6);
    spec.slurm.throttle = s.integer("throttle", 0, 0, 100000);
    spec.slurm.variantsPerTask = s.integer("variants_per_task", 1, 1, 100000);
    spec.slurm.cpusPerTask = s.integer("cpus_per_task", 1, 1, 256);
    s.rejectUnknown();
    top.rejectUnknown();
    return spec;
}

std::vector<SweepVariant> makeSweepVariants(const SweepSpec& spec) {
    std::vector<std::vector<size_t>> picks;  // per variant, the case index of each variable
    std::vector<std::vector<double>> draws;  // random designs: per variant, each variable's value
    const size_t m = spec.variables.size();
    switch (spec.design) {
        case SweepSpec::Design::List:
            for (size_t i = 0; i < spec.variables[0].cases.size(); ++i) picks.emplace_back(m, i);
            break;
        case SweepSpec::Design::Grid: {
            std::vector<size_t> index(m, 0);
            for (;;) {
                picks.push_back(index);
                size_t k = m;
                while (k > 0 && ++index[k - 1] == spec.variables[k - 1].cases.size()) index[--k] = 0;
                if (k == 0) break;
            }
            break;
        }
        case SweepSpec::Design::MonteCarlo:
        case SweepSpec::Design::LatinHypercube: {
            const size_t n = static_cast<size_t>(spec.samples);
            std::mt19937_64 bits(spec.seed);
            std::vector<std::vector<double>> u(n, std::vector<double>(m));
            if (spec.design == SweepSpec::Design::MonteCarlo) {
                for (size_t i = 0; i < n; ++i)
                    for (size_t k = 0; k < m; ++k) u[i][k] = calcUnitInterval(bits());
            } else {
                for (size_t k = 0; k < m; ++k) {
                    std::vector<size_t> stratum(n);
                    for (size_t i = 0; i < n; ++i) stratum[i] = i;
                    for (size_t i = n; i > 1; --i) std::swap(stratum[i - 1], stratum[bits() % i]);  // Fisher-Yates
                    for (size_t i = 0; i < n; ++i)  // below 1 also after the division's rounding
                        u[i][k] = std::min((stratum[i] + calcUnitInterval(bits())) / n, std::nextafter(1.0, 0.0));
                }
            }
            for (size_t i = 0; i < n; ++i) {
                picks.emplace_back(m, 0);
                draws.emplace_back(m);
                for (size_t k = 0; k < m; ++k) draws[i][k] = spec.variables[k].distribution.calcQuantile(u[i][k]);
            }
            break;
        }
    }
    std::vector<SweepVariant> variants;
    for (size_t i = 0; i < picks.size(); ++i) {
        char name[24];  // "v" and up to 20 digits: never truncated
        std::snprintf(name, sizeof name, "v%04zu", i + 1);
        SweepVariant v{name, {}, spec.overrides};
        for (size_t k = 0; k < m; ++k) {
            const SweepCase& c = spec.variables[k].cases[picks[i][k]];
            if (spec.variables[k].random) {
                const std::string x = formatTomlNumber(draws[i][k]);
                v.values.push_back(x);
                v.overrides.push_back(c.overrides[0] + x);
            } else {
                v.values.push_back(c.label);
                v.overrides.insert(v.overrides.end(), c.overrides.begin(), c.overrides.end());
            }
        }
        variants.push_back(std::move(v));
    }
    return variants;
}

}  // namespace kneewear
