#include "simulation.h"
#include "theory/number_text.h"

#include "contact_batch.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace drumseg::sim {

namespace {
Box drum_box(const SimConfig& c) {
  return {Vec3(-c.drum_radius, 0.0, 0.0), Vec3(c.drum_radius, c.drum_thickness, 2.0 * c.drum_radius)};
}
}  // namespace

Simulation::Simulation(const SimConfig& config, int threads)
    : config_((validate(config), config)),
      threads_(threads),
      drum_{config.drum_radius, config.drum_thickness},
      nlist_(drum_box(config), config.largest_diameter(), config.skin) {
  if (threads < 1 || threads > 1024)
    theory::throw_out_of_range("threads", threads, "[1, 1024]");
  const std::array<const SpeciesConfig*, 2> sp{&config_.light, &config_.heavy};
  for (int a = 0; a < 2; ++a) {
    species_radius_[a] = sp[a]->diameter / 2.0;
    species_density_[a] = sp[a]->density;
  }
  const bool limit = config_.limit_damping != 0;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b)
      pair_[a * 2 + b] = contact_material(sp[a]->material, sp[b]->material, config_.restitution, config_.friction,
                                          config_.tangential, limit);
    wall_[a] = contact_material(sp[a]->material, config_.wall, config_.grain_wall_restitution(),
                                config_.grain_wall_friction(), config_.tangential, limit);
    wall_[2 + a] = contact_material(sp[a]->material, config_.plate_material(), config_.grain_plate_restitution(),
                                    config_.grain_plate_friction(), config_.tangential, limit);
  }
}

void Simulation::add_grains(Species s, const std::vector<Vec3>& positions, const std::vector<double>& radii,
                            const std::vector<Vec3>& velocities) {
  if ((!radii.empty() && radii.size() != positions.size()) ||
      (!velocities.empty() && velocities.size() != positions.size()))
    throw std::invalid_argument("add_grains: positions, radii and velocities differ in length");
  const double largest = config_.largest_diameter() / 2.0;
  for (size_t k = 0; k < positions.size(); ++k) {
    const double r = radii.empty() ? species_radius_[s] : radii[k];
    if (!(r > 0.0 && r <= largest * (1.0 + 1e-12)))
      theory::throw_out_of_range("add_grains: radius", r, "(0, " + theory::number_text(largest) +
                                 "] m (the largest diameter the config allows / 2)");
    order_.push_back(size());
    slot_.push_back(size());
    g_.append(s, r, species_density_[s], positions[k], velocities.empty() ? Vec3::Zero() : velocities[k],
              Vec3::Zero());
  }
  evaluate_at_rest();
}

void Simulation::start_vibration() {
  vibrating_ = true;
  time_ = 0.0;
  step_ = 0;
  sorted_step_ = 0;  // steps count from the start of the vibration, the renumbering too
  evaluate_at_rest();
}

double Simulation::drum_position() const {
  return vibrating_ ? config_.amplitude() * std::sin(config_.omega() * time_) : 0.0;
}
double Simulation::drum_velocity() const {
  return vibrating_ ? config_.amplitude() * config_.omega() * std::cos(config_.omega() * time_) : 0.0;
}
double Simulation::phase() const {
  const double p = std::fmod(config_.omega() * time_, 2.0 * std::numbers::pi);
  return p < 0.0 ? p + 2.0 * std::numbers::pi : p;
}
double Simulation::gravity_z(double t) const {
  const double w = config_.omega();
  return -config_.g + (vibrating_ ? config_.amplitude() * w * w * std::sin(w * t) : 0.0);
}

void Simulation::step() { run(1); }

// The steps go in chunks of kStepsPerTeamChoice (kStepsPerProbe when the
// chooser is timing a team), each on the team that the chooser
// (team_chooser.h) or set_team() gives it: the work is split for
// all active_threads() whichever team runs it, so the bits do not depend on
// the choice.
void Simulation::run(long steps) {
  const int nt = active_threads();
  if (chooser_.team() != nt) chooser_ = TeamChooser(nt);
  for (long done = 0; done < steps;) {
    const bool choose = nt > 1 && fixed_team_ == 0;
    const int team = nt == 1 ? 1 : fixed_team_ > 0 ? std::min(fixed_team_, nt) : chooser_.next();
    const long chunk = std::min(steps - done, choose && chooser_.measuring() ? kStepsPerProbe : kStepsPerTeamChoice);
    const auto t0 = std::chrono::steady_clock::now();
    run_on_team(chunk, team);
    if (choose)
      chooser_.record(team, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                                static_cast<double>(chunk));
    done += chunk;
  }
}

