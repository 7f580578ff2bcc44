// Analysis throughput in grain-frames per second (one core): writes a
// synthetic convecting bed (tests/analysis_synthetic.h; 2400 grains by
// default) as a drumseg HDF5 trajectory and as a gzip LAMMPS dump into /tmp,
// then times (1) reading the frames alone, (2) analyze_file as `drumseg
// classify` runs it (the steady-state window; indices and filling in the
// window; no wall rows) and (3) with a frame observer as `drumseg analyze`
// runs it (every measure on every frame; the observer itself does nothing
// here). Files are read right after being written, so from the page cache.
// The default dump is the size of a 30 s run (2400 frames at 4 per period of
// 20 Hz).
// Usage: analysis_throughput [grains [hdf5_frames [dump_frames [keep_dir]]]]
// keep_dir: write the files there and keep them; files already there (from
// an earlier run with the same arguments) are reused, not rewritten.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "analysis/analyze.h"
#include "io/open_trajectory.h"
#include "analysis_synthetic.h"

namespace {

using namespace drumseg::analysis;
using namespace drumseg::io;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// CPU seconds of the whole process (every thread): on a busy machine the
// wall time says little, the CPU time says what the work cost.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void time_file(const char* what, const std::string& path, long grains) {
  const DumpOptions dump;
  const WarningSink quiet = [](const std::string&) {};
  double best_read = 1e30, best_full = 1e30, best_observed = 1e30;
  double cpu_read = 1e30, cpu_full = 1e30, cpu_observed = 1e30;
  long frames = 0;
  for (int rep = 0; rep < 3; ++rep) {
    auto src = open_frames(path, dump);
    Frame fr;
    frames = 0;
    const auto t0 = Clock::now();
    double c0 = cpu_seconds();
    while (src->next(fr)) ++frames;
    best_read = std::min(best_read, seconds_since(t0));
    cpu_read = std::min(cpu_read, cpu_seconds() - c0);
    const auto t1 = Clock::now();
    c0 = cpu_seconds();
    const AnalysisResult r = analyze_file(path, dump, AnalysisOptions{}, {}, {}, quiet, false);
    best_full = std::min(best_full, seconds_since(t1));
    cpu_full = std::min(cpu_full, cpu_seconds() - c0);
    long seen = 0;
    const auto t2 = Clock::now();
    c0 = cpu_seconds();
    analyze_file(path, dump, AnalysisOptions{}, {}, [&](const FrameMeasures&) { ++seen; }, quiet);
    best_observed = std::min(best_observed, seconds_since(t2));
    cpu_observed = std::min(cpu_observed, cpu_seconds() - c0);
    if (seen != frames) std::printf("observer saw %ld of %ld frames\n", seen, frames);
    if (rep == 0) std::printf("%s: %ld frames x %ld grains, pattern %s\n", what, frames, grains, to_string(r.classification.label));
  }
  const double gf = static_cast<double>(frames) * static_cast<double>(grains);
  std::printf("  read only     %8.3f s  %.3g grain-frames/s  (CPU %.3f s)\n", best_read, gf / best_read, cpu_read);
  std::printf("  classify pass %8.3f s  %.3g grain-frames/s  (CPU %.3f s)\n", best_full, gf / best_full, cpu_full);
  std::printf("  analyze pass  %8.3f s  %.3g grain-frames/s  (CPU %.3f s)\n", best_observed, gf / best_observed,
              cpu_observed);
}

}  // namespace

int main(int argc, char** argv) {
  const int grains = argc > 1 ? std::atoi(argv[1]) : 2400;
  const int h5_frames = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int dump_frames = argc > 3 ? std::atoi(argv[3]) : 2400;
  const bool keep = argc > 4;
  const std::filesystem::path dir =
      keep ? std::filesystem::path(argv[4]) : std::filesystem::temp_directory_path() / "drumseg-analysis-bench";
  std::filesystem::create_directories(dir);
  const std::string tag = std::to_string(grains) + "_" + std::to_string(h5_frames) + "_" + std::to_string(dump_frames);
  synthetic::Spec s;
  s.pattern = synthetic::Pattern::cw_two_eye;
  s.grains = grains;
  s.Phi = 0.95;
  s.duration = (h5_frames - 1) * s.frame_interval;
  const std::string h5 = (dir / ("bench_" + tag + ".h5")).string(), gz = (dir / ("bench_" + tag + ".dump.gz")).string();
  if (!keep || !std::filesystem::exists(h5)) {
    synthetic::Trajectory t(s);
    synthetic::write_hdf5(t, h5 + ".part");  // renamed when complete: a killed run leaves no file to reuse
    std::filesystem::rename(h5 + ".part", h5);
  }
  s.duration = (dump_frames - 1) * s.frame_interval;
  if (!keep || !std::filesystem::exists(gz)) {
    synthetic::Trajectory t(s);
    synthetic::DumpStyle style;
    style.gzip = true;
    synthetic::write_dump(t, gz + ".part", style);
    std::filesystem::rename(gz + ".part", gz);
  }
  std::printf("files in %s: HDF5 %.1f MB, gzip dump %.1f MB\n", dir.c_str(),
              std::filesystem::file_size(h5) / 1e6, std::filesystem::file_size(gz) / 1e6);
  time_file("drumseg HDF5", h5, grains);
  time_file("gzip LAMMPS dump", gz, grains);
  if (!keep) std::filesystem::remove_all(dir);
  return 0;
}
