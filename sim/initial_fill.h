// Initial state of the paper (Section 2): light grains poured first at the
// bottom, heavy grains on top (the reverse Brazil-nut state, RBNE), settled
// under gravity without vibration. Each grain's diameter is drawn from its
// species' distribution (*.diameter_spread) with the seed.
//
// fill.method = pour (the paper's "randomly poured"): each batch is placed
// by random sequential addition at non-overlapping random points in all
// three coordinates of a layer five diameters deep above the highest grain,
// with random velocities of up to 5 cm/s per component; it falls for 80 ms
// and the next batch goes in above it. Independent seeds give independent
// beds.
//
// fill.method = lattice (the fill of the first runs): grains are placed at the lowest free sites of a loose hexagonal
// lattice filling the drum (free: no overlap with any grain already there),
// with a small random jitter from the seed; the batch falls for a while and
// the next batch goes into the sites freed above it, until every grain of the
// species is in. When no lattice site is free (a nearly full drum), random
// clear points are tried instead. After both species, the bed settles until the rms speed is
// below run.settle_velocity (or run.settle_max_time has passed).
#pragma once

#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulation.h"

namespace drumseg::sim {

// Lattice sites for grains of diameter d in the drum, in ascending z (then x,
// then y). Spacing `spacing` >= d in the x-z plane, layers in y spaced >= d.
std::vector<Vec3> lattice_sites(const DrumGeometry& drum, double diameter, double spacing);

// Random sequential addition of grains of `radii` (in order, until one
// finds no room) in the part of the slab z_lo < z < z_hi inside the drum;
// the points are clear of each other, not of grains already in the drum.
std::vector<Vec3> random_pour_sites(const DrumGeometry& drum, double z_lo, double z_hi,
                                    const std::vector<double>& radii, std::mt19937_64& rng);

struct FillReport {
  double settle_time;  // [s] simulated, pouring and settling
  double rms_speed;    // [m/s] at the end
  bool settled;        // rms_speed < settle_velocity
  int batches;
};

// A drum that cannot take the grains asked for; grains_in went in.
struct DrumOverfull : std::invalid_argument {
  DrumOverfull(const std::string& what, int in) : std::invalid_argument(what), grains_in(in) {}
  int grains_in;
};

// Pours config.light.count light and then config.heavy.count heavy grains
// into an empty simulation and settles them. `progress` (may be empty) gets
// a line of text now and then. A drum too small for the counts throws
// DrumOverfull: when 25 pour batches of 80 ms have each fitted under
// 1 % of a species' grains (a bed up to the top takes a few a batch, without end).
FillReport pour_and_settle(Simulation& sim, const std::function<void(const std::string&)>& progress = {});

// Filling to a target filling fraction: chooses the number of
// grains, 1:1 light:heavy, so that the settled bed's Phi — as given by
// `measure` (analysis::measured_filling in the app) — is within `tolerance`
// of `target`. The first guess takes a bed packing fraction of 0.56 (what
// 1200 + 1200 grains of 4 mm give, reference/parameters.md); further
// attempts follow sim/fill_count_search.h (a pour that cannot take N counts
// as above, and sets the next N from the grains that went in).
// When two adjacent counts straddle the target (Phi(N) jumps there: near
// the top of the drum one pair more can lift the highest wall grain by a
// layer) the closer of the two beds is returned with reached = false.
// Throws std::runtime_error after `max_attempts`.
struct TargetFill {
  Simulation sim;        // settled, not vibrating
  int count_per_species;
  double measured_Phi;
  int attempts;
  FillReport fill;
  bool reached = true;   // false: the target lies in a jump of Phi(N); the closest bed is kept
};
// The search every command runs (simulate, export), so that both fill the
// same bed from the same config.
inline constexpr double kTargetFillTolerance = 0.02;  // |Phi measured - target|
inline constexpr int kTargetFillAttempts = 10;
TargetFill fill_to_target(const SimConfig& config, int threads, double target, double tolerance,
                          const std::function<double(const Simulation&)>& measure,
                          int max_attempts = kTargetFillAttempts,
                          const std::function<void(const std::string&)>& progress = {});

}  // namespace drumseg::sim
