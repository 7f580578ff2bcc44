// LAMMPS's contact coefficients for drumseg's contact model: the constants
// LAMMPS 29 Sep 2021 (Debian `lmp`, GRANULAR package) needs to run paper
// Eqs. 1-2 on the same drum (the deck that uses them: app/lammps_export.h).
// The matching was worked out and checked by head-on collisions in
// bench/peers/lammps (see its README.md). SI units throughout.
//
//   Eq. 1 in LAMMPS: pair granular hertz/material forms E* = E/(2(1 - nu^2))
//   and F = 4/3 E* a d (a = sqrt(R* d)); its `damping tsuji` force is
//   alpha sqrt(m* 4/3 E* a) v_n with alpha = P(e_in), a degree-6 polynomial of
//   the restitution input. Eq. 1's damping 2 sqrt(5/6)|beta| sqrt(S_n m*) v_n,
//   S_n = 2 E* a, is that force with alpha = sqrt(5)|beta(e)|, so e_in solves
//   P(e_in) = sqrt(5)|beta(e)| (0.86212 for e = 0.9).
//   Eq. 2: tangential mindlin k_t x_gamma_t mu, F_t = -k_t a d_t -
//   x_gamma_t (normal damping) v_t: k_t = S_t/a and x_gamma_t = sqrt(S_t/S_n),
//   i.e. 8 E* and 2 (contact.tangential = paper) or 8 G* and sqrt(4 G*/E*)
//   (mindlin).
//   Walls: fix wall/gran/region hertz/material in this build forms
//   E/(2(1 - nu)) instead of E/(2(1 - nu^2)), so it gets E = 2(1 - nu) E*.
//   Plates of their own (plate.*, contact.plate_friction unlike the rim's):
//   an open cylinder for the rim and a plane region per plate, each with its
//   fixes. contact.limit_damping = 1: every pair_coeff and wall fix ends in
//   `limit_damping` (this build accepts it on both).
#pragma once

#include <array>

#include "config.h"
#include "contact.h"

namespace drumseg::sim {

// LAMMPS' tsuji polynomial (pair_granular.cpp, fix_wall_gran.cpp):
// alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4
//            - 18.022 e^5 + 4.8218 e^6.
double tsuji_alpha(double e);

// The damping constant Eq. 1 needs in the tsuji form: sqrt(5)|beta(e)|.
// Throws std::invalid_argument for e outside (0, 1].
double tsuji_target_alpha(double e);

// The restitution input e_in for `damping tsuji` that makes LAMMPS' damping
// Eq. 1's: tsuji_alpha(e_in) = sqrt(5)|beta(e)|, by bisection on
// [-0.5, 1.1], where the polynomial falls monotonically from 11.3 to -0.03
// (so every e in (0, 1] has exactly one root there). e_in may leave [0, 1]:
// e < 0.114 needs e_in < 0 (alpha > P(0) = 1.2728), e > 0.9996 needs
// e_in > 1 (alpha < P(1) = 0.0003); LAMMPS accepts both.
// Throws std::invalid_argument for e outside (0, 1].
double tsuji_input_for_restitution(double e);

// One set of LAMMPS contact coefficients: a `pair_coeff I J` line or a
// `fix wall/gran/region` line.
struct LammpsContact {
  double e_star;     // drumseg's E* [Pa]
  double g_star;     // drumseg's G* [Pa] (Mindlin)
  double youngs;     // E given to hertz/material [Pa]
  double poisson;    // nu given to hertz/material
  double kt;         // k_t of tangential mindlin [Pa]: 8 E* (paper) or 8 G* (mindlin)
  double x_gamma_t;  // sqrt(k_t / (2 E*)): 2 (paper) or sqrt(4 G*/E*) (mindlin)
  double mu;         // Coulomb friction
};

// Everything the deck needs, from a SimConfig (validated here: throws
// std::invalid_argument naming the key). Atom types: 1 = light, 2 = heavy.
struct LammpsConstants {
  double restitution;    // contact.restitution e
  double beta;           // ln e / sqrt(ln^2 e + pi^2)
  double alpha;          // sqrt(5)|beta|
  double tsuji_input;    // e_in: tsuji_alpha(e_in) = alpha
  TangentialStiffness tangential;
  std::array<LammpsContact, 3> pair;  // type pairs 1-1, 1-2, 2-2
  std::array<LammpsContact, 2> wall;   // type 1, type 2 onto the rim (and the plates, unless separate_plates)
  std::array<LammpsContact, 2> plate;  // type 1, type 2 onto a plate
  bool separate_plates;                // the plates' material or friction differ from the rim's
  bool limit_damping;                  // contact.limit_damping
  double radius, thickness;           // R, T_c [m]
  double frequency, gamma, g;         // f [Hz], Gamma, g [m/s^2]
  double amplitude;                   // A = Gamma g / (2 pi f)^2 [m]
  double dt;                          // [s]
  double skin;                        // neighbour skin [m] (run.skin)
};
LammpsConstants lammps_constants(const SimConfig& config);

}  // namespace drumseg::sim
