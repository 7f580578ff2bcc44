// Simulation: the state of the grains in the drum frame and the velocity
// Verlet step (half kick, drift, forces, half kick) with a fixed dt.
//
// The drum frame moves with z_vib = A sin(2 pi f t); integrating in it adds
// the inertial acceleration -z_vib'' = A (2 pi f)^2 sin(2 pi f t) to gravity,
// and keeps the walls at rest. Lab-frame quantities are z + z_vib and
// v_z + z_vib'. Contacts: grain-grain from a Verlet list (a half list whose
// rows are split into slabs along x; threads work on the slabs of one colour
// at a time and add forces straight into both grains of a pair, so each
// grain's force is summed in a fixed order and a run is bitwise
// reproducible for a given thread count, whichever team runs each chunk:
// set_team(), and however the passes over the grains are split among it:
// pass_split.h), grain-wall for the cylinder
// (wall.*, contact.wall_friction) and the two plates (plate.*,
// contact.plate_friction), each wall a partner of infinite mass and radius.
// Torques from the tangential forces, I = 2/5 m r^2; between grains they act
// at the middle of the overlap (levers r_i - d_n/2, r_j - d_n/2), so that a
// pair conserves angular momentum; on a wall at r_i. Systems of fewer than
// 1000 grains run on one thread whatever `threads` says.
//
// Inside, the grains are renumbered in the cell order of the neighbour grid
// (NeighborList::spatial_order) at a list rebuild once every
// sort_interval() steps, so that the force loop reads nearby memory. This is
// invisible outside: every accessor, save() and wall_contacts() give the
// grains in the order they were added (their ids), and the renumbering
// points are part of the state, so a restored run continues bitwise.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "config.h"
#include "contact.h"
#include "drum.h"
#include "grain_store.h"
#include "neighbor_list.h"
#include "pass_split.h"
#include "species.h"
#include "spin_barrier.h"
#include "team_chooser.h"
#include "wall_contact.h"

namespace drumseg::sim {

struct ContactBatch;
struct WallContactBatch;

// Everything that evolves, for checkpoints: restoring it continues a run
// bitwise identically.
struct DynamicState {
  long step = 0;
  double time = 0.0;
  bool vibrating = false;
  std::vector<int> species;
  std::vector<double> radius;  // empty: each grain of its species' diameter
  std::vector<Vec3> x, v, w, f, torque;
  std::vector<Vec3> wall_spring;  // 3 per grain, in WallId order
  NeighborList::State neighbors;  // grains numbered as in the arrays above
  // The inner numbering: inner slot k holds grain order[k] (empty: the
  // grains' own order), and the step of the last renumbering.
  std::vector<int> order;
  long sorted_step = 0;
};

class Simulation {
 public:
  // Validates the config (throws std::invalid_argument) and starts empty,
  // without vibration, at t = 0.
  explicit Simulation(const SimConfig& config, int threads = 1);

  // Appends grains at rest (drum frame), of radius radii[k] (empty: the
  // species' diameter / 2) and of the species' density; with `velocities`
  // (empty: at rest) moving.
  void add_grains(Species s, const std::vector<Vec3>& positions, const std::vector<double>& radii = {},
                  const std::vector<Vec3>& velocities = {});
  // Switches the vibration on and restarts the clock: t = 0, step = 0.
  void start_vibration();

  void step();
  void run(long steps);  // `steps` steps, faster on threads than as many step()s

  const SimConfig& config() const { return config_; }
  int size() const { return g_.size(); }
  long step_count() const { return step_; }
  double time() const { return time_; }
  bool vibrating() const { return vibrating_; }
  double drum_position() const;  // z_vib [m]
  double drum_velocity() const;  // z_vib' [m/s]
  double phase() const;          // psi = 2 pi f t mod 2 pi

  // Per grain, in the order the grains were added. The references stay
  // valid, but their contents are those of the call's time: call again
  // after a step.
  const std::vector<int>& species() const { return outside(g_.species, out_species_); }
  const std::vector<double>& radius() const { return outside(g_.radius, out_radius_); }
  const std::vector<double>& mass() const { return outside(g_.mass, out_mass_); }
  const std::vector<Vec3>& positions() const { return outside(g_.x, out_x_); }
  const std::vector<Vec3>& velocities() const { return outside(g_.v, out_v_); }  // drum frame
  const std::vector<Vec3>& angular_velocities() const { return outside(g_.w, out_w_); }
  const std::vector<Vec3>& forces() const { return outside(g_.f, out_f_); }
  // The list in the inner numbering (for counts and statistics).
  const NeighborList& neighbors() const { return nlist_; }
  // Steps between renumberings (0: never), and how many there were.
  long sort_interval() const { return sort_interval_; }
  void set_sort_interval(long steps) { sort_interval_ = steps; }
  long sorts() const { return sorts_; }

  // Kinetic energy (translation + rotation) in the drum frame [J].
  double kinetic_energy() const;
  // Elastic Hertz energy of all contacts (2/5 of 4/3 E* sqrt(R*) d^{5/2}) [J].
  double elastic_energy() const;
  // Gravitational energy m g z (meaningful without vibration) [J].
  double gravitational_energy() const;
  double rms_speed() const;

