// The law registry (io/law_registry.h) through readStudy: each law's
// fields arrive in their units and reach SI once; the constant-k study reads
// and describes as it always did (its fingerprint is unchanged); bad laws
// name the file and the field.
#include "io/law_registry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "common/test_helpers.h"
#include "io/study.h"

namespace kneewear {
namespace {

using testing::expectInputError;
using testing::writeTestFile;

const std::string kImplant =
    "[implant]\nfemoral = \"f.stl\"\ninsert = \"i.stl\"\nbacking = \"b.stl\"\n[waveforms]\nfile = \"w.csv\"\n";

Study readWith(const std::string& name, const std::string& tables) {
    return readStudy(writeTestFile(name, kImplant + tables));
}

TEST(LawRegistry, TheConstantFactorStudyDescribesAsBefore) {
    const Study s = readWith("archard.toml", "[wear]\nfactor_mm3_per_Nm = 1.5e-7\n");
    EXPECT_FALSE(s.laws.wearLaw);
    EXPECT_EQ(s.laws.wearFactor, wearFactorSiFromMm3PerNm(1.5e-7));
    const nlohmann::json wear = nlohmann::json::parse(describeStudy(s))["wear"];
    std::vector<std::string> keys;
    for (const auto& [key, value] : wear.items()) keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"creep", "density_g_per_cm3", "factor_mm3_per_Nm", "factor_sd_mm3_per_Nm"}))
        << wear;
    EXPECT_EQ(wear["factor_mm3_per_Nm"], 1.5e-7);
    EXPECT_FALSE(nlohmann::json::parse(describeStudy(s)).contains("creep"));
}

TEST(LawRegistry, CrossShearArchardReadsItsCurvesInSi) {
    const Study s = readWith("kcs.toml",
                             "[wear]\nlaw = \"archard-cross-shear\"\ncross_shear_convention = \"distance-split\"\n"
                             "[wear.factor_of_cross_shear]\nform = \"linear\"\n"
                             "factor_at_zero_mm3_per_Nm = 1e-7\nfactor_slope_mm3_per_Nm = 4e-6\n"
                             "[wear.pressure_multiplier]\nform = \"power\"\nreference_pressure_MPa = 5.0\n"
                             "exponent = -0.3\n");
    ASSERT_TRUE(s.laws.wearLaw);
    EXPECT_EQ(s.laws.wearLaw->getName(), "archard-cross-shear");
    EXPECT_EQ(s.laws.wearLaw->getCrossShearConvention(), CrossShearConvention::DistanceSplit);
    const nlohmann::json wear = nlohmann::json::parse(describeStudy(s))["wear"];
    EXPECT_EQ(wear["law"], "archard-cross-shear");
    EXPECT_EQ(wear["factor_of_cross_shear"]["factor_slope_mm3_per_Nm"], 4e-6);
    EXPECT_EQ(wear["pressure_multiplier"]["reference_pressure_MPa"], 5.0);
    EXPECT_FALSE(wear.contains("factor_mm3_per_Nm")) << wear;

    // One element of pure reciprocation at 5 MPa: k(0) g(5 MPa) = 1e-7 mm^3/(N m) in SI.
    CycleLoading L;
    L.archardIntegral = {5e6 * 1e-3}, L.meanPressure = {5e6}, L.slidingDistance = {1e-3};
    L.crossShear.assign(1, {}), L.crossShear[0].add(5e3, 1, 0);
    L.sliding = {{{5e6, 1e-3, 1, 0}}};
    std::vector<double> factor, integral;
    s.laws.wearLaw->calcWearRates(L, factor, integral);
    EXPECT_NEAR(factor[0] * integral[0], 1e-16 * 5e3, 1e-30);
}

TEST(LawRegistry, AreaLawAndCreepTableRead) {
    const Study s = readWith("area.toml",
                             "[wear]\nlaw = \"area-cross-shear\"\n[wear.coefficient_of_cross_shear]\n"
                             "form = \"table\"\ncross_shear = [0.0, 0.1, 0.5]\ncoefficient = [1e-10, 4e-10, 5e-10]\n"
                             "[creep]\nlaw = \"table\"\ntime_s = [1e3, 1e6]\npressure_MPa = [5.0, 10.0]\n"
                             "strain = [[0.001, 0.002], [0.004, 0.009]]\n");
    ASSERT_TRUE(s.laws.wearLaw && s.laws.creepTable);
    EXPECT_EQ(s.laws.creepTable->pressure, (std::vector<double>{5e6, 10e6}));
    EXPECT_NEAR(calcCreepStrain(s.laws, 1e6, 7.5e6), 0.0065, 1e-15);
    const nlohmann::json j = nlohmann::json::parse(describeStudy(s));
    EXPECT_EQ(j["creep"]["law"], "table");
    EXPECT_EQ(j["wear"]["coefficient_of_cross_shear"]["coefficient"][1], 4e-10);
}