// All steps of a chunk in one parallel region: a fork and a join cost more
// than a barrier, and the steps need three barriers each (after the drift,
// after each pair colour). Each step's clock is worked out by every thread,
// so that no thread reads what another writes without a barrier between.
void Simulation::run_on_team(long steps, int team) {
  std::vector<ThreadScratch> scratch(team);
  SpinBarrier barrier;
  const long step0 = step_;
  const double time0 = time_;
#pragma omp parallel num_threads(team) if (team > 1)
  {
    double t = time0;
    for (long k = 1; k <= steps; ++k) {
      const long step = step0 + k;
      t = vibrating_ ? static_cast<double>(step) * config_.dt : t + config_.dt;
#pragma omp masked
      {
        step_ = step;
        time_ = t;
        ++version_;
      }
      evaluate_in_team(true, gravity_z(t), scratch.data(), barrier);
    }
  }
  if (team > 1) {
    std::vector<double> seconds(team);
    std::vector<long> grain_steps(team);
    for (int k = 0; k < team; ++k) seconds[k] = scratch[k].pass_seconds, grain_steps[k] = scratch[k].pass_grain_steps;
    pass_split_.add(team, seconds, grain_steps);
  }
}

void Simulation::evaluate_at_rest() {
  ++version_;
  const int nt = active_threads();
  std::vector<ThreadScratch> scratch(nt);
  SpinBarrier barrier;
#pragma omp parallel num_threads(nt) if (nt > 1)
  evaluate_in_team(false, gravity_z(time_), scratch.data(), barrier);
}

// One pass per grain (first half kick, drift, gravity and walls), the
// neighbour list if a grain has moved too far, the grain pairs slab colour
// by colour, and the second half kick. Grain i's force is summed in a fixed
// order: gravity, the three walls, then its pairs in the order of their rows.
// The half kick and the next step's first pass need no barrier between them:
// both give grain i to the same thread (pass_split_ moves only between regions).
void Simulation::evaluate_in_team(bool in_step, double gz, ThreadScratch* scratch, SpinBarrier& barrier) {
  const int t = omp_get_thread_num(), team = omp_get_num_threads();
  const int n = size(), slabs = slab_count();
  const auto [first, last] = pass_split_.range(t, team, n);  // this thread's grains in both passes
  const bool timed = in_step && team > 1;
  using Clock = std::chrono::steady_clock;
  auto pass_started = timed ? Clock::now() : Clock::time_point{};
  const double dt = config_.dt, half = 0.5 * dt;
  const std::vector<Vec3>& x_ref = nlist_.reference_positions();
  const bool listed = !nlist_.stale() && static_cast<int>(x_ref.size()) == n && nlist_.slabs() == slabs;
  {
    // No call in the pass, so that its pointers and running maximum stay in
    // registers: the grains at a wall are listed, and their wall forces added
    // after it (after gravity, as before).
    std::vector<int>& at_wall = scratch[t].at_wall;
    if (static_cast<int>(at_wall.size()) < n) at_wall.resize(n);
    int* wall_list = at_wall.data();
    int at = 0;
    Vec3 *x = g_.x.data(), *v = g_.v.data(), *w = g_.w.data(), *f = g_.f.data(), *torque = g_.torque.data();
    Vec3* wall_spring = g_.wall_spring.data();
    const Vec3* ref = x_ref.data();
    const double *inv_mass = g_.inv_mass.data(), *inv_inertia = g_.inv_inertia.data(), *mass = g_.mass.data();
    const double* radius = g_.radius.data();
    double *wall_fn = g_.wall_fn.data(), *wall_ftau = g_.wall_ftau.data(), *wall_slip = g_.wall_slip.data();
    char* wall_sliding = g_.wall_sliding.data();
    const DrumGeometry drum = drum_;
    double move2 = 0.0;
    for (int i = first; i < last; ++i) {
      if (in_step) {
        v[i] += half * inv_mass[i] * f[i];
        w[i] += half * inv_inertia[i] * torque[i];
        x[i] += dt * v[i];
      }
      if (listed) move2 = std::max(move2, (x[i] - ref[i]).squaredNorm());
      f[i] = Vec3(0.0, 0.0, mass[i] * gz);
      torque[i].setZero();
      wall_fn[i] = wall_ftau[i] = wall_slip[i] = 0.0;
      wall_sliding[i] = 0;
      const bool touches = drum.touches_wall(x[i], radius[i]);
      wall_list[at] = i;
      at += touches;
      if (!touches && in_step)  // most grains: no square root
        for (int k = 0; k < kWallCount; ++k) wall_spring[3 * i + k].setZero();
    }
    WallContactBatch walls;
    for (int k = 0; k < at; ++k) {
      gather_wall_contacts(wall_list[k], walls, in_step);
      if (walls.full()) add_wall_forces(walls, in_step);
    }
    add_wall_forces(walls, in_step);
    scratch[t].moved = move2;
  }
  if (timed) scratch[t].pass_seconds += std::chrono::duration<double>(Clock::now() - pass_started).count();
  barrier.wait(team);
  double most = 0.0;
  for (int s = 0; s < team; ++s) most = std::max(most, scratch[s].moved);
  if (!listed || most > nlist_.rebuild_distance2()) {
#pragma omp single
    {
      // (A last renumbering "after" this step comes from a state saved before
      // start_vibration restarted the steps: renumber now.)
      const bool due = step_ - sorted_step_ >= sort_interval_ || step_ < sorted_step_;
      if (in_step && sort_interval_ > 0 && due) sort_grains();
    }
    nlist_.build_in_team(g_.x, g_.radius, slabs);
  }

  // Slabs of one colour (parity) touch disjoint grains (neighbor_list.h).
  for (int colour = 0; colour < std::min(slabs, 2); ++colour) {
    for (int s = 2 * t + colour; s < slabs; s += 2 * team) add_pair_forces(nlist_.slab_grains(s), in_step);
    barrier.wait(team);
  }
  if (in_step) {  // second half kick of velocity Verlet
    if (timed) pass_started = Clock::now();
    for (int i = first; i < last; ++i) {
      g_.v[i] += half * g_.inv_mass[i] * g_.f[i];
      g_.w[i] += half * g_.inv_inertia[i] * g_.torque[i];
    }
    if (timed) {
      scratch[t].pass_seconds += std::chrono::duration<double>(Clock::now() - pass_started).count();
      scratch[t].pass_grain_steps += last - first;
    }
  }
}

