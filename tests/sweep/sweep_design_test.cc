// Sweep designs: grids and lists in order, random designs against their
// laws (sample moments, Latin-hypercube strata, quantile closed forms),
// reproducibility, and bad sweep files.
#include "sweep/sweep_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <set>

#include "common/test_helpers.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::writeTestFile;

const std::string kStudy = std::string(KNEEWEAR_SOURCE_DIR) + "/rigs/amti/default.toml";

SweepSpec readSweepText(const std::string& body) {
    return readSweep(writeTestFile("sweep.toml", "study = \"" + kStudy + "\"\n" + body));
}

std::vector<double> readDraws(const std::vector<SweepVariant>& variants, size_t k) {
    std::vector<double> x;
    for (const SweepVariant& v : variants) x.push_back(std::strtod(v.values[k].c_str(), nullptr));
    return x;
}

double calcMean(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); }
double calcSd(const std::vector<double>& x) {
    const double m = calcMean(x);
    double s = 0;
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / (x.size() - 1));
}

TEST(SweepDesign, GridTakesEveryCombinationLastVariableFastest) {
    const SweepSpec spec = readSweepText(R"(
set = ["run.cycles_Mc=1"]
[[variables]]
name = "evolution"
cases = [{ label = "none", set = ["evolution.method=none"] },
         { label = "fixed", set = ["evolution.method=fixed", "evolution.interval_Mc=0.25"] },
         { label = "variable", set = ["evolution.method=variable"] }]
[[variables]]
field = "material.model"
values = ["linear", "nonlinear"]
)");
    const std::vector<SweepVariant> v = makeSweepVariants(spec);
    ASSERT_EQ(v.size(), 6u);
    EXPECT_EQ(v[0].name, "v0001");
    EXPECT_EQ(v[5].name, "v0006");
    EXPECT_EQ(v[1].values, (std::vector<std::string>{"none", "nonlinear"}));
    EXPECT_EQ(v[2].values, (std::vector<std::string>{"fixed", "linear"}));
    EXPECT_EQ(v[2].overrides, (std::vector<std::string>{"run.cycles_Mc=1", "evolution.method=fixed",
                                                        "evolution.interval_Mc=0.25", "material.model=\"linear\""}));
}

TEST(SweepDesign, ListTakesTheListsTogetherAndRefusesUnequalLengths) {
    const SweepSpec spec = readSweepText(R"(
design = "list"
[[variables]]
field = "wear.factor_mm3_per_Nm"
values = [1e-7, 2e-7, 3]
[[variables]]
field = "wear.creep"
values = [true, false, true]
)");
    const std::vector<SweepVariant> v = makeSweepVariants(spec);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[2].overrides, (std::vector<std::string>{"wear.factor_mm3_per_Nm=3.0", "wear.creep=true"}));
    EXPECT_EQ(v[0].values[0], "9.9999999999999995e-08");
    expectInputError([] { readSweepText("design = \"list\"\n[[variables]]\nfield = \"a.b\"\nvalues = [1, 2]\n"
                                        "[[variables]]\nfield = \"a.c\"\nvalues = [1]\n"); },
                     {"sweep.toml", "variables[1]", "has 1 values, variables[0] 2"});
}

TEST(SweepDesign, NumbersReadBackExactly) {
    for (double x : {2.59e-7, 0.1, 1.0 / 3.0, 5.0, -7.25e300, 123456789.0}) {
        const std::string s = formatTomlNumber(x);
        EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
        EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s << " would read as an integer";
    }
    EXPECT_GT(calcUnitInterval(0), 0.0);
    EXPECT_LT(calcUnitInterval(~0ull), 1.0);
}

TEST(SweepDesign, QuantilesMatchTheirClosedForms) {
    // Phi^-1(0.975) = 1.959963984540054; log-normal median = mean / sqrt(1 + cv^2).
    const SweepDistribution normal{SweepDistribution::Kind::Normal, 2.59e-7, 0.63e-7};
    EXPECT_NEAR(normal.calcQuantile(0.975), 2.59e-7 + 1.959963984540054 * 0.63e-7, 1e-20);
    EXPECT_DOUBLE_EQ(normal.calcQuantile(0.5), 2.59e-7);
    const SweepDistribution logNormal{SweepDistribution::Kind::LogNormal, 10.0, 3.0};
    EXPECT_NEAR(logNormal.calcQuantile(0.5), 10.0 / std::sqrt(1 + 0.09), 1e-12);
    const SweepDistribution uniform{SweepDistribution::Kind::Uniform, -2.0, 6.0};
    EXPECT_DOUBLE_EQ(uniform.calcQuantile(0.25), 0.0);
}

