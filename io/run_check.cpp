#include "run_check.h"

#include <H5Cpp.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "hdf5_reader.h"
#include "in_situ_records.h"
#include "sim/frame_digest.h"
#include "sim/hdf5_io.h"
#include "sim/trajectory_layout.h"

namespace drumseg::io {

namespace layout = sim::layout;
using H5::PredType;

namespace {

// Each frame's spin rows against kSpinDigest; returns the frames that match.
long check_spins(const std::string& path, long frames, RunCheck& r, size_t max_findings) {
  return sim::hdf5::with_hdf5_errors(path, [&] {
    const H5::H5File f(path, H5F_ACC_RDONLY);
    const std::string spins(layout::kAngularVelocity), digests(layout::kSpinDigest);
    const H5::DataSet value = f.openDataSet(spins + "/" + layout::kValue);
    const H5::DataSet step = f.openDataSet(spins + "/" + layout::kStep), time = f.openDataSet(spins + "/" + layout::kTime);
    const H5::DataSet digest = f.openDataSet(digests + "/" + layout::kValue);
    const std::vector<hsize_t> dims = sim::hdf5::dims_of(value);
    if (dims.size() != 3 || dims[2] != 3) throw std::runtime_error(path + ": " + spins + "/value is not [frames][N][3]");
    const auto n_digests = static_cast<long>(sim::hdf5::dims_of(digest).at(0));
    const long count = std::min({frames, static_cast<long>(dims[0]), n_digests});
    const auto steps = sim::hdf5::read_all<int64_t>(step, PredType::NATIVE_INT64);
    const auto times = sim::hdf5::read_all<double>(time, PredType::NATIVE_DOUBLE);
    const auto stored = sim::hdf5::read_all<uint64_t>(digest, PredType::NATIVE_UINT64);
    if (static_cast<long>(std::min(steps.size(), times.size())) < count)
      throw std::runtime_error(path + ": " + spins + " has fewer steps or times than rows");
    std::vector<float> rows(dims[1] * 3);
    long matched = 0;
    for (long k = 0; k < count; ++k) {
      try {
        hsize_t offset[3] = {static_cast<hsize_t>(k), 0, 0}, size[3] = {1, dims[1], 3};
        H5::DataSpace file_space = value.getSpace();
        file_space.selectHyperslab(H5S_SELECT_SET, size, offset);
        value.read(rows.data(), PredType::NATIVE_FLOAT, H5::DataSpace(3, size), file_space);
        sim::FrameDigest d(steps[static_cast<size_t>(k)], times[static_cast<size_t>(k)]);
        d.add(rows.data(), rows.size());
        if (d.value() == stored[static_cast<size_t>(k)])
          ++matched;
        else if (r.damage.size() < max_findings)
          r.damage.push_back(path + ": frame " + std::to_string(k) + ": its spins do not match their digest");
      } catch (const H5::Exception& e) {
        if (r.damage.size() < max_findings)
          r.damage.push_back(path + ": frame " + std::to_string(k) + ": reading " + spins +
                             "/value: " + sim::hdf5::error_text(e));
      }
    }
    return matched;
  });
}

template <class F>
void finding(RunCheck& r, size_t max_findings, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    if (r.damage.size() < max_findings) r.damage.push_back(e.what());
  } catch (const H5::Exception& e) {  // the readers name theirs; this is a last guard
    if (r.damage.size() < max_findings) r.damage.push_back(sim::hdf5::error_text(e));
  }
}

}  // namespace

RunCheck check_run(const std::string& path, size_t max_findings) {
  RunCheck r;
  std::optional<Hdf5FrameSource> frames;
  finding(r, max_findings, [&] {
    frames.emplace(path, [&](const std::string& w) { r.notes.push_back(w); });
  });
  if (!frames) return r;  // the root, the grains or /parameters
  r.complete = frames->complete();
  r.frames_stored = frames->frames();
  sim::hdf5::with_hdf5_errors(path, [&] { r.format = sim::hdf5::file_format(H5::H5File(path, H5F_ACC_RDONLY)); });
  if (r.format < layout::kFirstFormatWithFrameDigests) r.unchecked.push_back("frames (no frame digests)");
  if (r.format < layout::kFirstFormatWithSeriesDigests)
    r.unchecked.push_back("spins, wall-contact samples and in-situ groups (no digests)");

  Frame fr;
  for (long k = 0; k < r.frames_stored; ++k)
    finding(r, max_findings, [&] { r.frames += frames->next(fr) ? 1 : 0; });
  if (r.format >= layout::kFirstFormatWithSeriesDigests)
    finding(r, max_findings, [&] { r.spin_rows = check_spins(path, r.frames_stored, r, max_findings); });

  finding(r, max_findings, [&] {
    Hdf5WallContactSource walls(path);
    WallContactBlock b;
    while (walls.next(b)) r.wall_rows += static_cast<long>(b.size());
  });
  for (const InSituFrame frame : {InSituFrame::lab, InSituFrame::drum})
    finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_flow_record(path, frame) ? 1 : 0; });
  finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_wall_map_record(path) ? 1 : 0; });
  finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_wall_drive(path) ? 1 : 0; });
  return r;
}

}  // namespace drumseg::io
