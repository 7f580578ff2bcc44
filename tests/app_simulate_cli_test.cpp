// End-to-end tests of `drumseg simulate`: a short run writes a readable H5MD
// file and XDMF sidecar; bad input fails with one line and exit 2; outputs
// are never overwritten without --force; a run killed with SIGKILL leaves a
// readable file and --resume finishes it bitwise equal to an uninterrupted run.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <H5Cpp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <chrono>
#include <thread>
#include <tuple>
#include <vector>

#include "cli_runner.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_reader.h"

namespace drumseg {
namespace {

using testing::Result;
using testing::TempDir;
using testing::run_drumseg;
namespace fs = std::filesystem;

// Small, fast case: 60 + 60 grains.
const std::string kSmall =
    "--light.count 60 --heavy.count 60 --output.frame_interval 0.01 --output.wall_sample_interval 0.0025 --quiet";

std::vector<float> last_positions(const std::string& path, long* frames = nullptr) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  H5::DataSet ds = f.openDataSet(std::string(sim::layout::kPosition) + "/value");
  hsize_t dims[3];
  ds.getSpace().getSimpleExtentDims(dims);
  if (frames) *frames = static_cast<long>(dims[0]);
  std::vector<float> all(dims[0] * dims[1] * dims[2]);
  ds.read(all.data(), H5::PredType::NATIVE_FLOAT);
  return std::vector<float>(all.end() - static_cast<long>(dims[1] * dims[2]), all.end());
}

int root_int_attr(const std::string& path, const char* name) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  int v = -1;
  f.openGroup("/").openAttribute(name).read(H5::PredType::NATIVE_INT, &v);
  return v;
}

// Every numeric dataset of a drumseg file but the checkpoint slots (whose
// schedule differs between runs), by path, as doubles (exact for float32,
// int32 and the int64 steps).
std::map<std::string, std::vector<double>> numeric_datasets(const std::string& path) {
  H5::H5File f(path, H5F_ACC_RDONLY);
  std::vector<std::string> names;
  H5Ovisit(
      f.getId(), H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t, const char* name, const H5O_info_t* info, void* out) -> herr_t {
        if (info->type == H5O_TYPE_DATASET && std::string(name).rfind("checkpoint", 0) != 0)
          static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names);
  std::map<std::string, std::vector<double>> all;
  for (const auto& name : names) {
    H5::DataSet ds = f.openDataSet(name);
    const H5T_class_t c = ds.getTypeClass();
    if (c != H5T_INTEGER && c != H5T_FLOAT) continue;
    std::vector<double> v(static_cast<size_t>(ds.getSpace().getSimpleExtentNpoints()));
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    all[name] = std::move(v);
  }
  return all;
}

TEST(SimulateCli, ShortRunWritesH5mdAndXdmf) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  const Result r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.1 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  long frames = 0;
  const auto x = last_positions(out, &frames);
  EXPECT_EQ(frames, 11);  // t = 0, 0.01, ..., 0.1
  EXPECT_EQ(x.size(), 120u * 3);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
  H5::H5File f(out, H5F_ACC_RDONLY);
  hsize_t rows = 0;
  f.openDataSet(std::string(sim::layout::kWallContacts) + "/theta").getSpace().getSimpleExtentDims(&rows);
  EXPECT_GT(rows, 40u) << "40 samples, grains touch the cylinder in each";
  EXPECT_TRUE(f.nameExists("/h5md"));
  EXPECT_TRUE(f.nameExists(sim::layout::kSpecies));
  const std::string xdmf = testing::slurp(dir / "run.xdmf");
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xdmf.find("run.h5:/particles/grains/position/value"), std::string::npos);
}

// Time to result of an extended run counts both segments: the file's wall
// seconds grow with the extension (a quarter of the first segment's length,
// so a total that kept only the last segment would shrink) and its
// particle-steps are those of the whole run.
TEST(SimulateCli, ExtendedRunKeepsTheWallTimeOfEverySegment) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.4 --out " + out).code, 0);
  const auto first = sim::read_parameters(out);
  const double wall1 = std::stod(first.at("run.wall_seconds"));
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.5 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto both = sim::read_parameters(out);
  EXPECT_GT(std::stod(both.at("run.wall_seconds")), wall1);
  const double steps = std::stod(both.at("run.loop_particle_steps"));
  EXPECT_NEAR(steps, 120.0 * std::round(0.5 / std::stod(both.at("run.dt"))), 1.0);
  EXPECT_NEAR(std::stod(both.at("run.particle_steps_per_second")), steps / std::stod(both.at("run.wall_seconds")),
              1e-6 * steps);
}

// Where the chunk of `ds` that holds its row `row` lies in the file.
struct ChunkPlace {
  haddr_t address = 0;
  hsize_t bytes = 0;
};
ChunkPlace chunk_at(const H5::DataSet& ds, hsize_t row) {
  const int rank = ds.getSpace().getSimpleExtentNdims();
  std::vector<hsize_t> chunk(static_cast<size_t>(rank)), coord(chunk.size(), 0);
  ds.getCreatePlist().getChunk(rank, chunk.data());
  coord[0] = row - row % chunk[0];
  unsigned mask = 0;
  ChunkPlace p;
  if (H5Dget_chunk_info_by_coord(ds.getId(), coord.data(), &mask, &p.address, &p.bytes) < 0) p.bytes = 0;
  return p;
}

