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

void add(RunCheck& r, std::vector<std::string>& to, std::string line, size_t max_findings) {
  if (&to == &r.damage && r.damage.size() >= max_findings) {
    r.more = true;
    return;
  }
  to.push_back(std::move(line));
}

template <class F>
void finding(RunCheck& r, size_t max_findings, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    add(r, r.damage, e.what(), max_findings);
  } catch (const H5::Exception& e) {  // the readers name theirs; this is a last guard
    add(r, r.damage, sim::hdf5::error_text(e), max_findings);
  }
}

// Element k of a 1-d dataset.
template <class T>
T element(const H5::DataSet& ds, const H5::DataType& type, hsize_t k) {
  const hsize_t one = 1;
  H5::DataSpace space = ds.getSpace();
  space.selectHyperslab(H5S_SELECT_SET, &one, &k);
  T v{};
  ds.read(&v, type, H5::DataSpace(1, &one), space);
  return v;
}

// Each stored frame's spin rows against kSpinDigest; returns the frames that match.
long check_spins(const std::string& path, long frames, size_t grains, bool complete, RunCheck& r, size_t max_findings) {
  return sim::hdf5::with_hdf5_errors(path, [&] {
    const H5::H5File f(path, H5F_ACC_RDONLY);
    const std::string spins(layout::kAngularVelocity), digests(layout::kSpinDigest);
    const H5::DataSet value = f.openDataSet(spins + "/" + layout::kValue);
    const H5::DataSet step = f.openDataSet(spins + "/" + layout::kStep), time = f.openDataSet(spins + "/" + layout::kTime);
    const H5::DataSet digest = f.openDataSet(digests + "/" + layout::kValue);
    const std::vector<hsize_t> dims = sim::hdf5::dims_of(value);
    if (dims.size() != 3 || dims[1] != grains || dims[2] != 3)
      throw std::runtime_error(path + ": " + spins + "/value is not [frames][" + std::to_string(grains) + "][3]");
    const long stored = static_cast<long>(std::min({dims[0], sim::hdf5::dims_of(step).at(0), sim::hdf5::dims_of(time).at(0),
                                                    sim::hdf5::dims_of(digest).at(0)}));
    // A kill between a frame's digest and its spins' leaves the last without;
    // a finished run has every one.
    if (stored < frames) {
      const std::string line = path + ": " + std::to_string(stored) + " of " + std::to_string(frames) +
                               " frames have their spins and spin digest";
      add(r, !complete && stored == frames - 1 ? r.notes : r.damage, line, max_findings);
    }
    const long count = std::min(frames, stored);
    std::vector<float> rows(grains * 3);
    long matched = 0;
    for (long k = 0; k < count; ++k) {
      try {
        const auto at = static_cast<hsize_t>(k);
        hsize_t offset[3] = {at, 0, 0}, size[3] = {1, grains, 3};
        H5::DataSpace file_space = value.getSpace();
        file_space.selectHyperslab(H5S_SELECT_SET, size, offset);
        value.read(rows.data(), PredType::NATIVE_FLOAT, H5::DataSpace(3, size), file_space);
        sim::FrameDigest d(element<int64_t>(step, PredType::NATIVE_INT64, at),
                           element<double>(time, PredType::NATIVE_DOUBLE, at));
        d.add(rows.data(), rows.size());
        if (d.value() == element<uint64_t>(digest, PredType::NATIVE_UINT64, at))
          ++matched;
        else
          add(r, r.damage, path + ": frame " + std::to_string(k) + ": its spins do not match their digest", max_findings);
      } catch (const H5::Exception& e) {
        add(r, r.damage, path + ": frame " + std::to_string(k) + ": reading " + spins + ": " + sim::hdf5::error_text(e),
            max_findings);
      }
    }
    return matched;
  });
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
  finding(r, max_findings, [&] {
    sim::hdf5::with_hdf5_errors(path, [&] { r.format = sim::hdf5::file_format(H5::H5File(path, H5F_ACC_RDONLY)); });
  });
  const bool series_digests = r.format >= layout::kFirstFormatWithSeriesDigests;
  if (r.format < layout::kFirstFormatWithFrameDigests) r.unchecked.push_back("frames (no frame digests)");
  if (!series_digests) r.unchecked.push_back("spins, wall-contact samples and in-situ groups (no digests)");

  Frame fr;
  for (long k = 0; k < r.frames_stored; ++k)
    finding(r, max_findings, [&] { r.frames += frames->next(fr) ? 1 : 0; });
  if (series_digests)
    finding(r, max_findings, [&] {
      r.spin_rows = check_spins(path, r.frames_stored, frames->grains().size(), r.complete, r, max_findings);
    });

  finding(r, max_findings, [&] {
    Hdf5WallContactSource walls(path);
    WallContactBlock b;
    while (walls.next(b)) r.wall_rows += static_cast<long>(b.size());
    if (walls.sampled() && walls.stored_rows() > walls.rows()) {
      const std::string line = path + ": " + std::to_string(walls.stored_rows() - walls.rows()) +
                               " wall contact rows after the last sample with a digest";
      add(r, r.complete ? r.damage : r.notes, line, max_findings);  // a kill can cut the last sample
    }
  });

  if (series_digests) {  // every group there, each matching its digest
    for (const char* group : {layout::kFlowRateLab, layout::kFlowRateDrum, layout::kWallMap, layout::kWallDrive})
      finding(r, max_findings, [&] {
        sim::hdf5::with_hdf5_errors(path, [&] {
          const H5::H5File f(path, H5F_ACC_RDONLY);
          if (!f.nameExists(group)) throw std::runtime_error(path + ": missing " + std::string(group));
          sim::hdf5::check_group_seal(f.openGroup(group), path, true);
        });
        ++r.in_situ_groups;
      });
  } else {
    for (const InSituFrame frame : {InSituFrame::lab, InSituFrame::drum})
      finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_flow_record(path, frame) ? 1 : 0; });
    finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_wall_map_record(path) ? 1 : 0; });
    finding(r, max_findings, [&] { r.in_situ_groups += read_in_situ_wall_drive(path) ? 1 : 0; });
  }
  return r;
}

}  // namespace drumseg::io
