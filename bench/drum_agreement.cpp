// Statistical agreement of two builds of the DEM (bench/README.md): the
// drum-2400 workload (drum_bench.cpp's), filled and settled from each seed,
// then `--time` s of vibration on `--threads` threads (default 1; the fill
// is on one thread whatever the count, so a seed's bed is the same); prints per seed the mean
// kinetic energy and the mean heights z_h, z_l of the heavy and light mass
// centres (drum frame), sampled every 100 steps over the whole run. Built
// from two versions of sim/, the same seeds give statistically independent
// runs (the last-bit differences grow), so the seeds' spread is the error bar.
//
//   build/bench/drum_agreement [--time 2] [--seeds 1,2,3] [--threads 1]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "sim/initial_fill.h"
#include "sim/simulation.h"

using namespace drumseg::sim;

int main(int argc, char** argv) {
  double sim_time = 2.0;
  std::vector<unsigned long> seeds{1, 2, 3};
  int threads = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--time")) {
      sim_time = std::stod(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--seeds")) {
      seeds.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string t; std::getline(s, t, ',');) seeds.push_back(std::stoul(t));
    } else if (!std::strcmp(argv[i], "--threads")) {
      threads = std::stoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: drum_agreement [--time S] [--seeds 1,2,3] [--threads N]\n");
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
  c.dt = 1e-5;
  const long steps = std::lround(sim_time / c.dt), every = 100;
  for (const unsigned long seed : seeds) {
    c.seed = seed;
    Simulation fill(c, 1);
    pour_and_settle(fill);
    Simulation sim(c, threads);
    sim.restore(fill.save());
    sim.start_vibration();
    double ke = 0, zh = 0, zl = 0;
    long samples = 0;
    for (long s = 0; s < steps; s += every) {
      sim.run(every);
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
    }
    std::printf("seed %lu: mean KE %.6e J, z_h %.6f mm, z_l %.6f mm (%ld samples over %.2f s)\n", seed, ke / samples,
                1e3 * zh / samples, 1e3 * zl / samples, samples, sim_time);
    std::fflush(stdout);
  }
  return 0;
}