// Pairs in contact go into a batch (contact_batch.h); a batch is evaluated
// and its forces added before the next pairs are gathered. A set-up
// evaluation (no `advance`) leaves every spring as it is.
//
// The rows go as runs of consecutive rows, each run's entries one stretch of
// the list, in chunks that fit the batch. A chunk's first loop writes every
// entry at the batch's end and moves the end on only for a touching pair: no
// branch on the pair's distance, which a predictor cannot learn once the
// list has more entries than it remembers (drum-20k in bench/README.md).
// The second loop gathers the touching pairs.
void Simulation::add_pair_forces(std::span<const int> rows, bool advance) {
  const Vec3 *x = g_.x.data(), *v = g_.v.data(), *w = g_.w.data();
  const double *radius = g_.radius.data(), *mass = g_.mass.data(), *inv_inertia = g_.inv_inertia.data();
  const int* species = g_.species.data();
  const double mu_r = config_.rolling_friction;
  const int *offset = nlist_.offsets(), *partner = nlist_.partners(), *row_of = nlist_.rows_of();
  Vec3* springs = nlist_.springs();
  ContactBatch batch;
  auto flush = [&] {
    batch.evaluate(pair_.data(), advance ? config_.dt : 0.0, mu_r, config_.dt);
    Vec3 *f = g_.f.data(), *torque = g_.torque.data();
    for (int q = 0; q < batch.count; ++q) {
      const int i = batch.i[q], j = batch.j[q];
      const Vec3 fq(batch.fx[q], batch.fy[q], batch.fz[q]), tq(batch.tx[q], batch.ty[q], batch.tz[q]);
      f[i] += fq;
      f[j] -= fq;
      torque[i] -= batch.li[q] * tq;
      torque[j] -= batch.lj[q] * tq;
      if (advance) springs[batch.entry[q]] = Vec3(batch.sx[q], batch.sy[q], batch.sz[q]);
    }
    if (mu_r > 0.0)  // after the tangential torques: each grain's sum in a fixed order
      for (int q = 0; q < batch.count; ++q) {
        const Vec3 m(batch.rx[q], batch.ry[q], batch.rz[q]);
        torque[batch.i[q]] += m;
        torque[batch.j[q]] -= m;
      }
    batch.count = 0;
  };
  // Evaluated once this full: the law's loop runs on at least 96 pairs.
  constexpr int kEvaluateAt = ContactBatch::kSize - 32;
  auto add_stretch = [&](int k, int end) {
    while (k < end) {
      const int q0 = batch.count, chunk_begin = k, chunk_end = std::min(end, k + (ContactBatch::kSize - q0));
      int q = q0;
      for (; k < chunk_end; ++k) {
        const int i = row_of[k], j = partner[k];
        const Vec3 d = x[i] - x[j];
        const double cut = radius[i] + radius[j];
        batch.entry[q] = k;
        q += d.squaredNorm() < cut * cut;
      }
      for (int r = q0; r < q; ++r) {
        const int e = batch.entry[r], i = row_of[e], j = partner[e];
        const Vec3 d = x[i] - x[j], dv = v[i] - v[j], &wi = w[i], &wj = w[j], &s = springs[e];
        batch.i[r] = i, batch.j[r] = j, batch.pair[r] = species[i] * 2 + species[j];
        batch.dx[r] = d.x(), batch.dy[r] = d.y(), batch.dz[r] = d.z(), batch.ri[r] = radius[i], batch.rj[r] = radius[j];
        batch.mi[r] = mass[i], batch.mj[r] = mass[j];
        batch.dvx[r] = dv.x(), batch.dvy[r] = dv.y(), batch.dvz[r] = dv.z();
        batch.wix[r] = wi.x(), batch.wiy[r] = wi.y(), batch.wiz[r] = wi.z();
        batch.wjx[r] = wj.x(), batch.wjy[r] = wj.y(), batch.wjz[r] = wj.z();
        batch.sx[r] = s.x(), batch.sy[r] = s.y(), batch.sz[r] = s.z();
      }
      if (mu_r > 0.0)
        for (int r = q0; r < q; ++r) batch.inv_ii[r] = inv_inertia[batch.i[r]], batch.inv_ij[r] = inv_inertia[batch.j[r]];
      // Pairs apart lose their springs; the touching ones get theirs back from the batch.
      if (advance) std::fill(springs + chunk_begin, springs + chunk_end, Vec3::Zero());
      batch.count = q;
      if (batch.count > kEvaluateAt) flush();
    }
  };
  for (size_t a = 0; a < rows.size();) {
    size_t b = a + 1;
    while (b < rows.size() && rows[b] == rows[b - 1] + 1) ++b;
    add_stretch(offset[rows[a]], offset[rows[b - 1] + 1]);
    a = b;
  }
  flush();
}

