// Benchmark of the workload "drum-2400" (issue 3; ../shared/reference/peers.md):
// the Phi = 0.95 case, 1200 light + 1200 heavy grains, d = 4 mm, E = 1e7 Pa,
// nu = 0.3, e = 0.9, mu = 0.28 (grain-grain and grain-wall), Mindlin
// tangential stiffness, dt = 1e-5 s, f = 20 Hz, Gamma = 2.4; from the settled
// state, `--time` s of vibration (default 0.5 s). Prints particle-steps per
// second (N x steps / wall seconds of the stepping loop) per thread count
// and repetition, and a JSON line with the medians.
//
//   build/bench/drum_bench [--time 0.5] [--reps 3] [--threads 1,2]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/initial_fill.h"
#include "sim/simulation.h"

using namespace drumseg::sim;

int main(int argc, char** argv) {
  double sim_time = 0.5;
  int reps = 3;
  std::vector<int> thread_counts{1, 2};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--time")) sim_time = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reps")) reps = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) {
      thread_counts.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string t; std::getline(s, t, ',');) thread_counts.push_back(std::stoi(t));
    } else {
      std::cerr << "usage: drum_bench [--time S] [--reps K] [--threads 1,2]\n";
      return 2;
    }
  }
  SimConfig c;
  c.light.count = c.heavy.count = 1200;
  c.light.material = c.heavy.material = c.wall = {1e7, 0.3};
  c.tangential = TangentialStiffness::mindlin;
  c.restitution = 0.9;
  c.friction = 0.28;
  c.dt = 1e-5;

  Simulation settle(c, 2);
  const auto t0 = std::chrono::steady_clock::now();
  const FillReport fill = pour_and_settle(settle);
  const double fill_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double z_top = 0;
  for (const auto& x : settle.positions()) z_top = std::max(z_top, x.z());
  settle.start_vibration();
  const DynamicState start = settle.save();
  std::printf("drum-2400: %d grains settled in %.3f s simulated (%.1f s wall), top grain at z = %.1f mm\n",
              settle.size(), fill.settle_time, fill_wall, 1e3 * z_top);

  const long steps = std::lround(sim_time / c.dt);
  std::ostringstream json;
  json << "{\"workload\": \"drum-2400\", \"grains\": " << settle.size() << ", \"steps\": " << steps;
  for (int threads : thread_counts) {
    std::vector<double> rates;
    for (int r = 0; r < reps; ++r) {
      Simulation sim(c, threads);
      sim.restore(start);
      const auto a = std::chrono::steady_clock::now();
      sim.run(steps);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      rates.push_back(static_cast<double>(sim.size()) * static_cast<double>(steps) / wall);
      std::printf("threads %d rep %d: %.3e particle-steps/s (%.2f s wall, %ld neighbour builds)\n", threads, r,
                  rates.back(), wall, sim.neighbors().builds());
      std::fflush(stdout);
    }
    std::sort(rates.begin(), rates.end());
    json << ", \"threads_" << threads << "_median\": " << rates[rates.size() / 2] << ", \"threads_" << threads
         << "_best\": " << rates.back();
  }
  json << "}";
  std::printf("%s\n", json.str().c_str());
  return 0;
}
