// Local crystalline order of a packing from the Steinhardt bond-order
// parameter q6 (P. J. Steinhardt, D. R. Nelson and M. Ronchetti, Phys. Rev.
// B 28, 784 (1983)) and the solid-like bonds of P. R. ten Wolde, M. J.
// Ruiz-Montero and D. Frenkel (J. Chem. Phys. 104, 9932 (1996); threshold
// and bond count as in W. Lechner and C. Dellago, J. Chem. Phys. 129,
// 114707 (2008)).
//
// Neighbours of grain i: the grains j with |r_ij| < cutoff (r_i + r_j);
// cutoff 1.2 takes the touching first shell and stops below the second
// shell of FCC and HCP (sqrt(2) d).
//   q6m(i) = (1/N_b(i)) sum_j Y_6m(r_ij / |r_ij|),   m = -6..6,
//   q6(i)  = sqrt(4 pi / 13 sum_m |q6m(i)|^2)
// (0.5745 for FCC, 0.4848 for HCP, 0.3536 for simple cubic; 0.43 with
// about 10 such neighbours in a dense random packing; E[q6^2] = 1/N_b for
// independent random bond directions, so a grain with few neighbours has a
// large q6: 1 for one). A bond i-j is solid-like when the normalised product
//   d6(i, j) = sum_m q6m(i) q6m(j)* / (|q6(i)| |q6(j)|),  |q6(i)|^2 = sum_m |q6m(i)|^2,
// exceeds solid_bond_threshold (0.7; 1 for every bond of a perfect
// crystal), and a grain is crystalline with at least min_solid_bonds (7) of
// them: of a lattice's 12 neighbours, a defect or a lost neighbour is
// forgiven, a disordered shell is not.
//
// Grains whose centre lies within wall_exclusion grain diameters of a wall
// (the cylinder R - rho_i < wall_exclusion 2 r_i, or a plate: y_i or
// T_c - y_i below it) have incomplete shells: they are neighbours of
// others but are not counted (away_from_walls).
//
// Neighbours are found with a cell list of cells >= cutoff 2 r_max wide:
// O(N). Positions and radii in m (any frame: q6 is rotation invariant).
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <vector>

namespace drumseg::analysis {

struct BondOrderOptions {
  double cutoff = 1.2;               // neighbour distance over r_i + r_j
  double solid_bond_threshold = 0.7; // d6 above which a bond is solid-like
  int min_solid_bonds = 7;           // solid-like bonds of a crystalline grain
  double wall_exclusion = 1.0;       // grain diameters from a wall not counted
};

// Throws std::invalid_argument naming the option out of range (cutoff in
// (0, 10], threshold in [-1, 1], min_solid_bonds >= 1, wall_exclusion >= 0).
void validate(const BondOrderOptions& options);

// Y_6m(u), m = 0..6, of a unit vector u (Y_6,-m = (-1)^m conj(Y_6m)).
std::array<std::complex<double>, 7> spherical_harmonics_6(double ux, double uy, double uz);

// Per grain: q6 (NaN without neighbours), the number of neighbours and of
// solid-like bonds. Grains with a non-finite position have none.
struct LocalBondOrder {
  std::vector<double> q6;
  std::vector<int> neighbours;
  std::vector<int> solid_bonds;
};

LocalBondOrder local_bond_order(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z, const std::vector<double>& radius,
                                const BondOrderOptions& options = {});

// True for the grains counted: centre at least wall_exclusion 2 r_i from
// the cylinder (circle centre (x, z) = (0, R)) and from both plates.
std::vector<bool> away_from_walls(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& z, const std::vector<double>& radius, double drum_radius,
                                  double thickness, double wall_exclusion = 1.0);

struct BondOrder {
  double mean_q6 = std::numeric_limits<double>::quiet_NaN();               // counted grains with neighbours
  double crystalline_fraction = std::numeric_limits<double>::quiet_NaN();  // of the counted grains
  long grains = 0;                                                         // counted
};

// The counted grains' mean q6 and crystalline fraction (NaN when none).
BondOrder bond_order(const LocalBondOrder& local, const std::vector<bool>& counted,
                     const BondOrderOptions& options = {});

// One drum frame: local_bond_order of all grains, counted away_from_walls.
BondOrder bond_order(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                     const std::vector<double>& radius, double drum_radius, double thickness,
                     const BondOrderOptions& options = {});

}  // namespace drumseg::analysis
