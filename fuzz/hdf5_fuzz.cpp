// libFuzzer harness of the drumseg HDF5 readers, in two builds.
//  - hdf5: the metadata checks. The input does not become HDF5 bytes (that
//    would fuzz libhdf5, not drumseg): it drives a small valid trajectory
//    written by sim::TrajectoryWriter and then mutations of its structure —
//    parameters set to arbitrary text, root attributes removed or changed,
//    datasets deleted or replaced by others of arbitrary shape, type and
//    content.
//  - hdf5_bytes (DRUMSEG_FUZZ_BYTES): the damage a disk or a copy does to
//    such a file — bytes flipped, ranges zeroed (a zeroed heap or chunk),
//    8-byte words copied over others (a shifted pointer), the file cut.
//    libhdf5 leaks on some of its error paths (H5F open of a damaged file),
//    so scripts/fuzz.sh runs this one without leak detection; the metadata
//    harness keeps it.
// The readers (Hdf5FrameSource, Hdf5WallContactSource, the in-situ readers,
// the whole-run check of `drumseg verify`, analyze) must then give a result or a std::exception; anything else (a
// crash, a hang, a sanitizer report, an H5::Exception escaping, a label
// from a non-finite index) is a bug.
#include <fuzzer/FuzzedDataProvider.h>

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "io/hdf5_reader.h"
#include "io/run_check.h"
#include "analysis/in_situ.h"
#include "fuzz_input.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_writer.h"

