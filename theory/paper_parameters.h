// The paper's drum and grains (Section 2), defined once: the simulation's
// config (sim/config.h), the table of `drumseg theory` (table.h) and the
// Python module default to these.
#pragma once

#include <array>

namespace drumseg::theory {

inline constexpr double kSteelDensity = 7900.0;    // heavy grains [kg/m^3]
inline constexpr double kGlassDensity = 2500.0;    // light grains [kg/m^3]
inline constexpr double kGrainDiameter = 0.004;    // both species [m]
inline constexpr double kPaperDrumRadius = 0.05;   // R [m] (2R = 100 mm)

// The two grain-wall frictions mu the paper compares (its Fig. 8b).
inline constexpr std::array<double, 2> kPaperFrictions{0.1, 0.28};
// The friction of the paper's four cases: the default wherever none is given.
inline constexpr double kDefaultFriction = kPaperFrictions[1];
// The paper's vibration: f [Hz], Gamma = A (2 pi f)^2 / g, and the drum's thickness T_c [m].
inline constexpr double kPaperFrequency = 20.0;
inline constexpr double kPaperGamma = 2.4;
inline constexpr double kPaperDrumThickness = 0.02;

}  // namespace drumseg::theory