void Simulation::gather_wall_contacts(int i, WallContactBatch& batch, bool advance) {
  const double r = g_.radius[i];
  const Vec3 xi = g_.x[i];
  Vec3 nrm = Vec3::Zero();
  auto add = [&](int wall, double overlap) {
    Vec3& spring = g_.wall_spring[3 * i + wall];
    if (overlap <= 0.0) {
      if (advance) spring.setZero();
      return;
    }
    const Vec3 v_rel = g_.v[i] - r * g_.w[i].cross(nrm);
    const int q = batch.count++;
    batch.grain[q] = i, batch.wall[q] = wall, batch.pair[q] = (wall == kCylinder ? 0 : 2) + g_.species[i];
    batch.nx[q] = nrm.x(), batch.ny[q] = nrm.y(), batch.nz[q] = nrm.z(), batch.overlap[q] = overlap;
    batch.radius[q] = r, batch.mass[q] = g_.mass[i];
    batch.vx[q] = v_rel.x(), batch.vy[q] = v_rel.y(), batch.vz[q] = v_rel.z();
    batch.sx[q] = spring.x(), batch.sy[q] = spring.y(), batch.sz[q] = spring.z();
    if (config_.rolling_friction > 0.0)
      batch.wx[q] = g_.w[i].x(), batch.wy[q] = g_.w[i].y(), batch.wz[q] = g_.w[i].z(), batch.inv_i[q] = g_.inv_inertia[i];
  };
  add(kCylinder, drum_.cylinder_overlap(xi, r, nrm));
  add(kFrontPlate, drum_.front_overlap(xi, r, nrm));
  add(kBackPlate, drum_.back_overlap(xi, r, nrm));
}