namespace {

using namespace drumseg;
namespace layout = sim::layout;

#ifndef DRUMSEG_FUZZ_BYTES
const char* const kDatasets[] = {
    "/particles/grains/species",          "/particles/grains/radius",
    "/particles/grains/mass",             "/particles/grains/position/value",
    "/particles/grains/position/time",    "/particles/grains/position/step",
    "/particles/grains/velocity/value",   "/observables/drum_position/value",
    "/observables/drum_phase/value",      "/observables/frame_digest/value",
    "/observables/wall_contacts/time",
    "/observables/wall_contacts/phase",   "/observables/wall_contacts/theta",
    "/observables/wall_contacts/fn",      "/observables/wall_contacts/ftau",
    "/observables/wall_contacts/grain",   "/observables/flow_rate_eulerian_lab/mean",
    "/observables/flow_rate_eulerian_lab/block_means", "/observables/flow_rate_eulerian_drum/mean",
    "/observables/flow_rate/mean",
    "/observables/wall_force_map/sum_fn", "/observables/wall_force_map/sum_ftau", "/observables/wall_force_map/count",
    "/observables/spin_digest/value",     "/particles/grains/angular_velocity/value",
    "/observables/wall_contacts/block_end", "/observables/wall_contacts/block_digest",
    "/observables/wall_drive/friction",   "/observables/wall_drive/t_start",
};
#endif

void write_valid(const std::string& path, FuzzedDataProvider& in) {
  sim::SimConfig c;
  const int n = in.ConsumeIntegralInRange(1, 4), frames = in.ConsumeIntegralInRange(0, 3);
  std::vector<int> species(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) species[static_cast<size_t>(i)] = i % 2;
  c.light.count = (n + 1) / 2;
  c.heavy.count = n / 2;
  const std::vector<double> radius(static_cast<size_t>(n), 0.002), mass(static_cast<size_t>(n), 1e-4);
  sim::TrajectoryWriter w(path, c, species, radius, mass, true);
  std::vector<sim::Vec3> x(static_cast<size_t>(n)), v(static_cast<size_t>(n), sim::Vec3::Zero());
  for (int k = 0; k < frames; ++k) {
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = sim::Vec3(0.001 * i, 0.01, 0.005 + 0.001 * k);
    w.append_frame({k, 0.01 * k, 0.0, 0.0, x, v, v});
    w.append_wall_contacts(0.01 * k, 0.0, {{0, 0.25, 1.5, -0.5}});
  }
  if (in.ConsumeBool()) w.mark_complete();
}

#ifndef DRUMSEG_FUZZ_BYTES
void replace_dataset(H5::H5File& f, const std::string& name, FuzzedDataProvider& in) {
  if (f.nameExists(name)) f.unlink(name);
  const int rank = in.ConsumeIntegralInRange(0, 3);
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  hsize_t total = 1;
  for (auto& d : dims) total *= (d = in.ConsumeIntegralInRange<hsize_t>(0, 6));
  const H5::PredType* types[] = {&H5::PredType::NATIVE_INT, &H5::PredType::NATIVE_DOUBLE,
                                 &H5::PredType::NATIVE_FLOAT, &H5::PredType::NATIVE_INT64};
  const H5::PredType& type = *types[in.ConsumeIntegralInRange(0, 3)];
  std::vector<uint8_t> bytes(total * type.getSize());
  for (auto& b : bytes) b = in.ConsumeIntegral<uint8_t>();
  const H5::DataSpace space = rank == 0 ? H5::DataSpace(H5S_SCALAR) : H5::DataSpace(rank, dims.data());
  // Intermediate groups may have been deleted: create them again.
  H5::LinkCreatPropList lcpl;
  H5Pset_create_intermediate_group(lcpl.getId(), 1);
  H5::DataSet ds = f.createDataSet(name, type, space, H5::DSetCreatPropList::DEFAULT, H5::DSetAccPropList::DEFAULT,
                                   lcpl);
  if (total > 0) ds.write(bytes.data(), type);
}

void mutate(const std::string& path, FuzzedDataProvider& in) {
  H5::H5File f(path, H5F_ACC_RDWR);
  const H5::StrType str(H5::PredType::C_S1, H5T_VARIABLE);
  const int count = in.ConsumeIntegralInRange(0, 6);
  for (int m = 0; m < count && in.remaining_bytes() > 0; ++m) {
    switch (in.ConsumeIntegralInRange(0, 4)) {
      case 0: {  // a parameter set to arbitrary text (a known key or any)
        const auto keys = sim::to_key_values(sim::SimConfig{});
        auto it = keys.begin();
        std::advance(it, in.ConsumeIntegralInRange<size_t>(0, keys.size() - 1));
        const std::string key = in.ConsumeBool() ? it->first : in.ConsumeRandomLengthString(16);
        const std::string value = in.ConsumeRandomLengthString(24);
        if (key.empty() || key.find('/') != std::string::npos || key == ".") break;
        H5::Group g = f.openGroup(layout::kParameters);
        if (g.attrExists(key)) g.removeAttr(key);
        g.createAttribute(key, str, H5::DataSpace(H5S_SCALAR)).write(str, value);
        break;
      }
      case 1: {  // a root attribute removed or set to any integer
        H5::Group root = f.openGroup("/");
        const char* name = in.ConsumeBool() ? layout::kFormatAttr : layout::kCompleteAttr;
        if (root.attrExists(name)) root.removeAttr(name);
        if (in.ConsumeBool()) {
          const int v = in.ConsumeIntegral<int>();
          root.createAttribute(name, H5::PredType::NATIVE_INT, H5::DataSpace(H5S_SCALAR))
              .write(H5::PredType::NATIVE_INT, &v);
        }
        break;
      }
      case 2: {  // a dataset deleted
        const std::string name = kDatasets[in.ConsumeIntegralInRange<size_t>(0, std::size(kDatasets) - 1)];
        if (f.nameExists(name)) f.unlink(name);
        break;
      }
      case 3:  // a dataset replaced by one of another shape, type, content
        replace_dataset(f, kDatasets[in.ConsumeIntegralInRange<size_t>(0, std::size(kDatasets) - 1)], in);
        break;
      case 4: {  // a whole parameter attribute of the wrong type
        H5::Group g = f.openGroup(layout::kParameters);
        const auto keys = sim::to_key_values(sim::SimConfig{});
        auto it = keys.begin();
        std::advance(it, in.ConsumeIntegralInRange<size_t>(0, keys.size() - 1));
        g.removeAttr(it->first);
        const double v = in.ConsumeFloatingPoint<double>();
        g.createAttribute(it->first, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
            .write(H5::PredType::NATIVE_DOUBLE, &v);
        break;
      }
    }
  }
}

#endif

void read_all(const std::string& path) {
  using namespace drumseg::analysis;
  using namespace drumseg::io;
  drumseg::fuzz::expect_result_or_error([&] {
    Hdf5FrameSource src(path, [](const std::string&) {});
    src.time_range();
    Frame fr;
    while (src.next(fr)) {
    }
  });
  drumseg::fuzz::expect_result_or_error([&] {
    Hdf5WallContactSource walls(path, 2);
    WallContactBlock b;
    while (walls.next(b)) {
    }
  });
  drumseg::fuzz::expect_result_or_error([&] {
    read_in_situ_flow_rate(path, FlowEstimator::eulerian_lab);
    read_in_situ_flow_rate(path, FlowEstimator::eulerian_drum, 0.0);
    has_legacy_in_situ_flow_rate(path);
    read_in_situ_wall_map(path, 20.0, 1e-4, 9.8);
  });
  drumseg::fuzz::expect_result_or_error([&] { check_run(path); });  // collects, never throws
  drumseg::fuzz::expect_result_or_error([&] {
    auto frames = open_frames(path, DumpOptions{}, [](const std::string&) {});
    auto walls = open_wall_contacts(path);
    AnalysisOptions o;
    o.steady_window = false;
    const AnalysisResult r = analyze(*frames, walls.get(), read_run_metadata(path), o);
    const SegregationIndices& ix = r.indices;
    if (!std::isfinite(ix.vertical) || !std::isfinite(ix.radial) || !std::isfinite(ix.eyes)) __builtin_trap();
  });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5::Exception::dontPrint();
  return 0;
}

#ifndef DRUMSEG_FUZZ_BYTES
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string path = drumseg::fuzz::scratch_path("trajectory.h5");
  try {
    write_valid(path, in);
    mutate(path, in);
  } catch (const H5::Exception&) {
    return 0;  // a mutation HDF5 itself refused: nothing to read
  }
  read_all(path);
  return 0;
}
#else
namespace {

// One valid run of 4 grains, 3 frames and their wall contacts, complete.
const std::string& valid_bytes() {
  static const std::string bytes = [] {
    // FuzzedDataProvider takes integers from the end: n = 1 + 3 % 4, frames
    // = 3 % 4, then complete = 1 & 1.
    const uint8_t choices[] = {1, 3, 3};
    FuzzedDataProvider in(choices, sizeof choices);
    const std::string path = drumseg::fuzz::scratch_path("valid.h5");
    write_valid(path, in);
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    std::filesystem::remove(path);
    return s.str();
  }();
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  std::string bytes = valid_bytes();
  const int count = in.ConsumeIntegralInRange(1, 8);
  for (int m = 0; m < count && !bytes.empty() && in.remaining_bytes() > 0; ++m) {
    const size_t at = in.ConsumeIntegralInRange<size_t>(0, bytes.size() - 1);
    switch (in.ConsumeIntegralInRange(0, 3)) {
      case 0:  // a byte flipped
        bytes[at] = static_cast<char>(bytes[at] ^ std::max<uint8_t>(1, in.ConsumeIntegral<uint8_t>()));
        break;
      case 1: {  // a range zeroed
        const size_t n = std::min(bytes.size() - at, in.ConsumeIntegralInRange<size_t>(1, 4096));
        std::fill_n(bytes.begin() + static_cast<std::ptrdiff_t>(at), n, '\0');
        break;
      }
      case 2: {  // a word copied over another (a pointer shifted to another place)
        const size_t from = in.ConsumeIntegralInRange<size_t>(0, bytes.size() - 1);
        const size_t n = std::min({size_t{8}, bytes.size() - at, bytes.size() - from});
        bytes.replace(at, n, bytes.substr(from, n));
        break;
      }
      case 3:  // cut short
        bytes.resize(at);
        break;
    }
  }
  read_all(drumseg::fuzz::write_scratch("damaged.h5", reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  return 0;
}
#endif
