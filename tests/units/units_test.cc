#include "units/units.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"

namespace kneewear {

TEST(Units, LengthUnits) {
    EXPECT_EQ(getMetresPer(LengthUnit::Millimetre), 1e-3);
    EXPECT_EQ(getMetresPer(LengthUnit::Metre), 1.0);
    EXPECT_EQ(parseLengthUnit("MM", "f.toml: unit"), LengthUnit::Millimetre);
    EXPECT_EQ(parseLengthUnit("m", "f.toml: unit"), LengthUnit::Metre);
    try {
        parseLengthUnit("inch", "study.toml: meshes.insert.unit");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("study.toml: meshes.insert.unit"), std::string::npos);
        EXPECT_NE(what.find("inch"), std::string::npos);
        EXPECT_NE(what.find("\"mm\""), std::string::npos);
    }
}

TEST(Units, WearFactorMm3PerNmToSi) {
    // 1 mm^3 = 1e-9 m^3: k = 2.59e-7 mm^3/(N m) is 2.59e-16 m^3/(N m).
    EXPECT_DOUBLE_EQ(wearFactorSiFromMm3PerNm(2.59e-7), 2.59e-16);
    EXPECT_DOUBLE_EQ(wearFactorMm3PerNmFromSi(wearFactorSiFromMm3PerNm(1.3e-7)), 1.3e-7);
    // Archard depth check in both unit systems: p = 10 MPa over 1 m of slip
    // with k = 1e-7 mm^3/(N m) wears 1e-7 * 10 * 1 = 1e-6 mm, i.e. 1e-9 m.
    const double depthSi = wearFactorSiFromMm3PerNm(1e-7) * pascalsFromMegapascals(10) * 1.0;
    EXPECT_NEAR(millimetresFromMetres(depthSi), 1e-6, 1e-20);
}

TEST(Units, AreasAndVolumesInMillimetres) {
    // A 1 mm square is 1e-6 m^2; a 1 mm cube 1e-9 m^3.
    EXPECT_DOUBLE_EQ(squareMillimetresFromSquareMetres(metresFromMillimetres(1) * metresFromMillimetres(1)), 1);
    EXPECT_DOUBLE_EQ(cubicMillimetresFromCubicMetres(std::pow(metresFromMillimetres(2), 3)), 8);
}

TEST(Units, DensityAndMassLoss) {
    // 1 mm^3 (1e-9 m^3) of polyethylene at 0.943 g/cm^3 weighs 0.943 mg.
    const double rho = kilogramsPerCubicMetreFromGramsPerCubicCentimetre(0.943);
    EXPECT_DOUBLE_EQ(rho, 943);
    EXPECT_DOUBLE_EQ(milligramsFromVolume(1e-9, rho), 0.943);
    EXPECT_DOUBLE_EQ(gramsPerCubicCentimetreFromKilogramsPerCubicMetre(rho), 0.943);
    EXPECT_DOUBLE_EQ(volumeFromMilligrams(0.943, rho), 1e-9);
    EXPECT_DOUBLE_EQ(cubicMillimetresFromCubicMetres(cubicMetresFromCubicMillimetres(3.5)), 3.5);
}

TEST(Units, PressureLengthTime) {
    EXPECT_DOUBLE_EQ(pascalsFromMegapascals(15.9), 15.9e6);
    EXPECT_DOUBLE_EQ(megapascalsFromPascals(463e6), 463);
    EXPECT_DOUBLE_EQ(metresFromMillimetres(6), 0.006);
    EXPECT_DOUBLE_EQ(secondsFromMinutes(1.0 / 60), 1.0);
    EXPECT_DOUBLE_EQ(minutesFromSeconds(90), 1.5);
}

}  // namespace kneewear