  // Cylinder contacts of the last force evaluation; recorded only for steps
  // after set_record_wall_contacts(true).
  void set_record_wall_contacts(bool on) { record_wall_ = on; }
  std::vector<WallContact> wall_contacts() const;

  DynamicState save() const;
  void restore(const DynamicState& s);

  // Threads that run each chunk of steps: 0 (the default) lets the chooser
  // decide per chunk (team_chooser.h: all of them, or one when another
  // process slows the team down); k > 0 fixes min(k, threads). The results
  // are the same bits either way.
  void set_team(int threads) { fixed_team_ = threads; }
  // How the team splits the passes over the grains (pass_split.h); it moves
  // by itself from the threads' timings, and changes no bit either.
  const PassSplit& pass_split() const { return pass_split_; }
  void set_pass_split(const PassSplit& split) { pass_split_ = split; }
  const TeamChooser& team_chooser() const { return chooser_; }

 private:
  SimConfig config_;
  int threads_;
  int fixed_team_ = 0;
  TeamChooser chooser_{1};
  PassSplit pass_split_;
  // Steps between two choices of team. Each chunk is a parallel region of
  // its own; beside a nice-19 busy process, 32-step chunks cost two threads
  // 40 % (the idle worker lets the neighbour in, and waking it takes long),
  // 256-step ones nothing measurable (bench/README.md).
  static constexpr long kStepsPerTeamChoice = 256;
  static constexpr long kStepsPerProbe = 4;
  DrumGeometry drum_;
  // Each contact's constants are these scaled by its R* and m* (contact.h).
  std::array<ContactMaterial, 4> pair_;  // [species_i * 2 + species_j]
  std::array<ContactMaterial, 4> wall_;  // [rim light, rim heavy, plate light, plate heavy]
  std::array<double, 2> species_radius_, species_density_;

  long step_ = 0;
  double time_ = 0.0;
  bool vibrating_ = false;
  bool record_wall_ = false;

  GrainStore g_;  // in the inner numbering
  NeighborList nlist_;

  // The inner numbering: slot k holds grain order_[k]; grain g is in slot slot_[g].
  std::vector<int> order_, slot_;
  bool renumbered_ = false;  // order_ is not the identity
  long sort_interval_ = 1000;
  long sorted_step_ = 0;
  long sorts_ = 0;
  long version_ = 0;  // bumped whenever the per-grain arrays may change
  // A per-grain array in the grains' own order, refreshed when stale.
  template <class T>
  struct Outside {
    std::vector<T> data;
    long version = -1;
  };
  mutable Outside<int> out_species_;
  mutable Outside<double> out_radius_, out_mass_;
  mutable Outside<Vec3> out_x_, out_v_, out_w_, out_f_, out_torque_;
  template <class T>
  const std::vector<T>& outside(const std::vector<T>& inner, Outside<T>& out) const {
    if (!renumbered_) return inner;
    if (out.version != version_) {
      out.data.resize(inner.size());
      for (size_t k = 0; k < inner.size(); ++k) out.data[order_[k]] = inner[k];
      out.version = version_;
    }
    return out.data;
  }
  // Renumbers the grains in the list grid's cell order (between the wall
  // pass and a list build, in a step).
  void sort_grains();

  // Threads used for the current size: small systems run serially, as a
  // step of a few hundred grains is shorter than the threads' barriers.
  int active_threads() const { return size() < kMinGrainsPerThread * 2 ? 1 : threads_; }
  static constexpr int kMinGrainsPerThread = 500;
  // Slabs of the neighbour list: two per thread, so that each thread works
  // on one slab of each colour.
  int slab_count() const { return active_threads() == 1 ? 1 : 2 * active_threads(); }
  double gravity_z(double t) const;  // effective gravity in the drum frame at time t
  // A thread's largest squared move since the list build and room for its
  // grains at a wall, in a cache line of its own.
  struct alignas(64) ThreadScratch {
    double moved = 0.0;
    std::vector<int> at_wall;
    double pass_seconds = 0.0;  // on its passes over the grains (teams of two or more)
    long pass_grain_steps = 0;
  };
  // Forces and torques at the current state, by the threads of the enclosing
  // team (all call it; `scratch` has a slot per thread), with gravity gz. In a
  // step (`in_step`) also the first half kick and the drift before and the
  // second half kick after, and the tangential springs advance by dt;
  // without (the set-up evaluations of add_grains and start_vibration) every
  // spring is left as it is, since no time passes.
  void evaluate_in_team(bool in_step, double gz, ThreadScratch* scratch, SpinBarrier& barrier);
  void evaluate_at_rest();  // the set-up evaluation, on its own team
  void run_on_team(long steps, int team);  // `steps` steps on `team` threads
  // Grain-pair forces of the rows of `rows`, added to both grains of each
  // pair; with `advance` the springs step on.
  void add_pair_forces(std::span<const int> rows, bool advance);
  // Grain i's wall contacts into the batch (with `advance`, springs of the
  // walls it does not touch zeroed).
  void gather_wall_contacts(int i, WallContactBatch& batch, bool advance);
  // Evaluates the batch and adds its forces and torques (with `advance`,
  // the springs step on); empties it.
  void add_wall_forces(WallContactBatch& batch, bool advance);
};

}  // namespace drumseg::sim