// Flips one byte of the chunk of `dataset` that holds its row `row`, at
// `offset` bytes into the chunk; row -1: the chunk's last element, which lies
// past the dataset's last row (asserted).
void flip_in_chunk(const std::string& path, const std::string& dataset, long row, hsize_t offset = 0) {
  haddr_t address = 0;
  hsize_t bytes = 0;
  {
    H5::H5File f(path, H5F_ACC_RDONLY);
    const H5::DataSet ds = f.openDataSet(dataset);
    const int rank = ds.getSpace().getSimpleExtentNdims();
    std::vector<hsize_t> dims(static_cast<size_t>(rank)), chunk(dims.size());
    ds.getSpace().getSimpleExtentDims(dims.data());
    ds.getCreatePlist().getChunk(rank, chunk.data());
    hsize_t row_bytes = ds.getDataType().getSize();
    for (size_t k = 1; k < dims.size(); ++k) row_bytes *= dims[k];
    if (row < 0) {
      ASSERT_NE(dims[0] % chunk[0], 0u) << dataset << ": its last chunk is full";
      row = static_cast<long>(dims[0] - 1);
      offset = (chunk[0] - 1) * row_bytes;
    }
    const ChunkPlace place = chunk_at(ds, static_cast<hsize_t>(row));
    address = place.address;
    bytes = place.bytes;
    ASSERT_GT(bytes, 0u) << dataset;
    ASSERT_LT(offset, bytes) << dataset;
  }
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(address + offset));
  char b = 0;
  io.read(&b, 1);
  b = static_cast<char>(~b);
  io.seekp(static_cast<std::streamoff>(address + offset));
  io.write(&b, 1);
}

// A kill can cut the write of a chunk and leave its checksum stale while
// every row the run keeps is intact (here: bytes past the rows written, and
// the in-situ map that each checkpoint rewrites whole). --resume must not
// stop at those chunks (HDF5 reads a chunk before writing part of it or
// shrinking through it), and leaves every dataset readable with its check.
TEST(SimulateCli, ResumeGoesThroughChunksAKilledWriteLeftUnsealed) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  for (const std::string series : {"/particles/grains/position/time", "/observables/drum_phase/value",
                                   "/observables/wall_contacts/fn"})
    flip_in_chunk(out, series, -1);  // past the rows written: those stay intact
  flip_in_chunk(out, std::string(sim::layout::kWallMap) + "/count", 0, 8 * 17);  // rewritten whole
  EXPECT_THROW(numeric_datasets(out), H5::Exception) << "the flips must break checksums";

  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, std::vector<double>> all;
  ASSERT_NO_THROW(all = numeric_datasets(out));
  const auto& t = all.at("particles/grains/position/time");
  ASSERT_EQ(t.size(), 31u);
  // Frames at the step nearest each 0.01 s (sim/schedule.h): within dt/2.
  const double dt = std::stod(sim::read_parameters(out).at("run.dt"));
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], 0.01 * static_cast<double>(k), dt / 2 + 1e-12) << k;
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
}

// A disk that fills stops a run at a checkpoint before any write can fail
// (HDF5 cannot recover a file from a failed write: it crashed at exit): one
// line naming the disk, exit 1, a file that resumes once there is room. A
// disk already short of the reserve runs nothing. The reserve is set here
// to leave the run 3 MB of the disk's free space (it writes about 7 MB;
// other writers to the disk only make it stop sooner).
// Serial: the free space it reserves against is the disk's, which tests
// running beside it would fill and free.
TEST(SimulateCliSerial, AFullDiskStopsTheRunAtACheckpoint) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  const std::string exe = std::string("'") + DRUMSEG_EXE + "' ";
  const auto reserve_leaving = [&](double bytes) {
    return "DRUMSEG_DISK_RESERVE_BYTES=" +
           std::to_string(static_cast<double>(std::filesystem::space(dir.path()).available) - bytes) + " ";
  };
  const auto run_with = [&](const std::string& env, const std::string& args) {
    const std::string cmd = env + exe + args + " >/dev/null 2>'" + (dir / "err").string() + "'";
    const int status = std::system(cmd.c_str());
    return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(dir / "err"));
  };
  const std::string run = "simulate --light.count 60 --heavy.count 60 --output.frame_interval 0.0005 --quiet ";
  auto [code, err] = run_with("DRUMSEG_DISK_RESERVE_BYTES=1e18 ", run + "--duration 1 --out " + out);
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find("nothing was run"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));

  std::tie(code, err) = run_with(reserve_leaving(3e6), run + "--duration 1 --out " + out);
  EXPECT_EQ(code, 1) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("free, less than the"), std::string::npos) << err;
  EXPECT_NE(err.find("continue with --resume"), std::string::npos) << err;
  long frames = 0;
  last_positions(out, &frames);
  EXPECT_GT(frames, 1);
  EXPECT_LT(frames, 2001) << "stopped before the end";
  std::tie(code, err) = run_with("DRUMSEG_DISK_RESERVE_BYTES=0 ", "simulate --quiet --resume --out " + out);
  EXPECT_EQ(code, 0) << err;
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
  last_positions(out, &frames);
  EXPECT_EQ(frames, 2001);
}

// A run of one frame has no transport Q̄ (no two frames at one phase):
// classify says so rather than print a number where there is none.
TEST(SimulateCli, AOneFrameRunHasNoQbar) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.005 --out " + out).code, 0);
  const Result r = run_drumseg(dir, "classify " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Qbar: none (transport: no samples in the window)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
}

