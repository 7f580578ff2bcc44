// Benchmark of the drum workloads (bench/README.md;
// ../shared/reference/peers.md). "drum-2400" is the Phi = 0.95 case, 1200
// light + 1200 heavy grains, d = 4 mm, E = 1e7 Pa, nu = 0.3, e = 0.9,
// mu = 0.28 (grain-grain and grain-wall), Mindlin tangential stiffness,
// dt = 1e-5 s, f = 20 Hz, Gamma = 2.4. "drum-1200", "drum-5k", "drum-10k"
// and "drum-20k" are the same drum narrowed / widened along its axis (T_c
// proportional to N; drum-1200's 11 mm is a little wider), so
// that every workload fills the drum to the same height (Phi ~ 0.8
// measured): cost per particle-step against N. From the settled state,
// `--time` s of vibration (default 0.5 s) or `--steps` steps. Prints
// particle-steps per second (N x steps / wall seconds of the stepping loop)
// per thread count and repetition, and a JSON line with the medians.
//
// The settled state is kept in `--state` (default build/bench/<workload>.state
// next to this executable) and reused when present: settling 20 000 grains
// takes far longer than the timed run.
//
//   build/bench/drum_bench [--workload drum-2400] [--time 0.5 | --steps N]
//                          [--reps 3] [--threads 1,2] [--state FILE] [--skin M]
//                          [--sort STEPS]   (steps between the grains' renumberings; 0: never)
//                          [--shuffle SEED] (start from the grains in a random order, as after
//                                            a long run has mixed them, instead of the fill's)
//                          [--steps-per-run K] (the steps in calls of run(K), as `drumseg
//                                            simulate` does between samples: K = 7 once the
//                                            averages sample; default all in one call)
//                          [--count-pairs-from S] (then the listed and touching pairs per grain,
//                                            means over steps S to the end, from a run of its own)
//                          [--warm-up W] (W steps from the settled state first, once, untimed:
//                                            the timed runs and the counts start from there)
//                          [--team K] (each chunk of steps on min(K, threads) threads;
//                                            default 0: the team chooser decides per chunk)
//                          [--spread S] (the same workload poured at random with diameters
//                                            uniform in d (1 +- S); state <workload>-spread<S>.state.
//                                            Default 0: the named workloads' monodisperse
//                                            lattice fill, as the peers' decks were made from)
//                          [--set KEY=VALUE]... (any simulate key for the vibration, after
//                                            the fill, e.g. contact.rolling_friction=0.05)
//                          [--dt S|auto] (the vibration's time step; the fill is at 1e-5 s
//                                            either way. Default 1e-5 s; auto: the run.dt = auto
//                                            of new runs. Also prints the grain-seconds of
//                                            vibration per core-hour)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "theory/number_text.h"
#include "sim/initial_fill.h"
#include "sim/simulation.h"

using namespace drumseg::sim;