TEST(SweepDesign, MonteCarloDrawsFollowTheirLaws) {
    const SweepSpec spec = readSweepText(R"(
design = "monte-carlo"
samples = 4000
seed = 7
[[variables]]
field = "wear.factor_mm3_per_Nm"
distribution = "normal"
mean = 2.59e-7
sd = 0.63e-7
[[variables]]
field = "material.youngs_modulus_MPa"
distribution = "log-normal"
mean = 463.0
sd = 50.0
)");
    const std::vector<SweepVariant> v = makeSweepVariants(spec);
    ASSERT_EQ(v.size(), 4000u);
    const std::vector<double> k = readDraws(v, 0), e = readDraws(v, 1);
    // Sample mean within 4 standard errors; sample SD within 4 of its own (sd / sqrt(2n)).
    EXPECT_NEAR(calcMean(k), 2.59e-7, 4 * 0.63e-7 / std::sqrt(4000.0));
    EXPECT_NEAR(calcSd(k), 0.63e-7, 4 * 0.63e-7 / std::sqrt(8000.0));
    EXPECT_NEAR(calcMean(e), 463.0, 4 * 50.0 / std::sqrt(4000.0));
    EXPECT_NEAR(calcSd(e), 50.0, 6 * 50.0 / std::sqrt(8000.0));
    for (double x : e) EXPECT_GT(x, 0);
    // The two variables are drawn independently: correlation within 4 / sqrt(n).
    double c = 0;
    for (size_t i = 0; i < k.size(); ++i) c += (k[i] - calcMean(k)) * (e[i] - calcMean(e));
    EXPECT_LT(std::abs(c / (k.size() - 1) / calcSd(k) / calcSd(e)), 4 / std::sqrt(4000.0));
}

TEST(SweepDesign, LatinHypercubeHitsEachStratumOnce) {
    const SweepSpec spec = readSweepText(R"(
design = "latin-hypercube"
samples = 37
[[variables]]
field = "a.x"
distribution = "uniform"
min = 0.0
max = 37.0
[[variables]]
field = "a.y"
distribution = "uniform"
min = 10.0
max = 11.0
)");
    const std::vector<SweepVariant> v = makeSweepVariants(spec);
    ASSERT_EQ(v.size(), 37u);
    for (size_t k = 0; k < 2; ++k) {
        std::set<int> strata;
        for (double x : readDraws(v, k)) strata.insert(static_cast<int>(std::floor(k == 0 ? x : (x - 10.0) * 37)));
        EXPECT_EQ(strata.size(), 37u) << "variable " << k;
        EXPECT_EQ(*strata.begin(), 0);
        EXPECT_EQ(*strata.rbegin(), 36);
    }
    // The pairing is random, not the diagonal.
    const std::vector<double> x = readDraws(v, 0), y = readDraws(v, 1);
    int diagonal = 0;
    for (size_t i = 0; i < x.size(); ++i) diagonal += std::floor(x[i]) == std::floor((y[i] - 10) * 37);
    EXPECT_LT(diagonal, 10);
}

TEST(SweepDesign, ASeedGivesTheSameDesignAnotherSeedAnother) {
    const std::string body = "design = \"monte-carlo\"\nsamples = 5\nseed = SEED\n[[variables]]\nfield = \"a.x\"\n"
                             "distribution = \"normal\"\nmean = 1.0\nsd = 0.1\n";
    auto make = [&](const std::string& seed) {
        std::string b = body;
        b.replace(b.find("SEED"), 4, seed);
        std::vector<std::string> values;
        for (const SweepVariant& v : makeSweepVariants(readSweepText(b))) values.push_back(v.values[0]);
        return values;
    };
    EXPECT_EQ(make("3"), make("3"));
    EXPECT_NE(make("3"), make("4"));
}

TEST(SweepDesign, BadSweepFilesNameTheFieldAndWhatWasExpected) {
    expectInputError([] { readSweepText("[[variables]]\nfield = \"a.b\"\nvalues = [1]\ncolour = 3\n"); },
                     {"sweep.toml", "unknown field 'variables[0].colour'"});
    expectInputError([] { readSweepText("design = \"monte-carlo\"\n[[variables]]\nfield = \"a.b\"\n"
                                        "distribution = \"normal\"\nmean = 1.0\nsd = 0.1\n"); },
                     {"field 'samples'", "A random design needs samples >= 1"});
    expectInputError([] { readSweepText("[[variables]]\nfield = \"a.b\"\ndistribution = \"normal\"\nmean = 1.0\nsd = 0.1\n"); },
                     {"variables[0]", "is a distribution in a \"grid\" design"});
    expectInputError([] { readSweepText("[[variables]]\nfield = \"a.b\"\nvalues = [1]\ndistribution = \"normal\"\n"); },
                     {"variables[0]", "gives 2 of 'values', 'cases' and 'distribution'"});
    expectInputError([] { readSweepText("design = \"latin-hypercube\"\nsamples = 4\n[[variables]]\nfield = \"a.b\"\n"
                                        "distribution = \"log-normal\"\nmean = -1.0\nsd = 0.1\n"); },
                     {"variables[0]", "a mean > 0 for log-normal"});
    expectInputError([] { readSweep(writeTestFile("s.toml", "study = \"nowhere.toml\"\n")); },
                     {"s.toml", "field 'study'", "nowhere.toml"});
    expectInputError([] { readSweepText("[slurm]\nthrottle = -1\n[[variables]]\nfield = \"a.b\"\nvalues = [1]\n"); },
                     {"slurm.throttle"});
}