// Zeroes chunk k of a dataset on disk, as a failed sector would; false when
// the dataset has no such chunk.
bool zero_chunk(const std::string& path, const std::string& dataset, hsize_t k) {
  ChunkPlace place;
  {
    H5::H5File f(path, H5F_ACC_RDONLY);
    place = chunk_at(f.openDataSet(dataset), k);
  }
  if (place.bytes == 0) return false;
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  io.seekp(static_cast<std::streamoff>(place.address));
  const std::string zeros(place.bytes, '\0');
  io.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
  return static_cast<bool>(io);
}

// A frame's chunk zeroed on disk (a failed sector, a sparse copy) passes
// Fletcher-32, whose sum of zeros is zero: the frames are deflated, so it is
// a read error naming the dataset, not a bed of grains at the origin.
TEST(SimulateCli, AZeroedFrameIsAReadErrorNotNumbers) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.1 --out " + out).code, 0);
  ASSERT_TRUE(zero_chunk(out, "/particles/grains/position/value", 5));
  const Result r = run_drumseg(dir, "classify " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("position"), std::string::npos) << r.err;
}

// The in-situ results are deflated too: a zeroed chunk of the wall drive's
// friction sums is a read error, not a drive of 0 ± 0.
TEST(SimulateCli, AZeroedWallDriveIsAReadErrorNotZero) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  ASSERT_TRUE(zero_chunk(out, std::string(drumseg::sim::layout::kWallDrive) + "/friction", 0));
  const Result r = run_drumseg(dir, "classify " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("reading /observables/wall_drive/friction: "), std::string::npos) << r.err;
}

// Each in-situ group carries a digest of its contents (format 5): one value
// changed under a valid checksum (rewritten through HDF5, which computes a
// fresh Fletcher-32, as a redirected chunk pointer would pass) is refused by
// the readers naming the group; before, the report read the changed value.
TEST(SimulateCli, AnInSituValueChangedUnderAValidChecksumFailsItsGroupDigest) {
  namespace layout = drumseg::sim::layout;
  TempDir dir;
  const auto run = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + run).code, 0);
  const std::pair<const char*, const char*> places[] = {{layout::kFlowRateLab, layout::kFlowMean},
                                                        {layout::kFlowRateDrum, layout::kFlowMean},
                                                        {layout::kWallMap, "count"},
                                                        {layout::kWallDrive, "friction"}};
  int copy = 0;
  for (const auto& [group, dataset] : places) {
    const auto out = (dir / ("changed" + std::to_string(++copy) + ".h5")).string();
    std::filesystem::copy_file(run, out);
    {
      H5::H5File f(out, H5F_ACC_RDWR);
      H5::DataSet ds = f.openGroup(group).openDataSet(dataset);
      std::vector<double> v(static_cast<size_t>(ds.getSpace().getSimpleExtentNpoints()));
      ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
      v.at(0) += 1.0;
      ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    }
    const Result r = run_drumseg(dir, "analyze " + out + " --out " + (dir / "a").string() + " --force");
    EXPECT_EQ(r.code, 1) << group << ": " << r.out;
    EXPECT_NE(r.err.find(std::string(group) + " does not match its digest"), std::string::npos) << r.err;
    // In a run that did not finish (killed while a checkpoint rewrote the
    // group) the record is left out with a warning; the frames are analysed.
    {
      H5::H5File f(out, H5F_ACC_RDWR);
      const int complete = 0;
      f.openGroup("/").openAttribute(layout::kCompleteAttr).write(H5::PredType::NATIVE_INT, &complete);
    }
    const Result k = run_drumseg(dir, "analyze " + out + " --out " + (dir / "a").string() + " --force");
    EXPECT_EQ(k.code, 0) << group << ": " << k.err;
    EXPECT_NE(k.err.find("the run did not finish: its in-situ record is left out"), std::string::npos) << k.err;
  }
}