TEST(LawRegistry, LeePienkowskiConstantsCanBeOverridden) {
    const Study s = readWith("lp.toml", "[creep]\nc1_per_MPa = 2e-3\n");
    EXPECT_NEAR(s.laws.creep.c1, 2e-9, 1e-24);
    EXPECT_NEAR(s.laws.creep.c2, LeePienkowskiCreep{}.c2, 1e-24);
    EXPECT_EQ(nlohmann::json::parse(describeStudy(s))["creep"]["c1_per_MPa"], 2e-3);
}

TEST(LawRegistry, BadLawsNameTheFileAndTheField) {
    expectInputError([] { readWith("unknown.toml", "[wear]\nlaw = \"linear\"\n"); },
                     {"unknown.toml", "wear.law", "\"archard-cross-shear\""});
    expectInputError([] { readWith("nocurve.toml", "[wear]\nlaw = \"area-cross-shear\"\n"); },
                     {"nocurve.toml", "wear.coefficient_of_cross_shear", "required"});
    expectInputError([] { readWith("noform.toml", "[wear]\nlaw = \"area-cross-shear\"\n"
                                                  "[wear.coefficient_of_cross_shear]\ncoefficient = 1e-10\n"); },
                     {"noform.toml", "wear.coefficient_of_cross_shear.form", "\"saturating\""});
    expectInputError([] { readWith("emptyform.toml", "[wear]\nlaw = \"area-cross-shear\"\n"
                                                     "[wear.coefficient_of_cross_shear]\nform = \"\"\n"); },
                     {"emptyform.toml", "wear.coefficient_of_cross_shear.form", "not one of"});
    expectInputError([] { readWith("nocolumn.toml", "[wear]\nlaw = \"area-cross-shear\"\n"
                                                    "[wear.coefficient_of_cross_shear]\nform = \"table\"\n"
                                                    "cross_shear = [0.0, 0.5]\n"); },
                     {"nocolumn.toml", "wear.coefficient_of_cross_shear.coefficient", "required by form 'table'"});
    expectInputError([] { readWith("negative.toml", "[wear]\nlaw = \"archard-cross-shear\"\n"
                                                    "[wear.factor_of_cross_shear]\nform = \"linear\"\n"
                                                    "factor_at_zero_mm3_per_Nm = 1e-7\n"
                                                    "factor_slope_mm3_per_Nm = -1e-6\n"); },
                     {"negative.toml", "wear.factor_of_cross_shear", "x = 0.5"});
    expectInputError([] { readWith("mixed.toml", "[wear]\nlaw = \"area-cross-shear\"\nfactor_mm3_per_Nm = 1e-7\n"
                                                 "[wear.coefficient_of_cross_shear]\nform = \"linear\"\n"
                                                 "coefficient_at_zero = 1e-10\ncoefficient_slope = 0.0\n"); },
                     {"mixed.toml", "wear.factor_mm3_per_Nm", "belongs to law 'archard'"});
    expectInputError([] { readWith("ragged.toml", "[creep]\nlaw = \"table\"\ntime_s = [1e3, 1e6]\n"
                                                  "pressure_MPa = [5.0]\nstrain = [[0.001]]\n"); },
                     {"ragged.toml", "creep", "1 strain rows for 2 times"});
    expectInputError([] { readWith("off.toml", "[wear]\ncreep = false\n[creep]\nc1_per_MPa = 2e-3\n"); },
                     {"off.toml", "wear.creep", "false"});
}

TEST(LawRegistry, OutsideCodeAddsALawByName) {
    addWearLawType({"test-double-archard", "2 k sum p |v| dt", [](StudySection& wear, DamageLaws& laws) {
                        laws.wearFactor = 2 * wearFactorSiFromMm3PerNm(wear.number("k_mm3_per_Nm", 1e-7, 0, 1));
                        return nlohmann::json{{"k_mm3_per_Nm", laws.wearFactor}};
                    }});
    EXPECT_THROW(addWearLawType({"archard", "again", [](StudySection&, DamageLaws&) { return nlohmann::json{}; }}),
                 std::invalid_argument);
    const Study s = readWith("outside.toml", "[wear]\nlaw = \"test-double-archard\"\nk_mm3_per_Nm = 1e-7\n");
    EXPECT_EQ(s.laws.wearFactor, 2 * wearFactorSiFromMm3PerNm(1e-7));
}

}  // namespace
}  // namespace kneewear