void Simulation::add_wall_forces(WallContactBatch& batch, bool advance) {
  const double mu_r = config_.rolling_friction;
  batch.evaluate(wall_.data(), advance ? config_.dt : 0.0, mu_r, config_.dt);
  for (int q = 0; q < batch.count; ++q) {
    const int i = batch.grain[q], wall = batch.wall[q];
    const Vec3 nrm(batch.nx[q], batch.ny[q], batch.nz[q]), ft(batch.tx[q], batch.ty[q], batch.tz[q]);
    g_.f[i] += Vec3(batch.fx[q], batch.fy[q], batch.fz[q]);
    g_.torque[i] -= g_.radius[i] * nrm.cross(ft);
    if (mu_r > 0.0) g_.torque[i] += Vec3(batch.rx[q], batch.ry[q], batch.rz[q]);
    if (advance) g_.wall_spring[3 * i + wall] = Vec3(batch.sx[q], batch.sy[q], batch.sz[q]);
    if (wall == kCylinder && record_wall_) {
      // CCW tangent (cos theta, 0, sin theta) = (n_z, 0, -n_x) with n inward.
      g_.wall_fn[i] = batch.fn[q];
      g_.wall_ftau[i] = ft.x() * nrm.z() - ft.z() * nrm.x();
      g_.wall_slip[i] = batch.vx[q] * nrm.z() - batch.vz[q] * nrm.x();  // the wall is still in the drum frame
      const double cap = wall_[batch.pair[q]].mu * std::max(batch.fn[q], 0.0);
      g_.wall_sliding[i] = cap > 0.0 && ft.squaredNorm() >= (1.0 - 1e-9) * cap * cap;
    }
  }
  batch.count = 0;
}

void Simulation::sort_grains() {
  const int n = size();
  const std::vector<int> from = nlist_.spatial_order(g_.x);  // new slot k takes old slot from[k]
  std::vector<int> to(n);                                  // old slot -> new slot
  for (int k = 0; k < n; ++k) to[from[k]] = k;
  g_.permute(from);
  {
    const std::vector<int> old = order_;
    for (int k = 0; k < n; ++k) order_[k] = old[from[k]];
  }
  renumbered_ = false;
  for (int k = 0; k < n; ++k) {
    slot_[order_[k]] = k;
    renumbered_ = renumbered_ || order_[k] != k;
  }
  // Stale in the new numbering; the build that follows keeps its springs.
  nlist_.restore(NeighborList::renumbered(nlist_.save(), to), slab_count());
  sorted_step_ = step_;
  ++sorts_;
  ++version_;
}

std::vector<WallContact> Simulation::wall_contacts() const {
  std::vector<WallContact> out;
  for (const int i : slot_)  // in the grains' own order
    if (g_.wall_fn[i] != 0.0 || g_.wall_ftau[i] != 0.0)
      out.push_back({order_[i], drum_.wall_angle(g_.x[i]), g_.wall_fn[i], g_.wall_ftau[i], g_.wall_slip[i],
                     g_.wall_sliding[i] != 0});
  return out;
}

// The sums run over the grains in their own order, whatever the inner one.
double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (const int i : slot_)
    e += 0.5 * g_.mass[i] * g_.v[i].squaredNorm() + 0.5 / g_.inv_inertia[i] * g_.w[i].squaredNorm();
  return e;
}

double Simulation::rms_speed() const {
  if (size() == 0) return 0.0;
  double s = 0.0;
  for (const int i : slot_) s += g_.v[i].squaredNorm();
  return std::sqrt(s / size());
}

double Simulation::gravitational_energy() const {
  double e = 0.0;
  for (const int i : slot_) e += g_.mass[i] * config_.g * g_.x[i].z();
  return e;
}