// drumseg verify reads every record against its digest: an intact run is
// one line, exit 0; a spin row, a wall-contact row and an in-situ value each
// changed under a valid checksum are three findings naming them, exit 1
// (the spins have no other reader).
TEST(SimulateCli, VerifyNamesEachRecordChangedUnderAValidChecksum) {
  namespace layout = drumseg::sim::layout;
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  const Result ok = run_drumseg(dir, "verify " + out);
  EXPECT_EQ(ok.code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find(out + ": intact: format 5, complete; 21 frames, 21 with their spins;"), std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("4 in-situ groups; a valid checkpoint\n"), std::string::npos) << ok.out;
  {
    H5::H5File f(out, H5F_ACC_RDWR);
    const auto add_one = [&](const std::string& dataset, size_t at) {
      H5::DataSet ds = f.openDataSet(dataset);
      std::vector<double> v(static_cast<size_t>(ds.getSpace().getSimpleExtentNpoints()));
      ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
      v.at(at) += 1.0;
      ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
    };
    add_one(std::string(layout::kAngularVelocity) + "/value", 3 * 120 * 3 + 1);  // frame 3
    add_one(std::string(layout::kWallContacts) + "/fn", 0);                      // sample 0
    add_one(std::string(layout::kWallDrive) + "/friction", 0);
  }
  const Result bad = run_drumseg(dir, "verify " + out);
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find(out + ": damaged: 3 finding(s)"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("frame 3: its spins do not match their digest"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("wall contact sample 0 (rows 0-"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find(std::string(layout::kWallDrive) + " does not match its digest"), std::string::npos)
      << bad.out;
  EXPECT_EQ(run_drumseg(dir, "verify " + (dir / "none.h5").string()).code, 2);

  // What a finished run lacks is damage too: spin digests cut short, an in-situ group gone.
  const auto cut = (dir / "cut.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + cut).code, 0);
  {
    H5::H5File f(cut, H5F_ACC_RDWR);
    H5::DataSet d = f.openDataSet(std::string(layout::kSpinDigest) + "/value");
    const hsize_t fewer = 19;
    d.extend(&fewer);
    f.unlink(layout::kWallMap);
  }
  const Result lacking = run_drumseg(dir, "verify " + cut);
  EXPECT_EQ(lacking.code, 1) << lacking.out;
  EXPECT_NE(lacking.out.find("19 of 21 frames have their spins and spin digest"), std::string::npos) << lacking.out;
  EXPECT_NE(lacking.out.find("missing " + std::string(layout::kWallMap)), std::string::npos) << lacking.out;
}

// A chunk damaged before the last checkpoint (one flipped byte of the first
// frame's positions) is never copied into a resumed file with a fresh
// checksum: the resume refuses in one line naming the dataset, and the file
// is left as it was.
TEST(SimulateCli, ResumeRefusesAChunkDamagedBeforeTheLastCheckpoint) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  flip_in_chunk(out, "/particles/grains/position/value", 0, 20);
  const std::string before = testing::slurp(out);
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("position/value: rows 0-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot be resumed"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(out), before) << "the damaged file is left as it was";
}

// A run begun before the digests resumes without them and in its own
// format: before the frame digests (format 3) with none, before the spin,
// wall-sample and in-situ digests (format 4) with the frame digests only.
// Its copied rows have none to check, and the rows it adds carry none either
// (a digest series shorter than its rows would be refused). A run with them
// (format 5) resumes with a digest for every frame, spin row and wall
// sample, which classify checks.
TEST(SimulateCli, ResumeKeepsTheDigestsOrTheirAbsence) {
  namespace layout = drumseg::sim::layout;
  TempDir dir;
  const auto rows = [](const H5::H5File& f, const std::string& dataset) {
    hsize_t dims[2] = {0, 0};
    f.openDataSet(dataset).getSpace().getSimpleExtentDims(dims);
    return dims[0];
  };
  const std::string walls = std::string(layout::kWallContacts) + "/";
  for (const int format : {5, 4, 3}) {
    const auto out = (dir / ("format" + std::to_string(format) + ".h5")).string();
    ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
    {
      H5::H5File f(out, H5F_ACC_RDWR);
      EXPECT_EQ(root_int_attr(out, layout::kFormatAttr), 5);
      if (format < 5) {  // as a run begun before the series digests
        f.unlink(layout::kSpinDigest);
        f.unlink(walls + layout::kWallBlockEnd);
        f.unlink(walls + layout::kWallBlockDigest);
        for (const char* g : {layout::kFlowRateLab, layout::kFlowRateDrum, layout::kWallMap, layout::kWallDrive})
          f.openGroup(g).removeAttr(layout::kGroupDigestAttr);
      }
      if (format < 4) f.unlink(layout::kFrameDigest);
      f.openGroup("/").openAttribute(layout::kFormatAttr).write(H5::PredType::NATIVE_INT, &format);
    }
    const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    {
      H5::H5File f(out, H5F_ACC_RDONLY);
      EXPECT_EQ(root_int_attr(out, layout::kFormatAttr), format);
      ASSERT_EQ(f.nameExists(layout::kFrameDigest), format >= 4);
      ASSERT_EQ(f.nameExists(layout::kSpinDigest), format >= 5);
      ASSERT_EQ(f.nameExists(walls + layout::kWallBlockDigest), format >= 5);
      for (const char* g : {layout::kFlowRateLab, layout::kFlowRateDrum, layout::kWallMap, layout::kWallDrive})
        EXPECT_EQ(f.openGroup(g).attrExists(layout::kGroupDigestAttr), format >= 5) << g;
      const hsize_t frames = rows(f, "/particles/grains/position/time");
      EXPECT_EQ(frames, 31u);
      if (format >= 4) EXPECT_EQ(rows(f, std::string(layout::kFrameDigest) + "/value"), frames);
      if (format >= 5) {
        EXPECT_EQ(rows(f, std::string(layout::kSpinDigest) + "/value"), frames);
        const hsize_t samples = rows(f, walls + layout::kWallBlockDigest);
        EXPECT_GE(samples, 50u) << "samples every 2.5 ms (of those with wall contacts)";
        EXPECT_EQ(rows(f, walls + layout::kWallBlockEnd), samples);
        std::vector<int64_t> end(samples);
        f.openDataSet(walls + layout::kWallBlockEnd).read(end.data(), H5::PredType::NATIVE_INT64);
        EXPECT_EQ(static_cast<hsize_t>(end.back()), rows(f, walls + "grain")) << "every row in a sample";
      }
    }
    const Result c = run_drumseg(dir, "classify " + out);
    EXPECT_EQ(c.code, 0) << c.err;
    const Result v = run_drumseg(dir, "verify " + out);
    EXPECT_EQ(v.code, 0) << v.out;
  }
  // A format-5 run that has lost its spin digests is damaged, not resumed as format 4.
  const auto out = (dir / "lost.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  H5::H5File(out, H5F_ACC_RDWR).unlink(layout::kSpinDigest);
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("missing /observables/spin_digest (format 5 has it)"), std::string::npos) << r.err;
}

// A dataset whose header says another row shape (here: one grain more) is
// refused, not copied byte for byte as the run's rows.
TEST(SimulateCli, ResumeRefusesADatasetOfAnotherShape) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  {
    H5::H5File f(out, H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/particles/grains/position");
    std::vector<hsize_t> dims(3), max_dims(3);
    g.openDataSet("value").getSpace().getSimpleExtentDims(dims.data(), max_dims.data());
    g.unlink("value");
    dims[1] += 1;
    max_dims[1] = dims[1];
    H5::DSetCreatPropList props;
    const hsize_t chunk[3] = {1, dims[1], 3};
    props.setChunk(3, chunk);
    const std::vector<float> zeros(dims[0] * dims[1] * 3, 0.5f);
    g.createDataSet("value", H5::PredType::IEEE_F32LE, H5::DataSpace(3, dims.data(), max_dims.data()), props)
        .write(zeros.data(), H5::PredType::NATIVE_FLOAT);
  }
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.3 --out " + out);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("position/value has rows of shape"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot be resumed"), std::string::npos) << r.err;
}

