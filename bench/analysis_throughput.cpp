// Analysis throughput in grain-frames per second (one core): writes a
// synthetic convecting bed (tests/analysis_synthetic.h; 2400 grains by
// default) as a drumseg HDF5 trajectory and as a gzip LAMMPS dump into /tmp,
// then times (1) reading the frames alone, (2) the analyze() pass as
// `drumseg classify` runs it (indices and filling in the window, the last
// half) and (3) with a frame observer as `drumseg analyze` runs it (every
// measure on every frame; the observer itself does nothing here). Files are
// read right after being written, so from the page cache.
// Usage: analysis_throughput [grains [hdf5_frames [dump_frames]]]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "analysis/analyze.h"
#include "analysis/open_trajectory.h"
#include "analysis_synthetic.h"

namespace {

using namespace drumseg::analysis;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void time_file(const char* what, const std::string& path, long grains) {
  const DumpOptions dump;
  double best_read = 1e30, best_full = 1e30, best_observed = 1e30;
  long frames = 0;
  for (int rep = 0; rep < 3; ++rep) {
    auto src = open_frames(path, dump);
    Frame fr;
    frames = 0;
    const auto t0 = Clock::now();
    while (src->next(fr)) ++frames;
    best_read = std::min(best_read, seconds_since(t0));
    auto again = open_frames(path, dump);
    const auto t1 = Clock::now();
    const AnalysisResult r = analyze(*again, nullptr, read_run_metadata(path), AnalysisOptions{});
    best_full = std::min(best_full, seconds_since(t1));
    auto third = open_frames(path, dump);
    long seen = 0;
    const auto t2 = Clock::now();
    analyze(*third, nullptr, read_run_metadata(path), AnalysisOptions{}, ClassifierThresholds{}, [&](const FrameMeasures&) { ++seen; });
    best_observed = std::min(best_observed, seconds_since(t2));
    if (seen != frames) std::printf("observer saw %ld of %ld frames\n", seen, frames);
    if (rep == 0) std::printf("%s: %ld frames x %ld grains, pattern %s\n", what, frames, grains, r.classification.label.c_str());
  }
  const double gf = static_cast<double>(frames) * static_cast<double>(grains);
  std::printf("  read only     %8.3f s  %.3g grain-frames/s\n", best_read, gf / best_read);
  std::printf("  classify pass %8.3f s  %.3g grain-frames/s\n", best_full, gf / best_full);
  std::printf("  analyze pass  %8.3f s  %.3g grain-frames/s\n", best_observed, gf / best_observed);
}

}  // namespace

int main(int argc, char** argv) {
  const int grains = argc > 1 ? std::atoi(argv[1]) : 2400;
  const int h5_frames = argc > 2 ? std::atoi(argv[2]) : 2000;
  const int dump_frames = argc > 3 ? std::atoi(argv[3]) : 200;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "drumseg-analysis-bench";
  std::filesystem::create_directories(dir);
  synthetic::Spec s;
  s.pattern = synthetic::Pattern::cw_two_eye;
  s.grains = grains;
  s.Phi = 0.95;
  s.duration = (h5_frames - 1) * s.frame_interval;
  const std::string h5 = (dir / "bench.h5").string(), gz = (dir / "bench.dump.gz").string();
  {
    synthetic::Trajectory t(s);
    synthetic::write_hdf5(t, h5);
  }
  s.duration = (dump_frames - 1) * s.frame_interval;
  {
    synthetic::Trajectory t(s);
    synthetic::DumpStyle style;
    style.gzip = true;
    synthetic::write_dump(t, gz, style);
  }
  std::printf("files in %s: HDF5 %.1f MB, gzip dump %.1f MB\n", dir.c_str(),
              std::filesystem::file_size(h5) / 1e6, std::filesystem::file_size(gz) / 1e6);
  time_file("drumseg HDF5", h5, grains);
  time_file("gzip LAMMPS dump", gz, grains);
  std::filesystem::remove_all(dir);
  return 0;
}