double Simulation::elastic_energy() const {
  double e = 0.0;
  auto hertz_energy = [](const ContactMaterial& k, double r_star, double d) {
    return 0.4 * k.hertz_unit * std::sqrt(r_star) * d * d * std::sqrt(d);
  };
  for (const int i : slot_) {
    for (int k = nlist_.row_begin(i); k < nlist_.row_end(i); ++k) {
      const int j = nlist_.partner(k);
      const double d = g_.radius[i] + g_.radius[j] - (g_.x[i] - g_.x[j]).norm();
      if (d > 0.0) e += hertz_energy(pair_[g_.species[i] * 2 + g_.species[j]], reduced(g_.radius[i], g_.radius[j]), d);
    }
    Vec3 nrm;
    const double rim = drum_.cylinder_overlap(g_.x[i], g_.radius[i], nrm);
    if (rim > 0.0) e += hertz_energy(wall_[g_.species[i]], g_.radius[i], rim);
    for (double d : {drum_.front_overlap(g_.x[i], g_.radius[i], nrm), drum_.back_overlap(g_.x[i], g_.radius[i], nrm)})
      if (d > 0.0) e += hertz_energy(wall_[2 + g_.species[i]], g_.radius[i], d);
  }
  return e;
}

DynamicState Simulation::save() const {
  DynamicState s;
  s.step = step_;
  s.time = time_;
  s.vibrating = vibrating_;
  s.species = species();
  s.radius = radius();
  s.x = positions();
  s.v = velocities();
  s.w = angular_velocities();
  s.f = forces();
  s.torque = outside(g_.torque, out_torque_);
  s.neighbors = nlist_.save();
  s.wall_spring.resize(g_.wall_spring.size());
  for (int k = 0; k < size(); ++k)
    for (int m = 0; m < kWallCount; ++m) s.wall_spring[kWallCount * order_[k] + m] = g_.wall_spring[kWallCount * k + m];
  if (renumbered_) {
    s.neighbors = NeighborList::renumbered(s.neighbors, order_);
    s.order = order_;
  }
  s.sorted_step = sorted_step_;
  return s;
}

void Simulation::restore(const DynamicState& s) {
  const size_t n = s.x.size();
  if (s.species.size() != n || (!s.radius.empty() && s.radius.size() != n) || s.v.size() != n || s.w.size() != n || s.f.size() != n || s.torque.size() != n ||
      s.wall_spring.size() != kWallCount * n)
    throw std::invalid_argument("checkpoint: inconsistent array sizes");
  std::vector<int> order(n), slot(n, -1);
  for (size_t k = 0; k < n; ++k) order[k] = static_cast<int>(k);
  if (!s.order.empty()) {
    if (s.order.size() != n) throw std::invalid_argument("checkpoint: the grain order does not match the grains");
    order = s.order;
  }
  for (size_t k = 0; k < n; ++k) {
    const int g = order[k];
    if (g < 0 || static_cast<size_t>(g) >= n || slot[g] >= 0)
      throw std::invalid_argument("checkpoint: the grain order is not a permutation");
    slot[g] = static_cast<int>(k);
  }
  const long interval = sort_interval_;
  const int team = fixed_team_;
  *this = Simulation(config_, threads_);
  sort_interval_ = interval;  // settings, not state: they outlive a restore
  fixed_team_ = team;
  for (size_t k = 0; k < n; ++k) {
    const int g = order[k], sp = s.species[g];
    if (sp != kLight && sp != kHeavy) throw std::invalid_argument("checkpoint: bad species");
    const double r = s.radius.empty() ? species_radius_[sp] : s.radius[g];
    if (!(r > 0.0 && r <= config_.largest_diameter() / 2.0 * (1.0 + 1e-12)))
      theory::throw_out_of_range("checkpoint: a grain radius", r, "(0, the config's largest diameter / 2] m");
    g_.append(sp, r, species_density_[sp], s.x[g], s.v[g], s.w[g]);
    g_.f.back() = s.f[g];
    g_.torque.back() = s.torque[g];
    for (int m = 0; m < kWallCount; ++m) g_.wall_spring[kWallCount * k + m] = s.wall_spring[kWallCount * g + m];
  }
  step_ = s.step;
  time_ = s.time;
  vibrating_ = s.vibrating;
  order_ = std::move(order);
  slot_ = std::move(slot);
  renumbered_ = false;
  for (size_t k = 0; k < n; ++k) renumbered_ = renumbered_ || order_[k] != static_cast<int>(k);
  sorted_step_ = s.sorted_step;
  nlist_.restore(renumbered_ ? NeighborList::renumbered(s.neighbors, slot_) : s.neighbors, slab_count());
}

}  // namespace drumseg::sim
