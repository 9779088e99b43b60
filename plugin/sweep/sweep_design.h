// A sweep: one base study and the variables that make its variants
// (rigs/amti/sweeps/*.toml are the documented examples). Designs:
//   list             explicit lists of equal length, taken together (zip);
//   grid             every combination of the lists (the last one fastest);
//   monte-carlo      `samples` independent draws of every random variable;
//   latin-hypercube  `samples` draws, each variable's n equal-probability
//                    strata hit once each, strata paired at random.
// A variable is a study field (`field` = "wear.factor_mm3_per_Nm") with
// `values`, or named `cases` that each set several fields, or (random
// designs) a distribution of a numeric field:
//   uniform     x = min + (max - min) u
//   normal      x = mean + sd Phi^-1(u)
//   log-normal  x = exp(mu + sigma Phi^-1(u)), sigma^2 = ln(1 + sd^2/mean^2),
//               mu = ln(mean) - sigma^2/2 (mean and sd are x's own)
// u comes from std::mt19937_64 (fully specified by the standard) seeded with
// `seed`, mapped to (0, 1) here (not through the library's distributions,
// whose algorithms are not specified), so a design is the same on every
// machine. Each variant is the base study plus `--set` overrides.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kneewear {

/// The most variants a sweep may make, whatever its design (a grid's is the
/// product of its lists'): more is refused, naming the count.
constexpr int kMaxSweepVariants = 100000;

/// One draw's law (random designs).
struct SweepDistribution {
    enum class Kind { Uniform, Normal, LogNormal } kind = Kind::Uniform;
    double a = 0;  ///< uniform: min; normal, log-normal: mean (the field's units)
    double b = 0;  ///< uniform: max; normal, log-normal: standard deviation
    /// The value at cumulative probability u in (0, 1).
    double calcQuantile(double u) const;
};

/// One case of a `cases` variable: a label and the fields it sets.
struct SweepCase {
    std::string label;
    std::vector<std::string> overrides;  ///< "SECTION.FIELD=VALUE" (TOML values)
};

struct SweepVariable {
    std::string name;                  ///< the field, or the cases' variable name (results.csv column)
    std::vector<SweepCase> cases;      ///< list designs (a `values` list becomes one case per value)
    bool random = false;               ///< a distribution (random designs)
    SweepDistribution distribution;
};

struct SweepSpec {
    std::string source;                ///< the sweep file
    std::string study;                 ///< the base study (absolute)
    std::vector<std::string> overrides;  ///< `set`: applied to every variant before its own
    enum class Design { List, Grid, MonteCarlo, LatinHypercube } design = Design::Grid;
    int samples = 0;                   ///< random designs
    std::uint64_t seed = 1;
    std::vector<SweepVariable> variables;
    double timeLimit = 0;              ///< s per variant (0: none); longer is a failure
    bool figures = false;              ///< each variant's own PNG figures
    /// [slurm]: the job array's options.
    struct Slurm {
        std::string partition, account;   ///< "" for the cluster's default
        double timePerTaskMinutes = 60;   ///< --time of each array task
        int throttle = 0;                 ///< at most this many tasks at once (0: no limit)
        int variantsPerTask = 1;          ///< run one after another in one task (short variants)
        int cpusPerTask = 1;              ///< --cpus-per-task, and each variant's --threads
    } slurm;
};

/// One variant: its name (folder), each variable's value as text (the label
/// or the number) and the overrides that make it.
struct SweepVariant {
    std::string name;                  ///< "v0001", ...
    std::vector<std::string> values;   ///< per SweepSpec::variables, in order
    std::vector<std::string> overrides;  ///< the spec's `set`, then the variables'
};

/// Reads a .toml or .json sweep. Throws InputError naming the file and field.
SweepSpec readSweep(const std::string& path);

/// The variants, in a fixed order (deterministic for a seed).
std::vector<SweepVariant> makeSweepVariants(const SweepSpec& spec);

/// A number as a TOML value that reads back to the same double.
std::string formatTomlNumber(double x);

/// u in (0, 1) from 64 random bits: (the top 52 bits + 0.5) / 2^52 (exact
/// in a double, so never 0 or 1).
double calcUnitInterval(std::uint64_t bits);

}  // namespace kneewear
