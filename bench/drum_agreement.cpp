// Statistical agreement of two runs of the DEM that should give the same
// physics (bench/README.md): two builds of sim/, or one build at two time
// steps. The drum-2400 workload (drum_bench.cpp's) is filled and settled
// from each seed, then `--time` s of vibration on `--threads` threads
// (default 1; the fill is on one thread at dt = 1e-5 s whatever the count
// and --dt, so a seed's bed is the same). Prints per seed the mean kinetic energy and the mean heights
// z_h, z_l of the heavy and light mass centres (drum frame), sampled every
// millisecond of simulated time over the whole run, and the transport Q̄
// (analysis/flow_rate.h: the grains' drift between frames taken once a
// period, at the phase nearest 0). Two versions, or two time steps, give
// statistically independent runs from the same seed (the last-bit
// differences grow), so the seeds' spread is the error bar.
//
//   build/bench/drum_agreement [--time 2] [--seeds 1,2,3] [--threads 1]
//                              [--dt 1e-5|auto] [--spread 0]
//
// --spread S > 0: the same workload poured at random with diameters uniform
// in d (1 +- S), as drum_bench --spread; 0 keeps the lattice fill.
// --dt auto: sim::auto_time_step. The last line gives the vibration's
// wall-clock cost as grain-seconds of vibration per core-hour.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/flow_rate.h"
#include "sim/initial_fill.h"
#include "sim/simulation.h"

using namespace drumseg;
using namespace drumseg::sim;

namespace {

io::Frame drum_frame(const Simulation& sim) {
  io::Frame f;
  f.time = sim.time();
  f.phase = sim.phase();
  f.resize(static_cast<size_t>(sim.size()));
  for (int i = 0; i < sim.size(); ++i) {
    const Vec3& x = sim.positions()[i];
    f.x[i] = x.x();
    f.y[i] = x.y();
    f.z[i] = x.z();
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  double sim_time = 2.0, spread = 0.0;
  std::vector<unsigned long> seeds{1, 2, 3};
  int threads = 1;
  std::string dt_text = "1e-5";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--time")) {
      sim_time = std::stod(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--seeds")) {
      seeds.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string t; std::getline(s, t, ',');) seeds.push_back(std::stoul(t));
    } else if (!std::strcmp(argv[i], "--threads")) {
      threads = std::stoi(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--dt")) {
      dt_text = argv[i + 1];
    } else if (!std::strcmp(argv[i], "--spread")) {
      spread = std::stod(argv[i + 1]);
    } else {
      std::fprintf(stderr,
                   "usage: drum_agreement [--time S] [--seeds 1,2,3] [--threads N] [--dt 1e-5|auto] [--spread S]\n");
      return 2;
    }
  }
  SimConfig c;  // drum-2400 of drum_bench.cpp
  c.light.count = c.heavy.count = 1200;
  c.drum_thickness = 0.020;
  c.light.material = c.heavy.material = c.wall = {1e7, 0.3};
  c.tangential = TangentialStiffness::mindlin;
  c.restitution = 0.9;
  c.friction = 0.28;
  c.fill = spread > 0.0 ? FillMethod::pour : FillMethod::lattice;
  c.light.diameter_spread = c.heavy.diameter_spread = spread;
  c.dt = dt_text == "auto" ? auto_time_step(c) : std::stod(dt_text);
  validate(c);
  const double period = 1.0 / c.frequency, sample_time = 1e-3;
  const long samples_per_period = std::lround(period / sample_time);
  std::printf("drum-2400, spread %g (%s fill), dt %.6g s (%s), %.3g s of vibration, %d thread(s)\n", spread,
              spread > 0.0 ? "pour" : "lattice", c.dt, dt_text.c_str(), sim_time, threads);
  double vibration_wall = 0.0;
  long grains = 0;
  for (const unsigned long seed : seeds) {
    c.seed = seed;
    SimConfig fill_config = c;  // filled at 1e-5 s whatever --dt: one seed, one bed
    fill_config.dt = 1e-5;
    Simulation fill(fill_config, 1);
    pour_and_settle(fill);
    Simulation sim(c, threads);
    sim.restore(fill.save());
    sim.start_vibration();
    grains = sim.size();
    analysis::FlowRegions regions;
    regions.y_max = c.drum_thickness;
    analysis::StroboscopicFlowRate transport(regions, c.frequency);
    double ke = 0, zh = 0, zl = 0;
    long samples = 0, step = 0;
    const double t_start = sim.time();
    const auto t0 = std::chrono::steady_clock::now();
    // Samples at whole milliseconds of simulated time, whatever dt: the
    // step nearest each.
    for (long k = 1; k * sample_time <= sim_time + 1e-12; ++k) {
      const long target = std::lround(k * sample_time / c.dt);
      if (target > step) sim.run(target - step);
      step = target;
      double z[2] = {0, 0};
      long n[2] = {0, 0};
      for (int i = 0; i < sim.size(); ++i) {
        z[sim.species()[i]] += sim.positions()[i].z();
        ++n[sim.species()[i]];
      }
      ke += sim.kinetic_energy();
      zl += z[kLight] / n[kLight];
      zh += z[kHeavy] / n[kHeavy];
      ++samples;
      if (k % samples_per_period == 0) transport.add(drum_frame(sim));
    }
    vibration_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const analysis::FlowRateEstimate q = transport.result(4);
    std::printf(
        "seed %lu: mean KE %.6e J, z_h %.6f mm, z_l %.6f mm, Q %.4f +- %.4f 1/s (%ld samples over %.2f s from t = "
        "%.3f s)\n",
        seed, ke / samples, 1e3 * zh / samples, 1e3 * zl / samples, q.q_bar.value, q.q_bar.std_error, samples, sim_time,
        t_start);
    std::fflush(stdout);
  }
  const double grain_seconds = static_cast<double>(grains) * sim_time * static_cast<double>(seeds.size());
  std::printf("throughput: %.3e grain-s of vibration per core-hour (%d thread(s), %.1f s wall, dt %.6g s)\n",
              grain_seconds / (vibration_wall * threads / 3600.0), threads, vibration_wall, c.dt);
  return 0;
}
