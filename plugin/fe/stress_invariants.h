// Scalar measures of a stress state (Voigt xx, yy, zz, yz, xz, xy; Pa) that
// decide yield and delamination in the insert: von Mises' equivalent stress
// and Tresca's maximum shear stress.
#pragma once

#include "fe/wedge_element.h"

namespace kneewear {

/// sqrt(((s1 - s2)^2 + (s2 - s3)^2 + (s3 - s1)^2) / 2) in principal stresses (Pa).
double calcVonMisesStress(const Voigt& stress);

/// (s_max - s_min) / 2, the largest shear on any plane (Pa).
double calcMaximumShearStress(const Voigt& stress);

}  // namespace kneewear