namespace {

struct Workload {
  const char* name;
  int per_species;
  double thickness;  // T_c [m]
};
// T_c = 20 mm x N / 2400: the same fill height for every N, except for
// drum-1200: 10 mm holds only two layers of the fill's lattice, too few for
// 1200 grains, so it is 11 mm (three layers; the bed is ~9 % lower).
constexpr Workload kWorkloads[] = {
    {"drum-1200", 600, 0.011},
    {"drum-2400", 1200, 0.020},
    {"drum-5k", 2500, 0.020 * 5000.0 / 2400.0},
    {"drum-10k", 5000, 0.020 * 10000.0 / 2400.0},
    {"drum-20k", 10000, 0.020 * 20000.0 / 2400.0}};

SimConfig workload_config(const Workload& w) {
  SimConfig c;
  c.light.count = c.heavy.count = w.per_species;
  c.drum_thickness = w.thickness;
  c.light.material = c.heavy.material = c.wall = {1e7, 0.3};
  c.tangential = TangentialStiffness::mindlin;
  c.restitution = 0.9;
  c.friction = 0.28;
  c.dt = 1e-5;
  c.fill = FillMethod::lattice;
  c.light.diameter_spread = c.heavy.diameter_spread = 0.0;
  return c;
}

// Raw binary copy of a DynamicState (this machine's byte order; a cache, not
// an exchange format).
template <class T>
void put(std::ostream& o, const std::vector<T>& v) {
  const long n = static_cast<long>(v.size());
  o.write(reinterpret_cast<const char*>(&n), sizeof n);
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
void get(std::istream& in, std::vector<T>& v) {
  long n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n < 0 || n > (1L << 32)) throw std::runtime_error("bad state file");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
// CPU time of the whole process (all threads) [s]: on a busy machine the
// single-thread rate per CPU second is steadier than per wall second.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// 03 adds each grain's radius; 02 the inner grain order and its step; an
// 01 file has neither (the identity).
constexpr char kMagic[8] = {'d', 'r', 'u', 'm', 's', 't', '0', '3'};
constexpr char kMagic02[8] = {'d', 'r', 'u', 'm', 's', 't', '0', '2'};
constexpr char kMagic01[8] = {'d', 'r', 'u', 'm', 's', 't', '0', '1'};

void save_state(const std::string& path, const DynamicState& s) {
  std::ofstream o(path, std::ios::binary);
  o.write(kMagic, sizeof kMagic);
  o.write(reinterpret_cast<const char*>(&s.step), sizeof s.step);
  o.write(reinterpret_cast<const char*>(&s.time), sizeof s.time);
  const char vib = s.vibrating;
  o.write(&vib, 1);
  put(o, s.species), put(o, s.x), put(o, s.v), put(o, s.w), put(o, s.f), put(o, s.torque);
  put(o, s.wall_spring);
  put(o, s.neighbors.offset), put(o, s.neighbors.partner), put(o, s.neighbors.spring), put(o, s.neighbors.x_ref);
  put(o, s.order);
  o.write(reinterpret_cast<const char*>(&s.sorted_step), sizeof s.sorted_step);
  put(o, s.radius);
  if (!o) throw std::runtime_error("cannot write " + path);
}

bool load_state(const std::string& path, DynamicState& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char magic[8];
  in.read(magic, sizeof magic);
  if (!in) return false;
  const bool v01 = !std::memcmp(magic, kMagic01, sizeof magic), v02 = !std::memcmp(magic, kMagic02, sizeof magic);
  if (!v01 && !v02 && std::memcmp(magic, kMagic, sizeof magic)) return false;
  in.read(reinterpret_cast<char*>(&s.step), sizeof s.step);
  in.read(reinterpret_cast<char*>(&s.time), sizeof s.time);
  char vib = 0;
  in.read(&vib, 1);
  s.vibrating = vib;
  get(in, s.species), get(in, s.x), get(in, s.v), get(in, s.w), get(in, s.f), get(in, s.torque);
  get(in, s.wall_spring);
  get(in, s.neighbors.offset), get(in, s.neighbors.partner), get(in, s.neighbors.spring), get(in, s.neighbors.x_ref);
  if (!v01) {
    get(in, s.order);
    in.read(reinterpret_cast<char*>(&s.sorted_step), sizeof s.sorted_step);
  }
  if (!v01 && !v02) get(in, s.radius);
  return static_cast<bool>(in);
}

// The same state with the grains numbered in a random order.
DynamicState shuffled(const DynamicState& s, int seed) {
  const int n = static_cast<int>(s.x.size());
  std::vector<int> to(n);  // old index -> new index
  for (int i = 0; i < n; ++i) to[i] = i;
  std::shuffle(to.begin(), to.end(), std::mt19937(static_cast<unsigned>(seed)));
  DynamicState t = s;
  for (int i = 0; i < n; ++i) {
    const int k = to[i];
    t.species[k] = s.species[i], t.x[k] = s.x[i], t.v[k] = s.v[i], t.w[k] = s.w[i];
    t.f[k] = s.f[i], t.torque[k] = s.torque[i];
    if (!s.radius.empty()) t.radius[k] = s.radius[i];
    for (int m = 0; m < 3; ++m) t.wall_spring[3 * k + m] = s.wall_spring[3 * i + m];
  }
  t.neighbors = NeighborList::renumbered(s.neighbors, to);
  t.order.clear();  // as if these were the grains' own order
  return t;
}

// The work of a step besides the grains themselves, per grain: listed pairs
// (a distance each) and touching ones (the contact law; a touching pair has
// a non-zero tangential spring after its first step). Means over steps
// [from, steps) of a run from `start`, sampled every 50 steps; a run of its
// own, not timed (run(50)s give the timed run's steps bit for bit).
struct PairCounts {
  double listed = 0.0, touching = 0.0;
};
PairCounts pair_counts(const SimConfig& c, int threads, long sort_interval, const DynamicState& start, long from,
                       long steps) {
  Simulation sim(c, threads);
  if (sort_interval >= 0) sim.set_sort_interval(sort_interval);
  sim.restore(start);
  sim.run(from);
  PairCounts mean;
  long samples = 0;
  for (long k = from; k < steps; k += 50, ++samples) {
    sim.run(std::min(50L, steps - k));
    const NeighborList& list = sim.neighbors();
    long touching = 0;
    for (int q = 0; q < list.size(); ++q) touching += list.spring(q) != Vec3::Zero();
    mean.listed += static_cast<double>(list.size()) / sim.size();
    mean.touching += static_cast<double>(touching) / sim.size();
  }
  if (samples > 0) mean.listed /= samples, mean.touching /= samples;
  return mean;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string workload = "drum-2400", state_path, dt_text;
  std::vector<std::string> sets;
  double sim_time = 0.5, skin = -1.0, spread = 0.0;
  long steps = -1, sort_interval = -1;
  int shuffle_seed = 0, team = 0;
  long steps_per_run = 0, count_from = -1, warm_up = 0;
  int reps = 3;
  std::vector<int> thread_counts{1, 2};
  const char* usage =
      "usage: drum_bench [--workload drum-1200|drum-2400|drum-5k|drum-10k|drum-20k] [--time S | --steps N] "
      "[--reps K] [--threads 1,2] [--state FILE] [--skin M] [--sort STEPS] [--shuffle SEED] "
      "[--steps-per-run K] [--count-pairs-from STEP] [--warm-up STEPS] [--spread S] [--team K] [--set KEY=VALUE] [--dt S|auto]\n";
  for (int i = 1; i < argc; i += 2) {
    // A lone or unknown word (--help) prints the usage; it never starts a run.
    const bool help = !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h");
    if (help || i + 1 == argc) {
      (help ? std::cout : std::cerr) << usage;
      return help ? 0 : 2;
    }
    if (!std::strcmp(argv[i], "--time")) sim_time = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::stol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reps")) reps = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--workload")) workload = argv[i + 1];
    else if (!std::strcmp(argv[i], "--state")) state_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--skin")) skin = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--sort")) sort_interval = std::stol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--team")) team = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--shuffle")) shuffle_seed = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps-per-run")) steps_per_run = std::stol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--count-pairs-from")) count_from = std::stol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--warm-up")) warm_up = std::stol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--spread")) spread = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dt")) dt_text = argv[i + 1];
    else if (!std::strcmp(argv[i], "--set")) sets.push_back(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) {
      thread_counts.clear();
      std::stringstream s(argv[i + 1]);
      for (std::string t; std::getline(s, t, ',');) thread_counts.push_back(std::stoi(t));
    } else {
      std::cerr << usage;
      return 2;
    }
  }
  if (warm_up < 0) {
    std::cerr << drumseg::theory::out_of_range_message("--warm-up", warm_up, ">= 0 steps") << "\n";
    return 2;
  }
  const Workload* w = nullptr;
  for (const auto& k : kWorkloads)
    if (workload == k.name) w = &k;
  if (!w) {
    std::cerr << "--workload = " << workload << " is unknown; allowed: drum-1200, drum-2400, drum-5k, drum-10k, drum-20k\n";
    return 2;
  }
  SimConfig c = workload_config(*w);
  std::string state_name = workload;
  if (spread != 0.0) {
    c.fill = FillMethod::pour;
    c.light.diameter_spread = c.heavy.diameter_spread = spread;
    validate(c);  // names the key and its range
    std::ostringstream name;
    name << workload << "-spread" << spread;
    state_name = name.str();
  }
  if (state_path.empty())
    state_path = (std::filesystem::canonical("/proc/self/exe").parent_path() / (state_name + ".state")).string();

  DynamicState start;
  if (load_state(state_path, start) && static_cast<int>(start.x.size()) == c.total_grains()) {
    std::printf("%s: %zu grains, settled state from %s\n", w->name, start.x.size(), state_path.c_str());
  } else {
    Simulation settle(c, 2);
    const auto t0 = std::chrono::steady_clock::now();
    const FillReport fill = pour_and_settle(settle);
    const double fill_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double z_top = 0;
    for (const auto& x : settle.positions()) z_top = std::max(z_top, x.z());
    settle.start_vibration();
    start = settle.save();
    save_state(state_path, start);
    std::printf("%s: %d grains settled in %.3f s simulated (%.1f s wall), top grain at z = %.1f mm -> %s\n",
                w->name, settle.size(), fill.settle_time, fill_wall, 1e3 * z_top, state_path.c_str());
  }

  if (shuffle_seed != 0) start = shuffled(start, shuffle_seed);
  if (!sets.empty()) {  // after the fill: the cached state does not depend on them
    auto kv = to_key_values(c);
    for (const auto& s : sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || !kv.count(s.substr(0, eq))) {
        std::cerr << "--set " << s << ": not KEY=VALUE with a simulate key (e.g. contact.rolling_friction=0.05)\n";
        return 2;
      }
      kv[s.substr(0, eq)] = s.substr(eq + 1);
    }
    c = from_key_values(kv);  // validated with the dt below
  }
  if (!dt_text.empty()) {  // after the fill: the cached state was settled at 1e-5 s
    c.dt = dt_text == "auto" ? auto_time_step(c) : std::stod(dt_text);
    if (!(c.dt > 0.0)) {
      std::cerr << drumseg::theory::out_of_range_message("--dt", c.dt, "> 0 s, or auto") << "\n";
      return 2;
    }
  }
  if (!sets.empty()) validate(c);  // names the key and its range
  std::printf("dt = %.4g s\n", c.dt);
  if (steps < 0) steps = std::lround(sim_time / c.dt);
  if (skin > 0.0) c.skin = skin;  // after the fill: the cached state does not depend on it
  if (warm_up > 0) {  // the first steps of a shaken settled bed cost more than later ones
    Simulation sim(c, thread_counts.front());
    if (sort_interval >= 0) sim.set_sort_interval(sort_interval);
    sim.restore(start);
    sim.run(warm_up);
    start = sim.save();
    std::printf("warmed up: %ld steps\n", warm_up);
  }
  std::ostringstream json;
  json << "{\"workload\": \"" << w->name << "\", \"spread\": " << spread << ", \"dt\": " << c.dt
       << ", \"grains\": " << start.x.size() << ", \"warm_up\": " << warm_up
       << ", \"steps\": " << steps
       << ", \"steps_per_run\": " << (steps_per_run > 0 ? steps_per_run : steps);
  for (int threads : thread_counts) {
    std::vector<double> rates;
    for (int r = 0; r < reps; ++r) {
      Simulation sim(c, threads);
      if (sort_interval >= 0) sim.set_sort_interval(sort_interval);
      sim.set_team(team);
      sim.restore(start);
      const auto a = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      const long per_run = steps_per_run > 0 ? steps_per_run : steps;
      for (long done = 0; done < steps; done += per_run) sim.run(std::min(per_run, steps - done));
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      const double cpu = cpu_seconds() - cpu0;
      rates.push_back(static_cast<double>(sim.size()) * static_cast<double>(steps) / wall);
      std::printf("threads %d rep %d: %.3e particle-steps/s (%.2f s wall, %.2f s cpu, %ld neighbour builds, %ld sorts; "
                  "chunks last measured at %.1f us/step on the team, %.1f alone; thread 0's share of the grain passes %.3f)\n",
                  threads, r, rates.back(), wall, cpu, sim.neighbors().builds(), sim.sorts(),
                  1e6 * sim.team_chooser().full_seconds_per_step(), 1e6 * sim.team_chooser().single_seconds_per_step(),
                  sim.pass_split().share(0, threads));
      std::fflush(stdout);
    }
    std::sort(rates.begin(), rates.end());
    const double median = rates[rates.size() / 2];
    // Vibration time per core-hour for one grain: particle-steps/s x dt x 3600 s, over the cores used.
    json << ", \"threads_" << threads << "_median\": " << median << ", \"threads_" << threads
         << "_best\": " << rates.back() << ", \"threads_" << threads
         << "_grain_seconds_per_core_hour\": " << median * c.dt * 3600.0 / threads;
    if (count_from >= 0) {
      const PairCounts pairs = pair_counts(c, threads, sort_interval, start, count_from, steps);
      json << ", \"threads_" << threads << "_listed_pairs_per_grain\": " << pairs.listed << ", \"threads_" << threads
           << "_touching_pairs_per_grain\": " << pairs.touching;
    }
  }
  json << "}";
  std::printf("%s\n", json.str().c_str());
  return 0;
} catch (const std::exception& e) {
  std::cerr << "drum_bench: " << e.what() << "\n";
  return 1;
}
