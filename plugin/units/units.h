// Unit conversion at kneewear's edge. Everything inside is SI (m, N, s, Pa);
// values arrive in paper-style units (mm, MPa, mm^3/(N m), min) and are
// converted here and nowhere else.
#pragma once

#include <string>

namespace kneewear {

/// Length unit a mesh or input file is written in.
enum class LengthUnit { Millimetre, Metre };

/// Metres per one `unit` (1e-3 for mm, 1 for m).
double getMetresPer(LengthUnit unit);

/// Parses "mm" or "m" (case-insensitive). Throws InputError naming `where`.
LengthUnit parseLengthUnit(const std::string& text, const std::string& where);

/// Short name, "mm" or "m".
const char* getName(LengthUnit unit);

/// mm -> m.
constexpr double metresFromMillimetres(double mm) { return mm * 1e-3; }
/// m -> mm.
constexpr double millimetresFromMetres(double m) { return m * 1e3; }
/// m^2 -> mm^2 (areas in outputs).
constexpr double squareMillimetresFromSquareMetres(double m2) { return m2 * 1e6; }
/// m^3 -> mm^3 (volumes in outputs).
constexpr double cubicMillimetresFromCubicMetres(double m3) { return m3 * 1e9; }
/// mm^3 -> m^3.
constexpr double cubicMetresFromCubicMillimetres(double mm3) { return mm3 * 1e-9; }
/// MPa -> Pa.
constexpr double pascalsFromMegapascals(double mpa) { return mpa * 1e6; }
/// Pa -> MPa.
constexpr double megapascalsFromPascals(double pa) { return pa * 1e-6; }
/// Archard wear factor: mm^3/(N m) -> m^3/(N m) (= m^2/N).
constexpr double wearFactorSiFromMm3PerNm(double k) { return k * 1e-9; }
/// Archard wear factor: m^3/(N m) -> mm^3/(N m).
constexpr double wearFactorMm3PerNmFromSi(double k) { return k * 1e9; }
/// min -> s.
constexpr double secondsFromMinutes(double min) { return min * 60.0; }
/// s -> min.
constexpr double minutesFromSeconds(double s) { return s / 60.0; }
/// Density: g/cm^3 -> kg/m^3 (1 g/cm^3 = 1000 kg/m^3).
constexpr double kilogramsPerCubicMetreFromGramsPerCubicCentimetre(double rho) { return rho * 1e3; }
/// Density: kg/m^3 -> g/cm^3.
constexpr double gramsPerCubicCentimetreFromKilogramsPerCubicMetre(double rho) { return rho * 1e-3; }
/// Gravimetric mass loss (mg) of a volume (m^3) of density (kg/m^3).
constexpr double milligramsFromVolume(double volume, double density) { return volume * density * 1e6; }
/// The volume (m^3) of `mass` mg at `density` (kg/m^3): weighed wear.
constexpr double volumeFromMilligrams(double mass, double density) { return mass * 1e-6 / density; }

}  // namespace kneewear