// A run cut short by any of its last 400 bytes (a full disk, a copy stopped
// early) is refused or read, never a crash: HDF5's C++ read of a string
// whose heap is cut took strlen of NULL (a cut of 100 bytes did it).
TEST(SimulateCli, ACutFileIsRefusedOrReadNeverACrash) {
  TempDir dir;
  const auto whole = (dir / "run.h5").string(), cut = (dir / "cut.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + whole).code, 0);
  const auto size = std::filesystem::file_size(whole);
  for (std::uintmax_t bytes = 10; bytes <= 400; bytes += 10) {
    std::filesystem::copy_file(whole, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, size - bytes);
    const Result c = run_drumseg(dir, "classify " + cut);
    EXPECT_TRUE(c.code == 0 || c.code == 1 || c.code == 2) << bytes << " bytes cut: classify exit " << c.code << c.err;
    const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.25 --out " + cut);
    EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << bytes << " bytes cut: resume exit " << r.code << r.err;
  }
}

// A run held open by its writer (HDF5's flock, taken here on a descriptor of
// the test's own) is neither read nor resumed, in one line that says why,
// and its file is left as it was.
TEST(SimulateCli, ARunBeingWrittenIsNamedAsSuch) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.1 --out " + out).code, 0);
  const std::string before = testing::slurp(out);
  const int writer = ::open(out.c_str(), O_RDWR);
  ASSERT_GE(writer, 0);
  ASSERT_EQ(::flock(writer, LOCK_EX | LOCK_NB), 0);
  for (const std::string& args : {"classify " + out, "simulate --quiet --resume --duration 0.2 --out " + out}) {
    const Result r = run_drumseg(dir, args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("open for writing in another process"), std::string::npos) << r.err;
  }
  ::close(writer);
  EXPECT_EQ(testing::slurp(out), before);
  // A reader's lock (shared) is no writer's: the resume goes on.
  const int reader = ::open(out.c_str(), O_RDONLY);
  ASSERT_GE(reader, 0);
  ASSERT_EQ(::flock(reader, LOCK_SH | LOCK_NB), 0);
  const Result r = run_drumseg(dir, "simulate --quiet --resume --duration 0.2 --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  ::close(reader);
}

// The text of /parameters lies in each attribute, under its object header's
// checksum: a run has no global heap (HDF5's store of variable-length
// strings, without a checksum; one flipped byte in it crashed every read in
// H5HG_read). Bytes flipped anywhere in the file (every 1/150 of it) give a
// result or one error, never a crash or a hang.
TEST(SimulateCli, NoFlippedByteCrashesAReadAndNoStringIsInTheGlobalHeap) {
  TempDir dir;
  const auto out = (dir / "run.h5").string(), damaged = (dir / "damaged.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  const std::string bytes = testing::slurp(out);
  EXPECT_EQ(bytes.find("GCOL"), std::string::npos) << "a global heap collection";
  EXPECT_EQ(drumseg::sim::read_parameters(out).at("contact.friction"), "0.28");
  for (int k = 0; k < 150; ++k) {
    std::string changed = bytes;
    const size_t at = changed.size() * k / 150;
    changed[at] = static_cast<char>(changed[at] ^ 0x5a);
    {
      std::ofstream f(damaged, std::ios::binary | std::ios::trunc);
      f << changed;
    }
    const Result r = run_drumseg(dir, "classify " + damaged);
    EXPECT_TRUE(r.code == 0 || r.code == 1) << "byte " << at << " flipped: classify exit " << r.code << r.err;
  }
}

// A zeroed global heap (where an older run's variable-length strings of
// /parameters live) makes HDF5 loop for ever inside its heap parser. Every
// read of those strings is time-bounded: classify ends with one line naming
// the file, exit 1.
TEST(SimulateCli, AZeroedStringHeapEndsTheReadNotHangs) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.1 --out " + out).code, 0);
  {  // one parameter as an older drumseg wrote them all: a variable-length string
    H5::H5File f(out, H5F_ACC_RDWR);
    H5::Group p = f.openGroup(drumseg::sim::layout::kParameters);
    p.removeAttr("case.name");
    const H5::StrType vlen(H5::PredType::C_S1, H5T_VARIABLE);
    p.createAttribute("case.name", vlen, H5::DataSpace(H5S_SCALAR)).write(vlen, std::string("older"));
  }
  {
    std::string bytes = testing::slurp(out);
    const size_t at = bytes.find("GCOL");
    ASSERT_NE(at, std::string::npos) << "the file has a global heap collection";
    uint64_t size = 0;
    for (int k = 7; k >= 0; --k) size = (size << 8) | static_cast<unsigned char>(bytes[at + 8 + k]);
    ASSERT_GT(size, 16u);
    std::fstream f(out, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(at + 16));
    const std::string zeros(size - 16, '\0');
    f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
  }
  const auto err = dir / "stderr";
  const std::string cmd = "DRUMSEG_READ_TIME_BOUND=2 timeout 60 '" + std::string(DRUMSEG_EXE) + "' classify '" + out +
                          "' >/dev/null 2>'" + err.string() + "'";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string text = testing::slurp(err);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << text;
  EXPECT_LT(seconds, 30.0);
  EXPECT_NE(text.find("run.h5: reading the attributes of /parameters did not end within 2 s"), std::string::npos)
      << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

// --resume extends a run and never cuts it: a duration below the time the
// file has reached is refused (one line naming the key and the allowed
// range, exit 2, the file still complete and unchanged); resuming a run
// already at its duration says so and leaves its frames as they were.
TEST(SimulateCli, ResumeNeverShortensARunAndSaysWhenNothingIsLeft) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  ASSERT_EQ(run_drumseg(dir, "simulate " + kSmall + " --duration 0.2 --out " + out).code, 0);
  long frames = 0;
  const auto x = last_positions(out, &frames);
  ASSERT_EQ(frames, 21);

  Result r = run_drumseg(dir, "simulate --resume --duration 0.1 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("run.duration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(">= 0.2"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  long after = 0;
  EXPECT_EQ(last_positions(out, &after), x);
  EXPECT_EQ(after, 21);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
  EXPECT_EQ(sim::read_parameters(out).at("run.duration"), "0.2");

  r = run_drumseg(dir, "simulate --resume --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("is complete at t = 0.2 s; nothing to run"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("particle-steps/s"), std::string::npos) << "no rate for a run that made no step: " << r.err;
  EXPECT_EQ(last_positions(out, &after), x);
  EXPECT_EQ(after, 21);
  EXPECT_EQ(root_int_attr(out, sim::layout::kCompleteAttr), 1);
}

TEST(SimulateCli, NeverOverwritesWithoutForce) {
  TempDir dir;
  const auto out = (dir / "run.h5").string();
  std::ofstream(out) << "precious";
  Result r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.01 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(out), "precious");
  r = run_drumseg(dir, "simulate " + kSmall + " --duration 0.01 --force --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(testing::slurp(out), "precious");
}

TEST(SimulateCli, BadInputIsOneLineNamingTheKey) {
  TempDir dir;
  const auto out = (dir / "x.h5").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--contact.restitution 1.5", "contact.restitution"},
      {"--contact.restitution 0", "contact.restitution"},
      {"--contact.friction -0.1", "contact.friction"},
      {"--run.dt 1e-3", "run.dt"},
      {"--run.dt 1.5e-5 --contact.tangential paper", "tangential mode"},
      {"--plate.youngs 0", "plate.youngs"},
      {"--contact.plate_friction -0.5", "contact.plate_friction"},
      {"--contact.limit_damping 2", "contact.limit_damping"},
      {"--light.count 5000 --heavy.count 5000", "cannot fit"},
      {"--light.count -3", "light.count"},
      {"--contact.tangential coulomb", "contact.tangential"},
      {"--no.such.key 1", "no.such.key"},
      {"--threads 0", "threads = 0 is out of range; allowed: [1, 1024]"},
      // Text that is not a value of the key's type names the key and range.
      {"--run.seed -1", "run.seed = '-1' is not an integer; allowed: [0, 1.8e+19]"},
      {"--light.count abc", "light.count = 'abc' is not an integer; allowed: [0, 1e+08]"},
      {"--light.count 2.5", "light.count = '2.5' is not an integer"},
      {"--light.count 99999999999", "light.count = '99999999999' is not an integer; allowed: [0, 1e+08]"},
      {"--run.dt abc", "run.dt = 'abc' is not a finite number; allowed: (0, 1]"},
      {"--run.dt inf", "run.dt = 'inf' is not a finite number"},
      {"--config " + dir.path().string(), "--config: '" + dir.path().string() + "' is a directory"},
      {"--config /dev/zero", "--config: '/dev/zero' is not a regular file"},
      // At dt = 1e-5 s, 1/(f dt) = 5000 steps per period: 10 and 25 share a
      // factor with it (run.dt = auto chooses a count without one).
      {"--run.dt 1e-5 --output.average_every 10", "output.average_every = 10 shares a factor with the 5000 steps per vibration period"},
      {"--run.dt 1e-5 --output.average_every 25 --vibration.frequency 20", "output.average_every"},
      {"--run.dt 7.142857e-6", "output.average_every = 7 shares a factor with the 7000"},  // the default 7
  };
  for (const auto& [args, key] : cases) {
    const Result r = run_drumseg(dir, "simulate --quiet --out " + out + " " + args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(key), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  std::ofstream(dir / "case.ini") << "[contact]\nrestitution = 0.9\nbogus = 1\n";
  const Result r = run_drumseg(dir, "simulate --quiet --out " + out + " --config " + (dir / "case.ini").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("contact.bogus"), std::string::npos) << r.err;
  // A UTF-8 byte-order mark before the first section is not part of it: the
  // key after it is read (and refused here for its value).
  std::ofstream(dir / "bom.ini") << "\xEF\xBB\xBF[contact]\nrestitution = 1.5\n";
  const Result bom = run_drumseg(dir, "simulate --quiet --out " + out + " --config " + (dir / "bom.ini").string());
  EXPECT_EQ(bom.code, 2);
  EXPECT_NE(bom.err.find("contact.restitution = 1.5 is out of range"), std::string::npos) << bom.err;
}

// Number of frames the XDMF sidecar lists (it is rewritten after every
// checkpoint; the HDF5 file itself is locked while the run writes it).
int xdmf_frames(const fs::path& xdmf) {
  const std::string text = testing::slurp(xdmf);
  int n = 0;
  for (size_t at = text.find("<Time "); at != std::string::npos; at = text.find("<Time ", at + 1)) ++n;
  return n;
}

// Slots of the checkpoint marked as being written (seq = -1) in the file on
// disk; -1 when the file cannot be read. Opened without HDF5's file lock,
// so that it can look at the file of a paused writer: what it sees is what a
// kill at that moment leaves.
int slots_being_written(const std::string& path) {
  try {
    H5::FileAccPropList fapl;
    H5Pset_file_locking(fapl.getId(), false, true);
    H5::H5File f(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fapl);
    int n = 0;
    for (const char* slot : {"/checkpoint/slot0", "/checkpoint/slot1"}) {
      if (!f.nameExists(slot)) continue;
      long seq = 0;
      f.openGroup(slot).openAttribute("seq").read(H5::PredType::NATIVE_LONG, &seq);
      n += seq < 0 ? 1 : 0;
    }
    return n;
  } catch (const H5::Exception&) {
    return -1;
  }
}

// Starts `drumseg ARGS 2>ERR` in the background.
pid_t start_drumseg(const std::string& args, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string("exec '") + DRUMSEG_EXE + "' " + args + " 2>'" + err.string() + "'";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), nullptr);
    _exit(127);
  }
  return pid;
}

// kill -9 twice in a run that checkpoints every 2 ms of wall time: first at
// a random moment (a random frame, then up to 20 ms on), then, after
// --resume, inside a checkpoint write: the run is paused (SIGSTOP) at random
// moments until the file on disk has a slot marked as being written, and
// killed there. The file must be readable after each kill, and the last
// --resume must give every dataset of particles and observables bit for bit
// as the uninterrupted run (which checkpoints only at its end).
TEST(SimulateCliSlow, KilledRunIsReadableAndResumesToTheSameResult) {
  TempDir dir;
  // One-bin wall maps keep the in-situ results, written before the slot,
  // short (with 72 x 40 bins they are ~80% of a checkpoint); blocks of two
  // periods give the flow and wall-drive accumulators completed blocks.
  const std::string args = "simulate " + kSmall +
                           " --duration 0.3 --output.map_theta_bins 1 --output.map_phase_bins 1"
                           " --output.block_time 0.1"
                           " --output.checkpoint_interval ";
  const auto ref = (dir / "ref.h5").string(), cut = (dir / "cut.h5").string();
  ASSERT_EQ(run_drumseg(dir, args + "60 --out " + ref).code, 0);
  std::mt19937 rng(std::random_device{}());
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto check_readable = [&](const char* when) {
    long frames = 0;
    EXPECT_NO_THROW(last_positions(cut, &frames)) << when;
    EXPECT_GE(frames, 1) << when;
    EXPECT_EQ(root_int_attr(cut, sim::layout::kCompleteAttr), 0) << when;
    return frames;
  };

  // 1. At a random moment.
  const fs::path err = dir / "err.txt";
  pid_t pid = start_drumseg(args + "0.002 --out " + cut, err);
  ASSERT_GT(pid, 0);
  const int target = uniform(2, 12);
  int status = 0;
  for (int k = 0; k < 120000 && xdmf_frames(dir / "cut.xdmf") < target; ++k) {
    ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the run ended before frame " << target << ": "
                                                  << testing::slurp(err);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::microseconds(uniform(0, 20000)));
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const long frames_first = check_readable("after the first kill");
  EXPECT_GT(std::stod(sim::read_parameters(cut).at("run.loop_wall_seconds")), 0.0)
      << "the loop's wall time is kept at every checkpoint";

  // 2. Inside a checkpoint write.
  pid = start_drumseg("simulate --quiet --resume --out " + cut, err);
  ASSERT_GT(pid, 0);
  const int later = std::min(29, static_cast<int>(frames_first) + uniform(1, 8));
  for (int k = 0; k < 120000 && xdmf_frames(dir / "cut.xdmf") < later; ++k) {
    ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the resumed run ended before frame " << later << ": "
                                                  << testing::slurp(err);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int pauses = 0;
  bool inside = false;
  while (!inside) {
    std::this_thread::sleep_for(std::chrono::microseconds(uniform(0, 4000)));
    kill(pid, SIGSTOP);
    ASSERT_EQ(waitpid(pid, &status, WUNTRACED), pid);
    ASSERT_TRUE(WIFSTOPPED(status)) << "the resumed run ended before a kill inside a checkpoint write ("
                                    << pauses << " pauses): " << testing::slurp(err);
    ++pauses;
    inside = slots_being_written(cut) > 0;
    if (!inside) kill(pid, SIGCONT);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(slots_being_written(cut), 1) << "the kill left one slot being written";
  const long frames_second = check_readable("after the kill inside a checkpoint write");
  std::cerr << "first kill at frame >= " << target << " (" << frames_first << " frames kept), second from frame "
            << later << " after " << pauses << " pauses (" << frames_second << " frames kept)\n";

  // 3. The rest of the run.
  const Result resumed = run_drumseg(dir, "simulate --quiet --resume --out " + cut);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(root_int_attr(cut, sim::layout::kCompleteAttr), 1);
  long frames_ref = 0;
  last_positions(ref, &frames_ref);
  EXPECT_EQ(frames_ref, 31);
  // Positions, velocities, series, wall contacts and the in-situ averages
  // (continued, not restarted), bit for bit.
  const auto a = numeric_datasets(ref), b = numeric_datasets(cut);
  EXPECT_GE(a.size(), 20u);
  for (const char* group : {sim::layout::kFlowRateLab, sim::layout::kFlowRateDrum})
    EXPECT_TRUE(a.count(std::string(group + 1) + "/mean")) << group << " (both Eulerian accumulators)";
  ASSERT_TRUE(a.count("observables/wall_drive/friction"));
  EXPECT_GE(a.at("observables/wall_drive/t_start").size(), 2u) << "completed wall-drive blocks";
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, values] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(values == b.at(name)) << name << " differs";
  }
}

// `drumseg ARGS` with the kill_at_write library preloaded: killed at its
// write `kill_at` (0: never); with `count_file`, the number of writes made.
Result run_killed_at_write(const TempDir& dir, const std::string& args, long kill_at, const fs::path& count_file = {}) {
  const std::string env = "KILL_AT_WRITE=" + std::to_string(kill_at) +
                          (count_file.empty() ? "" : " KILL_AT_WRITE_COUNT='" + count_file.string() + "'") +
                          " LD_PRELOAD='" + KILL_AT_WRITE_LIB + "' ";
  const auto err = dir / "killed.err";
  const int status = std::system((env + "'" + DRUMSEG_EXE + "' " + args + " 2>'" + err.string() + "'").c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = testing::slurp(err);
  return r;
}

// A kill just before any one write of a run's file (HDF5 writes a flush in
// many pieces, so a kill between them leaves metadata half new, half old)
// resumes to the run that was never killed, bit for bit, once the first
// checkpoint is complete; before that, the resume says in one line that the
// run must start again. The kills are spread over the run's writes (every
// 2 ms of wall time a checkpoint, so most fall into one).
TEST(SimulateCliSlow, AKillBeforeAnyWriteResumesToTheRunNeverKilled) {
  TempDir dir;
  const std::string args = "simulate " + kSmall +
                           " --duration 0.3 --output.map_theta_bins 1 --output.map_phase_bins 1"
                           " --output.block_time 0.1 --output.checkpoint_interval 0.002 --out ";
  const auto ref = (dir / "ref.h5").string(), cut = (dir / "cut.h5").string();
  const fs::path count = dir / "writes.txt";
  ASSERT_EQ(run_killed_at_write(dir, args + ref, 0, count).code, 0);
  const long writes = std::stol(testing::slurp(count));
  ASSERT_GT(writes, 2000) << "checkpoints every 2 ms";
  const auto a = numeric_datasets(ref);

  ASSERT_EQ(run_killed_at_write(dir, args + cut, 2).code, 128 + SIGKILL);
  Result r = run_drumseg(dir, "simulate --quiet --resume --out " + cut);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("start the run again"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  std::mt19937 rng(std::random_device{}());
  const int trials = 16;
  int killed = 0;
  for (int k = 0; k < trials; ++k) {
    fs::remove(cut);
    const long at = writes / 8 + k * (3 * writes / 4) / trials +
                    std::uniform_int_distribution<long>(0, writes / (2 * trials))(rng);
    const Result run = run_killed_at_write(dir, args + cut, at);
    if (run.code == 0) continue;  // this run made fewer writes
    ASSERT_EQ(run.code, 128 + SIGKILL) << run.err;
    ++killed;
    r = run_drumseg(dir, "simulate --quiet --resume --out " + cut);
    ASSERT_EQ(r.code, 0) << "killed before write " << at << " of " << writes << ": " << r.err;
    ASSERT_EQ(root_int_attr(cut, sim::layout::kCompleteAttr), 1);
    const auto b = numeric_datasets(cut);
    ASSERT_EQ(a.size(), b.size()) << "killed before write " << at;
    for (const auto& [name, values] : a) {
      ASSERT_TRUE(b.count(name)) << name;
      EXPECT_TRUE(values == b.at(name)) << name << " differs after a kill before write " << at;
    }
  }
  EXPECT_GE(killed, trials / 2) << "most runs must have been killed";
}

// A stop request during the fill (a pour of 2 x 1200 grains takes tens of
// seconds) ends the run within a pour batch: exit 130, no file.
TEST(SimulateCliSlow, StopDuringTheFillExitsAt130AndWritesNothing) {
  TempDir dir;
  const auto out = (dir / "fill.h5").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = std::string("exec '") + DRUMSEG_EXE +
                            "' simulate --light.count 1200 --heavy.count 1200 --duration 1 --out " + out +
                            " 2> " + (dir / "err.txt").string();
    execl("/bin/sh", "sh", "-c", cmd.c_str(), nullptr);
    _exit(127);
  }
  // Up to 60 s for the first batch: a loaded machine starts slowly.
  for (int k = 0; k < 2400 && testing::slurp(dir / "err.txt").find("pouring") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const auto t_stop = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_stop).count();
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_LT(seconds, 20.0) << "the stop waited for the whole fill";
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(testing::slurp(dir / "err.txt").find("interrupted while filling"), std::string::npos);
}

}  // namespace
}  // namespace drumseg