// Issue 36.10: every design is capped as random ones are; a grid of 2^20
// is refused naming its count before anything is allocated for it.
TEST(SweepDesign, ADesignOfMoreThanTheCapIsRefusedNamingItsCount) {
    std::string grid;
    for (int k = 0; k < 20; ++k) grid += "[[variables]]\nfield = \"s.f" + std::to_string(k) + "\"\nvalues = [1, 2]\n";
    expectInputError([&] { readSweepText(grid); }, {"sweep.toml", "make 1048576 variants", "at most 100000"});
    std::string huge;
    for (int k = 0; k < 30; ++k) huge += "[[variables]]\nfield = \"s.f" + std::to_string(k) + "\"\nvalues = [1, 2]\n";
    expectInputError([&] { readSweepText(huge); }, {"make 1073741824 variants"});
    std::string list = "design = \"list\"\n[[variables]]\nfield = \"s.f\"\nvalues = [";
    for (int i = 0; i <= 100000; ++i) list += std::to_string(i) + (i < 100000 ? ", " : "]\n");
    expectInputError([&] { readSweepText(list); }, {"make 100001 variants"});
    EXPECT_EQ(makeSweepVariants(readSweepText(grid.substr(0, grid.find("[[variables]]", 10)))).size(), 2u);
}

// Issue 36.17: two variables that set one field (or a table and a field in
// it) are refused; results.csv would credit one with the other's effect.
TEST(SweepDesign, TwoVariablesSettingOneFieldAreRefused) {
    expectInputError([] { readSweepText("[[variables]]\nfield = \"wear.factor_mm3_per_Nm\"\nvalues = [1e-7]\n"
                                        "[[variables]]\nname = \"k\"\ncases = [{ label = \"a\", set = "
                                        "[\"run.cycles_Mc=1\", \"wear.factor_mm3_per_Nm=2e-7\"] }]\n"); },
                     {"variables[1]", "sets 'wear.factor_mm3_per_Nm', which variables[0] sets too"});
    expectInputError([] { readSweepText("[[variables]]\nfield = \"evolution\"\nvalues = [\"x\"]\n"
                                        "[[variables]]\nfield = \"evolution.method\"\nvalues = [\"none\"]\n"); },
                     {"sets 'evolution.method', which variables[0] sets too ('evolution')"});
    EXPECT_NO_THROW(readSweepText("[[variables]]\nfield = \"evolution.method\"\nvalues = [\"none\"]\n"
                                  "[[variables]]\nfield = \"evolution.method_x\"\nvalues = [1]\n"));
}

// Issue 36.18: a log-normal whose parameters underflow would draw 0 (or a
// subnormal) in every variant: refused.
TEST(SweepDesign, ALogNormalThatUnderflowsIsRefused) {
    expectInputError([] { readSweepText("design = \"monte-carlo\"\nsamples = 4\n[[variables]]\nfield = \"a.b\"\n"
                                        "distribution = \"log-normal\"\nmean = 1e-310\nsd = 1e-311\n"); },
                     {"variables[0]", "draws", "beyond what a double holds"});
    EXPECT_NO_THROW(readSweepText("design = \"monte-carlo\"\nsamples = 4\n[[variables]]\nfield = \"a.b\"\n"
                                  "distribution = \"log-normal\"\nmean = 1.3e-7\nsd = 0.63e-7\n"));
}

TEST(SweepDesign, TheExampleSweepsRead) {
    const std::string dir = std::string(KNEEWEAR_SOURCE_DIR) + "/rigs/amti/sweeps/";
    EXPECT_EQ(makeSweepVariants(readSweep(dir + "evolution_methods.toml")).size(), 6u);
    EXPECT_EQ(makeSweepVariants(readSweep(dir + "wear_factor_monte_carlo.toml")).size(), 32u);
    EXPECT_EQ(makeSweepVariants(readSweep(dir + "alignment.toml")).size(), 9u);
}

}  // namespace
}  // namespace kneewear
