#include "initial_fill.h"
#include "theory/number_text.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <cmath>
#include <random>
#include <sstream>
#include <numbers>
#include <stdexcept>

#include "fill_count_search.h"
#include "theory/geometry.h"

namespace drumseg::sim {

std::vector<Vec3> lattice_sites(const DrumGeometry& drum, double diameter, double spacing) {
  const double r = diameter / 2.0;
  const double gap = 1e-3 * diameter;  // keeps sites off the walls
  // Layers in y may be closer than d because alternate layers are shifted by
  // half a spacing in x: neighbours in adjacent layers are then
  // sqrt(dy^2 + spacing^2/4) >= d apart.
  const double span = drum.thickness - diameter - 2 * gap;
  const double min_dy = std::sqrt(std::max(0.0, diameter * diameter - spacing * spacing / 4.0));
  const int ny = min_dy > 0.0 ? std::max(1, static_cast<int>(span / min_dy) + 1) : 1;
  const double dy = ny > 1 ? span / (ny - 1) : 0.0;
  const double row = spacing * std::sqrt(3.0) / 2.0;
  if (ny > 1 && dy * dy + row * row < diameter * diameter)
    throw std::invalid_argument("lattice_sites: spacing too small for the drum thickness");
  std::vector<Vec3> sites;
  for (int k = 0; k < ny; ++k) {
    const double y = ny > 1 ? r + gap + k * dy : drum.thickness / 2.0;
    const double shift = (k % 2) * spacing / 2.0;
    for (int iz = 0;; ++iz) {
      const double z = r + gap + iz * row;
      if (z > 2.0 * drum.radius - r) break;
      const double offset = shift + (iz % 2) * spacing / 2.0;
      const int nx = static_cast<int>(drum.radius / spacing) + 2;
      for (int ix = -nx; ix <= nx; ++ix) {
        const Vec3 p(ix * spacing + offset, y, z);
        const double rho = std::hypot(p.x(), p.z() - drum.radius);
        if (rho + r + gap <= drum.radius) sites.push_back(p);
      }
    }
  }
  std::sort(sites.begin(), sites.end(), [](const Vec3& a, const Vec3& b) {
    if (a.z() != b.z()) return a.z() < b.z();
    if (a.x() != b.x()) return a.x() < b.x();
    return a.y() < b.y();
  });
  return sites;
}

namespace {

constexpr int kSparseBatches = 25;
constexpr double kPourSpeed = 0.05;  // [m/s] largest initial speed of a poured grain, per component

// Whether a grain centred at p with clearance/2 of room is clear of every grain.
bool clear_of_grains(const Vec3& p, const Simulation& sim, double clearance) {
  const auto& x = sim.positions();
  const auto& rad = sim.radius();
  for (size_t i = 0; i < x.size(); ++i) {
    const double c = clearance / 2.0 + rad[i];
    if ((x[i] - p).squaredNorm() < c * c) return false;
  }
  return true;
}

// The lowest `count` sites at least `clearance` away from every grain.
std::vector<Vec3> free_sites(const std::vector<Vec3>& sites, const Simulation& sim, double clearance,
                             int count) {
  std::vector<Vec3> out;
  for (const auto& s : sites) {
    if (static_cast<int>(out.size()) == count) break;
    if (clear_of_grains(s, sim, clearance)) out.push_back(s);
  }
  return out;
}

// When no lattice site is free (a nearly full drum: the bed's surface blocks
// the lattice rows above it), the lowest of `trials` random points that are
// clear of every grain and of each other.
std::vector<Vec3> random_free_sites(const DrumGeometry& drum, const Simulation& sim, double diameter,
                                    double clearance, int count, std::mt19937_64& rng, int trials = 20000) {
  const double r = diameter / 2.0, gap = 1e-3 * diameter;
  std::uniform_real_distribution<double> ux(-drum.radius + r, drum.radius - r), uz(r, 2 * drum.radius - r),
      uy(r + gap, drum.thickness - r - gap);
  std::vector<Vec3> candidates;
  for (int k = 0; k < trials; ++k) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    if (std::hypot(p.x(), p.z() - drum.radius) + r + gap <= drum.radius) candidates.push_back(p);
  }
  std::sort(candidates.begin(), candidates.end(), [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
  std::vector<Vec3> out;
  for (const auto& p : candidates) {
    if (static_cast<int>(out.size()) == count) break;
    const bool apart = std::all_of(out.begin(), out.end(),
                                   [&](const Vec3& q) { return (q - p).squaredNorm() >= clearance * clearance; });
    if (apart && clear_of_grains(p, sim, clearance)) out.push_back(p);
  }
  return out;
}

// Each grain's radius, drawn from the species' uniform distribution (none
// drawn for a monodisperse species, so that such fills stay as they were).
std::vector<double> grain_radii(const SpeciesConfig& sc, std::mt19937_64& rng) {
  std::vector<double> r(sc.count, sc.diameter / 2.0);
  if (sc.diameter_spread > 0.0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (double& v : r) v *= 1.0 + sc.diameter_spread * u(rng);
  }
  return r;
}

// The top of the highest grain, max(z + r) (0 in an empty drum).
double bed_top(const Simulation& sim) {
  double top = 0.0;
  const auto& x = sim.positions();
  const auto& r = sim.radius();
  for (size_t i = 0; i < x.size(); ++i) top = std::max(top, x[i].z() + r[i]);
  return top;
}

}  // namespace

std::vector<Vec3> random_pour_sites(const DrumGeometry& drum, double z_lo, double z_hi, const std::vector<double>& radii,
                                    std::mt19937_64& rng) {
  std::vector<Vec3> out;
  if (radii.empty() || !(z_hi > z_lo)) return out;
  const double gap = 1e-3 * 2.0 * radii.front();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Random sequential addition: the next grain's radius is tried at random
  // points until one is clear; the batch ends when a grain has found no
  // room in kTries points.
  constexpr int kTries = 400;
  for (const double r : radii) {
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      const Vec3 p(-drum.radius + 2.0 * drum.radius * unit(rng), r + gap + (drum.thickness - 2 * (r + gap)) * unit(rng),
                   z_lo + r + (z_hi - z_lo - 2 * r) * unit(rng));
      if (z_hi - z_lo < 2 * r || std::hypot(p.x(), p.z() - drum.radius) + r + gap > drum.radius) continue;
      placed = true;
      for (size_t k = 0; k < out.size() && placed; ++k) {
        const double c = r + radii[k] + gap;
        placed = (out[k] - p).squaredNorm() >= c * c;
      }
      if (placed) out.push_back(p);
    }
    if (!placed) break;
  }
  return out;
}

FillReport pour_and_settle(Simulation& sim, const std::function<void(const std::string&)>& progress) {
  if (sim.size() != 0 || sim.vibrating())
    throw std::invalid_argument("pour_and_settle needs an empty simulation without vibration");
  const SimConfig& c = sim.config();
  const DrumGeometry drum{c.drum_radius, c.drum_thickness};
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const double t0 = sim.time();
  const long batch_steps = std::max(1L, static_cast<long>(0.08 / c.dt));  // 80 ms of fall per batch
  FillReport report{0.0, 0.0, false, 0};
  const bool pour = c.fill == FillMethod::pour;

  for (const Species s : {kLight, kHeavy}) {
    const SpeciesConfig& sc = s == kLight ? c.light : c.heavy;
    const double d = sc.largest_diameter();
    const std::vector<double> radii = grain_radii(sc, rng);
    const auto sites = pour ? std::vector<Vec3>{} : lattice_sites(drum, d, 1.04 * d);
    int left = sc.count;
    // A bed up to the top of the drum takes a few grains per batch (each
    // batch costs 80 ms of fall) and may go on doing so for ever: more than
    // kSparseBatches batches that each fit under 1 % of the grains mean the
    // drum is overfull.
    const int sparse_size = std::max(1, sc.count / 100);
    int sparse = 0;
    while (left > 0) {
      const int next = sc.count - left;
      const std::vector<double> wanted(radii.begin() + next, radii.end());
      std::vector<Vec3> batch;
      if (pour) {
        // A layer of kPourLayers diameters above everything already in (the
        // grains of the last batch may still be falling).
        constexpr double kPourLayers = 5.0;
        const double z_lo = bed_top(sim) + 0.05 * d;
        batch = random_pour_sites(drum, z_lo, std::min(z_lo + kPourLayers * d, 2.0 * c.drum_radius), wanted, rng);
      } else {
        batch = free_sites(sites, sim, 1.01 * d, left);
        for (auto& p : batch) {  // jitter in the x-z plane, within the lattice's slack
          p.x() += 0.02 * d * jitter(rng);
          p.z() += 0.02 * d * jitter(rng);
        }
      }
      // No room above the bed or no lattice site free (the bed's surface
      // blocks the rows above it): random points may still fit a few grains.
      if (batch.empty()) batch = random_free_sites(drum, sim, d, 1.01 * d, left, rng);
      if (static_cast<int>(batch.size()) < sparse_size && ++sparse > kSparseBatches) {
        std::ostringstream msg;
        msg << "cannot fit " << left << " more " << (s == kLight ? "light" : "heavy") << " grains into the drum: "
            << kSparseBatches << " pour batches fitted fewer than " << sparse_size
            << " each (light.count/heavy.count too large for the drum)";
        throw DrumOverfull(msg.str(), static_cast<int>(sim.size()));
      }
      if (!batch.empty()) {
        const std::vector<double> r(radii.begin() + next, radii.begin() + next + batch.size());
        std::vector<Vec3> v;
        if (pour) {  // small random velocities, so that no two pours fall alike
          for (size_t k = 0; k < batch.size(); ++k)
            v.emplace_back(kPourSpeed * jitter(rng), kPourSpeed * jitter(rng), kPourSpeed * jitter(rng));
        }
        sim.add_grains(s, batch, r, v);
        left -= static_cast<int>(batch.size());
        ++report.batches;
      }
      sim.run(batch_steps);
      if (progress) {
        std::ostringstream msg;
        msg << "pouring " << (s == kLight ? "light" : "heavy") << " grains: " << sc.count - left << "/"
            << sc.count << " in, t = " << sim.time() - t0 << " s";
        progress(msg.str());
      }
    }
  }
  // Settle: check the rms speed every 10 ms.
  const long check_steps = std::max(1L, static_cast<long>(0.01 / c.dt));
  const double t_poured = sim.time();
  for (long k = 1; sim.time() - t_poured < c.settle_max_time; ++k) {
    sim.run(check_steps);
    if (sim.rms_speed() < c.settle_velocity) break;
    if (progress && k % 25 == 0) {
      std::ostringstream msg;
      msg << "settling: rms speed " << sim.rms_speed() << " m/s, t = " << sim.time() - t0 << " s";
      progress(msg.str());
    }
  }
  report.settle_time = sim.time() - t0;
  report.rms_speed = sim.rms_speed();
  report.settled = report.rms_speed < c.settle_velocity;
  if (progress) {
    std::ostringstream msg;
    msg << "settled " << sim.size() << " grains in " << report.settle_time << " s (rms speed "
        << report.rms_speed << " m/s" << (report.settled ? ")" : ", limit run.settle_max_time reached)");
    progress(msg.str());
  }
  return report;
}

TargetFill fill_to_target(const SimConfig& config, int threads, double target, double tolerance,
                          const std::function<double(const Simulation&)>& measure, int max_attempts,
                          const std::function<void(const std::string&)>& progress) {
  if (!(target > 0.0 && target < 1.0))
    theory::throw_out_of_range("case.target_Phi", target, "(0, 1)");
  // <r^3> = (d/2)^3 (1 + s^2) for diameters uniform in d (1 +- s).
  auto mean_cube = [](const SpeciesConfig& s) {
    return std::pow(s.diameter / 2, 3) * (1.0 + s.diameter_spread * s.diameter_spread);
  };
  const double v_pair = 4.0 / 3.0 * std::numbers::pi * (mean_cube(config.light) + mean_cube(config.heavy));
  const double drum_area = std::numbers::pi * config.drum_radius * config.drum_radius;
  const double area_target = theory::filled_area_fraction(theory::filling_angle(target));
  auto pairs_for = [&](double area_fraction, double packing) {
    return std::max(1, static_cast<int>(std::lround(packing * area_fraction * drum_area * config.drum_thickness / v_pair)));
  };
  FillCountSearch search(target, pairs_for(area_target, 0.56));
  std::optional<TargetFill> best;  // the closest bed so far
  for (int attempt = 1; attempt <= max_attempts; ++attempt) {
    const int n = search.count();
    SimConfig c = config;
    c.light.count = c.heavy.count = n;
    Simulation sim(c, threads);
    double phi = 1.0;  // read only when the pour fitted its grains
    std::optional<FillReport> fill;
    std::optional<int> grains_in;
    try {
      fill = pour_and_settle(sim, [&](const std::string& line) {
        if (progress) progress("attempt " + std::to_string(attempt) + ": " + line);
      });
      phi = measure(sim);
    } catch (const DrumOverfull& e) {
      grains_in = e.grains_in;
      if (progress) progress(std::string("target Phi: ") + e.what());
    }
    if (progress) {
      std::ostringstream msg;
      msg << "target Phi = " << target << ": attempt " << attempt << " with " << n << " + " << n << " grains ";
      if (grains_in)
        msg << "overfilled the drum (" << *grains_in << " grains went in)";
      else
        msg << "settled to Phi = " << phi;
      progress(msg.str());
    }
    if (fill && std::abs(phi - target) <= tolerance) return {std::move(sim), n, phi, attempt, *fill};
    if (grains_in)
      search.overfull(*grains_in);
    else if (search.measured(phi))
      best.emplace(TargetFill{std::move(sim), n, phi, attempt, *fill, false});
    if (search.exhausted()) {  // no count in between: the target lies in a jump of Phi(N)
      if (!best) break;
      if (progress) {
        std::ostringstream msg;
        msg << "target Phi = " << target << " lies in a jump of Phi(N): " << search.phi_lo() << " at " << search.lo()
            << " + " << search.lo() << " grains, ";
        if (search.phi_hi() >= 1.0)
          msg << "a full drum from " << search.hi() << " + " << search.hi() << " grains";
        else
          msg << search.phi_hi() << " at " << search.hi() << " + " << search.hi() << " grains";
        msg << "; keeping the closest bed (Phi = " << best->measured_Phi << ")";
        progress(msg.str());
      }
      best->attempts = attempt;
      return std::move(*best);
    }
  }
  std::ostringstream msg;
  msg << "case.target_Phi = " << target << " not reached within " << tolerance << " after " << max_attempts
      << " attempts (";
  if (best)
    msg << "closest: " << search.best_error() << " away)";
  else
    msg << "no pour fitted its grains)";
  throw std::runtime_error(msg.str());
}

}  // namespace drumseg::sim
