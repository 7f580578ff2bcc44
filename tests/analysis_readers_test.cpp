// Readers: drumseg HDF5 round trip through sim::TrajectoryWriter (drum-frame
// positions, lab vertical velocity, wall contacts), LAMMPS dumps plain and
// gzip (columns by header, atoms sorted by id, ITEM: TIME or TIMESTEP x dt,
// lab to drum frame, species from types, mass, radius), and bad files:
// missing columns, inconsistent atom counts, duplicate ids, a truncated last
// frame or gzip stream (skipped with a warning), no species information;
// the line reader's chunks (decompressed in their own thread) join into the
// file's lines whatever the chunk size.
#include <gtest/gtest.h>
#include <zlib.h>

#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "io/dump_reader.h"
#include "io/hdf5_reader.h"
#include "io/line_reader.h"
#include "io/open_trajectory.h"
#include "sim/hdf5_io.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_writer.h"
#include "analysis_synthetic.h"

namespace {

namespace fs = std::filesystem;
using namespace drumseg::analysis;
using namespace drumseg::io;
constexpr double kPi = std::numbers::pi;

class Readers : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device seed;
    dir_ = fs::temp_directory_path() / ("drumseg-readers-" + std::to_string(seed()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text, bool gzip = false) const {
    const std::string path = file(name);
    if (gzip) {
      gzFile gz = gzopen(path.c_str(), "wb");
      gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
      gzclose(gz);
    } else {
      std::ofstream(path, std::ios::binary) << text;
    }
    return path;
  }
  // A warning sink that records.
  WarningSink recorder() {
    return [this](const std::string& w) { warnings_.push_back(w); };
  }
  std::vector<std::string> warnings_;
  fs::path dir_;
};

// A three-atom dump frame; atoms listed in the order given.
std::string frame_text(long step, const std::string& header, const std::vector<std::string>& atoms,
                       double time = -1) {
  std::ostringstream s;
  s << "ITEM: TIMESTEP\n" << step << "\n";
  if (time >= 0) s << "ITEM: TIME\n" << time << "\n";
  s << "ITEM: NUMBER OF ATOMS\n" << atoms.size() << "\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
    << "ITEM: ATOMS " << header << "\n";
  for (const auto& a : atoms) s << a << "\n";
  return s.str();
}

TEST_F(Readers, Hdf5RoundTripInTheDrumFrame) {
  drumseg::sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 2;
  const std::vector<int> species{1, 0, 1};
  const std::vector<double> radius{0.002, 0.002, 0.0021}, mass{2.6e-4, 8.4e-5, 2.9e-4};
  const std::string path = file("run.h5");
  {
    drumseg::sim::TrajectoryWriter w(path, c, species, radius, mass, false);
    std::vector<drumseg::sim::Vec3> x(3), v(3), om(3, drumseg::sim::Vec3::Zero());
    for (int k = 0; k < 5; ++k) {
      const double t = 0.01 * k, psi = std::fmod(2 * kPi * c.frequency * t, 2 * kPi);
      for (int i = 0; i < 3; ++i) {
        x[i] = drumseg::sim::Vec3(0.001 * i, 0.01, 0.003 + 0.001 * k);
        v[i] = drumseg::sim::Vec3(0.0, 0.0, 0.1 * i);
      }
      w.append_frame({k, t, c.amplitude() * std::sin(psi), psi, x, v, om});
      w.append_wall_contacts(t, psi, {{0, 0.25, 1.5, -0.5}, {2, -0.25, 1.0, 0.5}});
    }
    w.mark_complete();
  }
  EXPECT_TRUE(is_hdf5_file(path));
  EXPECT_EQ(detect_format(path), FileFormat::drumseg_hdf5);
  Hdf5FrameSource src(path, recorder());
  EXPECT_TRUE(src.complete());
  EXPECT_EQ(src.frames(), 5);
  EXPECT_EQ(src.grains().species, species);
  EXPECT_EQ(src.grains().mass, mass);
  EXPECT_FALSE(src.drum().lab_frame);
  const TimeRange range = src.time_range();
  EXPECT_DOUBLE_EQ(range.last, 0.04);
  Frame fr;
  int k = 0;
  while (src.next(fr)) {
    const double A = c.gamma * c.g / std::pow(2 * kPi * c.frequency, 2);
    EXPECT_NEAR(fr.drum_velocity, A * 2 * kPi * c.frequency * std::cos(2 * kPi * c.frequency * fr.time), 1e-12);
    EXPECT_NEAR(fr.z[1], 0.003 + 0.001 * k, 1e-8);
    EXPECT_NEAR(fr.x[2], 0.002, 1e-9);
    EXPECT_NEAR(fr.vz_lab[2], 0.2 + fr.drum_velocity, 1e-7);
    ++k;
  }
  EXPECT_EQ(k, 5);
  EXPECT_TRUE(warnings_.empty());
  Hdf5WallContactSource walls(path, 4);
  EXPECT_EQ(walls.rows(), 10);
  WallContactBlock b;
  long rows = 0;
  while (walls.next(b)) {
    EXPECT_LE(b.size(), 4u);
    rows += static_cast<long>(b.size());
  }
  EXPECT_EQ(rows, 10);
}

// Six frames, 0.01 s apart, of 50 grains whose heights rise 1 mm a frame.
double rising_z(int k, size_t i) { return 0.005 + 0.0001 * static_cast<double>(i) + 0.001 * k; }
void write_rising_frames(const std::string& path) {
  drumseg::sim::SimConfig c;
  c.light.count = 25;
  c.heavy.count = 25;
  const size_t n = 50;
  std::vector<int> species(n);
  for (size_t i = 0; i < n; ++i) species[i] = static_cast<int>(i % 2);
  drumseg::sim::TrajectoryWriter w(path, c, species, std::vector<double>(n, 0.002), std::vector<double>(n, 1e-4), false);
  std::vector<drumseg::sim::Vec3> x(n), v(n, drumseg::sim::Vec3::Zero());
  for (int k = 0; k < 6; ++k) {
    for (size_t i = 0; i < n; ++i) x[i] = drumseg::sim::Vec3(0.0, 0.01, rising_z(k, i));
    w.append_frame({k, 0.01 * k, 0.0, 0.0, x, v, v});
  }
  w.mark_complete();
}

// Flipped bytes inside one frame's chunk of positions: the Fletcher-32
// checksum makes that frame a read error naming the dataset and the frame,
// and the frames before and after it still read. The flips touch only the
// lowest mantissa byte of each float (relative changes ~1e-7), which no
// plausibility check could see.
TEST_F(Readers, Hdf5CorruptedChunkIsAReadErrorNamingDatasetAndFrame) {
  const std::string path = file("flipped.h5");
  write_rising_frames(path);
  haddr_t address = 0;
  hsize_t bytes = 0;
  {
    H5::H5File f(path, H5F_ACC_RDONLY);
    const H5::DataSet ds = f.openDataSet("/particles/grains/position/value");
    const hsize_t offset[3] = {3, 0, 0};
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(ds.getId(), offset, &mask, &address, &bytes), 0);
    ASSERT_GE(bytes, 4 * 64u) << "the 64 flips below stay inside the (deflated) chunk";
  }
  {
    std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
    for (haddr_t k = 0; k < 64; ++k) {
      const auto at = static_cast<std::streamoff>(address + 4 * k);  // little-endian: the lowest byte of float k
      io.seekg(at);
      char b = 0;
      io.read(&b, 1);
      b = static_cast<char>(b ^ 0x01);
      io.seekp(at);
      io.write(&b, 1);
    }
  }
  Hdf5FrameSource src(path, recorder());
  Frame fr;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(src.next(fr));
    EXPECT_NEAR(fr.z[7], rising_z(k, 7), 1e-8);
  }
  try {
    src.next(fr);
    ADD_FAILURE() << "a corrupted chunk read without an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const std::string& piece : {path + ": frame 3: reading /particles/grains/position/value: ", std::string("Fletcher32")})
      EXPECT_NE(what.find(piece), std::string::npos) << what;
  }
  ASSERT_TRUE(src.next(fr));  // past the damage
  EXPECT_NEAR(fr.time, 0.04, 1e-12);
  EXPECT_NEAR(fr.z[7], rising_z(4, 7), 1e-8);
  ASSERT_TRUE(src.next(fr));
  EXPECT_FALSE(src.next(fr));
}

// HDF5 1.8's chunk index carries no checksum: a chunk pointer redirected to
// another frame's chunk reads that frame's rows under a valid Fletcher-32.
// Made here by storing frame 4's chunk, bytes as filtered, as frame 3's.
// The frame digest refuses frame 3 and the frames around it still read; a
// format-4 file without its digests is refused; a format-3 file (none)
// reads frame 3 as frame 4's rows.
TEST_F(Readers, Hdf5ChunkOfAnotherFrameFailsTheFrameDigest) {
  const std::string path = file("redirected.h5");
  write_rising_frames(path);
  const auto redirect = [&] {
    H5::H5File f(path, H5F_ACC_RDWR);
    const H5::DataSet ds = f.openDataSet("/particles/grains/position/value");
    const hsize_t from[3] = {4, 0, 0}, to[3] = {3, 0, 0};
    hsize_t bytes = 0;
    ASSERT_GE(H5Dget_chunk_storage_size(ds.getId(), from, &bytes), 0);
    std::vector<char> chunk(bytes);
    uint32_t filters = 0;
    ASSERT_GE(H5Dread_chunk(ds.getId(), H5P_DEFAULT, from, &filters, chunk.data()), 0);
    ASSERT_GE(H5Dwrite_chunk(ds.getId(), H5P_DEFAULT, filters, to, bytes, chunk.data()), 0);
  };
  redirect();
  {
    Hdf5FrameSource src(path, recorder());
    Frame fr;
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(src.next(fr));
    try {
      src.next(fr);
      ADD_FAILURE() << "frame 3 read another frame's rows without an error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path + ": frame 3: its rows do not match the frame's digest"), std::string::npos) << what;
    }
    ASSERT_TRUE(src.next(fr));
    EXPECT_NEAR(fr.z[7], rising_z(4, 7), 1e-8);
    ASSERT_TRUE(src.next(fr));
    EXPECT_FALSE(src.next(fr));
  }
  H5::H5File(path, H5F_ACC_RDWR).unlink("/observables/frame_digest");
  try {
    Hdf5FrameSource lost(path, recorder());
    ADD_FAILURE() << "a format-4 file without its digests read without an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing /observables/frame_digest"), std::string::npos) << e.what();
  }
  {  // as a file written before the digests
    H5::H5File f(path, H5F_ACC_RDWR);
    const int format = 3;
    f.openGroup("/").openAttribute("drumseg_format").write(H5::PredType::NATIVE_INT, &format);
  }
  Hdf5FrameSource src(path, recorder());
  Frame fr;
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(src.next(fr));
  EXPECT_NEAR(fr.z[7], rising_z(4, 7), 1e-8) << "what the digest guards against: frame 3 holds frame 4's rows";
}

// Each sample of wall contacts carries a digest of its rows (format 5): a
// value changed under a valid checksum (here rewritten through HDF5, which
// computes a fresh Fletcher-32; a redirected chunk pointer does the same) is
// refused naming the sample and its rows, the samples before it read; rows
// past the last sample with a digest (a kill between the two) are not read;
// a format-5 file without the digests is refused.
TEST_F(Readers, Hdf5WallSampleChangedUnderAValidChecksumFailsItsDigest) {
  namespace layout = drumseg::sim::layout;
  drumseg::sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 2;
  const std::string path = file("walls.h5");
  {
    drumseg::sim::TrajectoryWriter w(path, c, {1, 0, 1}, {0.002, 0.002, 0.002}, {2.6e-4, 8.4e-5, 2.6e-4}, false);
    for (int k = 0; k < 5; ++k)
      w.append_wall_contacts(0.01 * k, 0.1 * k, {{0, 0.25, 1.5 + k, -0.5}, {2, -0.25, 1.0, 0.5}});
    w.mark_complete();
  }
  const std::string walls = std::string(layout::kWallContacts) + "/";
  const auto set_row = [&](const std::string& column, hsize_t row, double value) {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::DataSet ds = f.openDataSet(walls + column);
    H5::DataSpace space = ds.getSpace();
    const hsize_t one = 1;
    space.selectHyperslab(H5S_SELECT_SET, &one, &row);
    ds.write(&value, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &one), space);
  };
  const auto read_all = [&](long block_rows, long* rows_read) {
    Hdf5WallContactSource src(path, block_rows);
    WallContactBlock b;
    *rows_read = 0;
    while (src.next(b)) *rows_read += static_cast<long>(b.size());
    return src.rows();
  };
  long rows = 0;
  EXPECT_EQ(read_all(3, &rows), 10);  // blocks of whole samples: 2 rows each
  EXPECT_EQ(rows, 10);

  set_row("fn", 5, 7.0);  // sample 2 holds rows 4-5
  {
    Hdf5WallContactSource src(path, 4);
    WallContactBlock b;
    ASSERT_TRUE(src.next(b));  // samples 0 and 1
    EXPECT_EQ(b.size(), 4u);
    try {
      src.next(b);
      ADD_FAILURE() << "a changed row read without an error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path + ": wall contact sample 2 (rows 4-5) does not match its digest"), std::string::npos)
          << what;
    }
  }
  set_row("fn", 5, 1.0);  // back as written: it reads again

  {  // a row appended to every column, without its sample's end and digest
    H5::H5File f(path, H5F_ACC_RDWR);
    for (const char* col : layout::kWallColumns) {
      H5::DataSet ds = f.openDataSet(walls + col);
      const double value = 0.5;
      const int grain = 1;
      if (std::string(col) == "grain")
        drumseg::sim::hdf5::append_rows(ds, &grain, 1, H5::PredType::NATIVE_INT);
      else
        drumseg::sim::hdf5::append_rows(ds, &value, 1, H5::PredType::NATIVE_DOUBLE);
    }
  }
  EXPECT_EQ(read_all(4, &rows), 10);
  EXPECT_EQ(rows, 10);

  H5::H5File(path, H5F_ACC_RDWR).unlink(walls + layout::kWallBlockDigest);
  try {
    Hdf5WallContactSource lost(path);
    ADD_FAILURE() << "a format-5 file without its sample digests read without an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing /observables/wall_contacts/block_digest"), std::string::npos)
        << e.what();
  }
}

TEST_F(Readers, Hdf5NotADrumsegFile) {
  const std::string path = file("other.h5");
  H5::H5File(path, H5F_ACC_TRUNC).close();
  try {
    Hdf5FrameSource src(path);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not a drumseg trajectory"), std::string::npos) << e.what();
  }
}

TEST_F(Readers, DumpColumnsOrderTimeAndFrames) {
  // Columns in an unusual order plus ignored ones; ids not contiguous, shuffled.
  const std::string header = "type id vz x y z vx vy radius mass fx";
  const double t1 = 0.0125;
  DrumDescription drum;  // lab frame
  const double z1 = drum.drum_position(t1), v1 = drum.drum_velocity(t1);
  std::ostringstream a30, a10, a20;
  a30.precision(17);
  a30 << "2 30 " << 0.5 + v1 << " 0.003 0.01 " << 0.04 + z1 << " 0 0 0.002 2.6e-4 9";
  const std::string text =
      frame_text(0, header, {"2 30 0.5 0.003 0.01 0.04 0 0 0.002 2.6e-4 9", "1 10 -0.1 -0.01 0.005 0.01 0 0 0.002 8.4e-5 9",
                             "1 20 0 0 0.01 0.02 0 0 0.002 8.4e-5 9"}, 0.0) +
      frame_text(1250, header, {"1 20 0 0 0.01 0.02 0 0 0.002 8.4e-5 9", a30.str(),
                                "1 10 -0.1 -0.01 0.005 0.01 0 0 0.002 8.4e-5 9"}, t1);
  for (const bool gz : {false, true}) {
    const std::string path = write(gz ? "d.dump.gz" : "d.dump", text, gz);
    EXPECT_EQ(detect_format(path), FileFormat::lammps_dump);
    DumpFrameSource src(path, DumpOptions{}, recorder());
    EXPECT_EQ(src.grains().id, (std::vector<long>{10, 20, 30}));
    EXPECT_EQ(src.grains().species, (std::vector<int>{0, 0, 1}));  // from the density
    Frame fr;
    ASSERT_TRUE(src.next(fr));
    EXPECT_DOUBLE_EQ(fr.time, 0.0);
    EXPECT_NEAR(fr.z[0], 0.01, 1e-15);
    EXPECT_NEAR(fr.vz_lab[2], 0.5, 1e-15);
    ASSERT_TRUE(src.next(fr));
    EXPECT_DOUBLE_EQ(fr.time, t1);
    EXPECT_NEAR(fr.phase, kPi / 2, 1e-12);
    EXPECT_NEAR(fr.z[2], 0.04, 1e-12);      // lab z minus the drum position
    EXPECT_NEAR(fr.vz[2], 0.5, 1e-12);      // lab v_z minus the drum velocity
    EXPECT_NEAR(fr.vz_lab[2], 0.5 + v1, 1e-12);
    EXPECT_NEAR(fr.x[0], -0.01, 1e-15);
    EXPECT_FALSE(src.next(fr));
    const TimeRange r = src.time_range();
    EXPECT_EQ(r.frames, 2);
    EXPECT_DOUBLE_EQ(r.last, t1);
  }
  EXPECT_TRUE(warnings_.empty());
}

// A grain's atom type is its species: a later frame that gives it another
// type is an error naming the frame and the atom, not a silent swap.
TEST_F(Readers, DumpGrainChangingTypeIsAnError) {
  const std::string header = "id type x y z vx vy vz";
  const std::string path =
      write("swap.dump", frame_text(0, header, {"1 1 0 0.01 0.02 0 0 0", "2 2 0 0.01 0.03 0 0 0"}) +
                             frame_text(10, header, {"1 2 0 0.01 0.02 0 0 0", "2 2 0 0.01 0.03 0 0 0"}));
  DumpOptions o;
  o.dt = 1e-4;
  o.heavy_types = {2};
  DumpFrameSource src(path, o, recorder());
  Frame fr;
  ASSERT_TRUE(src.next(fr));
  try {
    src.next(fr);
    ADD_FAILURE() << "a grain changed species silently";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": frame 1"), std::string::npos) << what;
    EXPECT_NE(what.find("atom id 1 has type 2 where frame 0 gave 1"), std::string::npos) << what;
  }
}

TEST_F(Readers, DumpTimeFromTimestepAndDt) {
  const std::string header = "id type x y z vx vy vz";
  const std::string path = write("dt.dump", frame_text(0, header, {"1 1 0 0.01 0.02 0 0 0", "2 2 0 0.01 0.03 0 0 0"}) +
                                                frame_text(2000, header, {"1 1 0 0.01 0.02 0 0 0", "2 2 0 0.01 0.03 0 0 0"}));
  DumpOptions o;
  o.heavy_types = {2};
  {
    DumpFrameSource src(path, o);
    EXPECT_EQ(src.grains().species, (std::vector<int>{0, 1}));
    Frame fr;
    try {
      src.next(fr);
      ADD_FAILURE() << "no throw";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("set dt"), std::string::npos) << e.what();
    }
  }
  o.dt = 1e-5;
  DumpFrameSource src(path, o);
  Frame fr;
  ASSERT_TRUE(src.next(fr));
  ASSERT_TRUE(src.next(fr));
  EXPECT_DOUBLE_EQ(fr.time, 0.02);
  EXPECT_DOUBLE_EQ(src.time_range().last, 0.02);
  // Light types alone: the others are heavy.
  o.heavy_types.clear();
  o.light_types = {2};
  EXPECT_EQ(DumpFrameSource(path, o).grains().species, (std::vector<int>{1, 0}));
  o.heavy_types = {1};
  o.light_types = {3};
  EXPECT_THROW(DumpFrameSource(path, o), std::invalid_argument);  // type 2 in neither
}

TEST_F(Readers, DumpTimeBeforeTimestepAsLammps2021WritesIt) {
  // dump_modify time yes units yes in LAMMPS 29Sep2021: TIME and UNITS first.
  const std::string header = "id type x y z vx vy vz";
  auto frame = [&](long step, double t) {
    std::ostringstream s;
    s << "ITEM: UNITS\nsi\nITEM: TIME\n" << t << "\n"
      << frame_text(step, header, {"1 1 0 0.01 0.02 0 0 0", "2 2 0 0.01 0.03 0 0 0"});
    return s.str();
  };
  const std::string path = write("time_first.dump", frame(0, 0.0) + frame(500, 0.005) + frame(1000, 0.01));
  DumpOptions o;
  o.heavy_types = {2};
  DumpFrameSource src(path, o, recorder());
  Frame fr;
  std::vector<double> times;
  while (src.next(fr)) times.push_back(fr.time);
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.005, 0.01}));
  const TimeRange r = src.time_range();
  EXPECT_EQ(r.frames, 3);
  EXPECT_DOUBLE_EQ(r.first, 0.0);
  EXPECT_DOUBLE_EQ(r.last, 0.01);
  EXPECT_TRUE(warnings_.empty());
}

TEST_F(Readers, DumpSpeciesNeedInformation) {
  const std::string plain = write("plain.dump", frame_text(0, "id type x y z vx vy vz", {"1 1 0 0 0 0 0 0", "2 2 0 0 0 0 0 0"}));
  try {
    DumpFrameSource src(plain, DumpOptions{});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("set heavy-types"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << "option keys, not command-line words";
  }
  const std::string equal =
      write("equal.dump", frame_text(0, "id type x y z vx vy vz radius", {"1 1 0 0 0 0 0 0 0.002", "2 2 0 0 0 0 0 0 0.002"}));
  try {
    DumpFrameSource src(equal, DumpOptions{});
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("same radius"), std::string::npos) << e.what();
  }
  const std::string sizes = write(
      "sizes.dump", frame_text(0, "id type x y z vx vy vz diameter", {"1 1 0 0 0 0 0 0 0.004", "2 2 0 0 0 0 0 0 0.006"}));
  DumpFrameSource src(sizes, DumpOptions{}, recorder());
  EXPECT_EQ(src.grains().species, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(src.grains().radius[1], 0.003);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("larger grains are taken as heavy"), std::string::npos);
}

// Expects the constructor or the frames to throw std::runtime_error whose
// message contains every piece.
void expect_bad(const std::string& path, const std::vector<std::string>& pieces) {
  try {
    DumpOptions o;
    o.dt = 1e-5;
    o.heavy_types = {2};
    DumpFrameSource src(path, o, [](const std::string&) {});
    Frame fr;
    while (src.next(fr)) {
    }
    ADD_FAILURE() << path << ": no throw";
  } catch (const std::runtime_error& e) {
    for (const auto& p : pieces) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST_F(Readers, BadDumpsFailCleanly) {
  const std::string h = "id type x y z vx vy vz";
  const std::vector<std::string> two{"1 1 0 0 0 0 0 0", "2 2 0 0 0 0 0 0"};
  const std::string missing = write("missing.dump", frame_text(0, "id type x y z vx vy", {"1 1 0 0 0 0 0"}));
  expect_bad(missing, {missing, "frame 0", "line 9", "lacks the required column(s) vz"});
  const std::string count =
      write("count.dump", frame_text(0, h, two) + frame_text(10, h, {"1 1 0 0 0 0 0 0", "2 2 0 0 0 0 0 0", "3 1 0 0 0 0 0 0"}));
  expect_bad(count, {count, "frame 1", "NUMBER OF ATOMS = 3 differs from 2"});
  const std::string dup = write("dup.dump", frame_text(0, h, two) + frame_text(10, h, {"1 1 0 0 0 0 0 0", "1 2 0 0 0 0 0 0"}));
  expect_bad(dup, {dup, "frame 1", "atom id 1 appears twice"});
  const std::string num = write("num.dump", frame_text(0, h, {"1 1 0 0 zero 0 0 0", "2 2 0 0 0 0 0 0"}));
  expect_bad(num, {num, "frame 0, line 10", "bad number 'zero'"});
  const std::string cols = write("cols.dump", frame_text(0, h, {"1 1 0 0 0 0 0", "2 2 0 0 0 0 0 0"}));
  expect_bad(cols, {cols, "line 10", "expected 8 columns, got 7"});
  const std::string empty = write("empty.dump", "");
  expect_bad(empty, {empty, "no frame"});
}

// Lines the one-pass atom parser must leave to the careful path, which names
// the problem as for any other line.
TEST_F(Readers, UnusualAtomLinesAreNamedErrors) {
  const std::string h = "id type x y z vx vy vz";
  const std::string ok = "2 2 0 0 0 0 0 0";
  const std::pair<std::string, std::string> cases[] = {
      {"1 1 0 0 0 0 0 0 7", "expected 8 columns, got 9"},
      {"1 1 0 0 inf 0 0 0", "bad number 'inf'"},
      {"1 1 0 0 nan 0 0 0", "bad number 'nan'"},
      {"1 1 0 0 1e5x 0 0 0", "bad number '1e5x'"},
      {"1 1 0 0 1e999 0 0 0", "bad number '1e999'"},
      {"1 5000000000 0 0 0 0 0 0", "bad type '5000000000'"},
      {"1.5 1 0 0 0 0 0 0", "bad id '1.5'"},
  };
  int k = 0;
  for (const auto& [atom, message] : cases) {
    const std::string path = write("unusual" + std::to_string(k++) + ".dump", frame_text(0, h, {atom, ok}));
    expect_bad(path, {path, "frame 0, line 10", message});
  }
  // Blanks and tabs around and between the fields are fine.
  const std::string spaced = write("spaced.dump", frame_text(0, h, {" 1\t1 0 0  0.01 0 0 0\t", ok}));
  DumpOptions o;
  o.dt = 1e-5;
  o.heavy_types = {2};
  DumpFrameSource src(spaced, o, [](const std::string&) {});
  Frame fr;
  ASSERT_TRUE(src.next(fr));
  EXPECT_EQ(src.grains().species[0], kLight);
  EXPECT_EQ(src.grains().species[1], kHeavy);
}

// Every way of cutting the file into chunks gives the same lines as the
// file's text split at its newlines: lines that straddle one or several
// chunks, empty lines, CRLF ends, a last line without its newline.
TEST_F(Readers, LineReaderJoinsChunksIntoTheFilesLines) {
  std::string text;
  std::mt19937 rng(7);
  for (int k = 0; k < 300; ++k) {
    const int len = static_cast<int>(rng() % 40);
    for (int c = 0; c < len; ++c) text += static_cast<char>('a' + (k + c) % 26);
    text += k % 17 == 3 ? "\r\n" : "\n";
    if (k % 50 == 7) text += "\n";
  }
  text += std::string(500, 'L') + "\n" + "no newline at the end";
  std::vector<std::string> expected;
  for (size_t b = 0;;) {
    const size_t e = text.find('\n', b);
    std::string l = text.substr(b, e == std::string::npos ? std::string::npos : e - b);
    if (e != std::string::npos && !l.empty() && l.back() == '\r') l.pop_back();
    expected.push_back(l);
    if (e == std::string::npos) break;
    b = e + 1;
  }
  for (const bool gzip : {false, true}) {
    const std::string path = write(gzip ? "lines.gz" : "lines.txt", text, gzip);
    for (const size_t chunk : {size_t{1}, size_t{2}, size_t{3}, size_t{7}, size_t{64}, size_t{499}, size_t{1} << 20}) {
      LineReader in(path, chunk, 2);
      std::string_view line;
      bool terminated = false;
      size_t k = 0;
      while (in.next(line, terminated)) {
        ASSERT_LT(k, expected.size()) << "chunk " << chunk << " gzip " << gzip;
        ASSERT_EQ(line, expected[k]) << "line " << k + 1 << ", chunk " << chunk << ", gzip " << gzip;
        EXPECT_EQ(terminated, k + 1 < expected.size()) << k;
        ++k;
        EXPECT_EQ(in.line_number(), static_cast<long>(k));
      }
      EXPECT_EQ(k, expected.size()) << "chunk " << chunk << " gzip " << gzip;
      EXPECT_FALSE(in.stream_cut());
    }
  }
}

// A gzip file of several members (a dump appended to with gzopen "ab", or
// files joined by cat) reads as their texts one after the other, whatever
// the chunk; a last member cut short still gives its lines and says so.
TEST_F(Readers, LineReaderReadsEveryMemberOfAGzipFile) {
  std::vector<std::string> parts;
  std::string all;
  for (int m = 0; m < 3; ++m) {
    std::string t;
    for (int k = 0; k < 2000 * (m + 1); ++k) t += "member " + std::to_string(m) + " line " + std::to_string(k) + "\n";
    parts.push_back(t);
    all += t;
  }
  const std::string path = file("members.gz");
  for (size_t m = 0; m < parts.size(); ++m) {
    gzFile gz = gzopen(path.c_str(), m == 0 ? "wb" : "ab");
    gzwrite(gz, parts[m].data(), static_cast<unsigned>(parts[m].size()));
    gzclose(gz);
  }
  auto lines_of = [](const std::string& p, size_t chunk, bool* cut) {
    LineReader in(p, chunk, 2);
    std::string text;
    std::string_view line;
    bool terminated = false;
    while (in.next(line, terminated)) text += std::string(line) + (terminated ? "\n" : "");
    *cut = in.stream_cut();
    return text;
  };
  bool cut = true;
  for (const size_t chunk : {size_t{1}, size_t{5}, size_t{4096}, size_t{1} << 20}) {
    EXPECT_EQ(lines_of(path, chunk, &cut), all) << "chunk " << chunk;
    EXPECT_FALSE(cut);
  }
  // The last member cut in its middle: the lines before the cut, and cut.
  const auto size = fs::file_size(path);
  fs::resize_file(path, size - 3000);
  const std::string text = lines_of(path, 4096, &cut);
  EXPECT_TRUE(cut);
  EXPECT_EQ(all.compare(0, parts[0].size() + parts[1].size(), text, 0, parts[0].size() + parts[1].size()), 0);
  EXPECT_LT(text.size(), all.size());
  EXPECT_GT(text.size(), parts[0].size() + parts[1].size());
}

// A reader dropped halfway stops its decompression thread (the test would
// hang in the destructor otherwise).
TEST_F(Readers, LineReaderStopsWhenDroppedEarly) {
  std::string text;
  for (int k = 0; k < 20000; ++k) text += "line " + std::to_string(k) + "\n";
  const std::string path = write("early.gz", text, true);
  for (int rep = 0; rep < 20; ++rep) {
    LineReader in(path, 16, 2);
    std::string_view line;
    bool terminated = false;
    ASSERT_TRUE(in.next(line, terminated));
    EXPECT_EQ(line, "line 0");
  }
}

// A line past the cap (a gzip bomb's one huge line) is an error naming the
// file and the line, raised once the carried text passes the cap, not after
// reading it all; the lines before it read as written.
TEST_F(Readers, ALineLongerThanTheCapIsAnErrorNamingFileAndLine) {
  const std::string text = "first\n" + std::string(5000, 'x') + "\nlast\n";
  for (const bool gz : {false, true}) {
    const std::string path = write(gz ? "long.gz" : "long.txt", text, gz);
    for (const size_t chunk : {size_t{64}, size_t{1} << 20}) {
      LineReader in(path, chunk, 2, 1000);
      std::string_view line;
      bool terminated = false;
      ASSERT_TRUE(in.next(line, terminated));
      EXPECT_EQ(line, "first");
      try {
        in.next(line, terminated);
        ADD_FAILURE() << "a 5000-byte line passed a 1000-byte cap";
      } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path + ": line 2 is longer than"), std::string::npos) << what;
      }
    }
    LineReader fits(path, 64, 2, 5000);  // exactly the cap: read
    std::string_view line;
    bool terminated = false;
    ASSERT_TRUE(fits.next(line, terminated));
    ASSERT_TRUE(fits.next(line, terminated));
    EXPECT_EQ(line.size(), 5000u);
    ASSERT_TRUE(fits.next(line, terminated));
    EXPECT_EQ(line, "last");
  }
}

// Damaged deflate data is an error naming the file and the line reached.
TEST_F(Readers, CorruptGzipIsAnErrorNamingTheLine) {
  std::string text;
  for (int k = 0; k < 4000; ++k) text += frame_text(10 * k, "id type x y z vx vy vz", {"1 1 0 0 0.01 0 0 0", "2 2 0 0 0.02 0 0 0"});
  const std::string gz = write("corrupt.dump.gz", text, true);
  {
    std::fstream io(gz, std::ios::in | std::ios::out | std::ios::binary);
    const auto size = static_cast<std::streamoff>(fs::file_size(gz));
    for (std::streamoff at = size / 2; at < size / 2 + 64; ++at) {
      io.seekp(at);
      io.put(static_cast<char>(0xff));
    }
  }
  try {
    DumpOptions o;
    o.dt = 1e-5;
    o.heavy_types = {2};
    DumpFrameSource src(gz, o, [](const std::string&) {});
    Frame fr;
    while (src.next(fr)) {
    }
    ADD_FAILURE() << "a corrupt gzip stream read without an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(gz + ": corrupt gzip data after line "), std::string::npos) << what;
  }
}

// A dump of many chunks (the reader's chunks are 1 MiB) reads from gzip as
// from its plain-text twin, and both as the trajectory written.
TEST_F(Readers, MultiChunkGzipDumpReadsAsItsPlainTwin) {
  synthetic::Spec s;
  s.grains = 600;
  s.duration = 0.5;  // 41 frames, about 2.6 MB of text
  s.pattern = synthetic::Pattern::cw_two_eye;
  synthetic::Trajectory truth(s), a(s), b(s);
  synthetic::DumpStyle style;
  synthetic::write_dump(a, file("m.dump"), style);
  style.gzip = true;
  synthetic::write_dump(b, file("m.dump.gz"), style);
  ASSERT_GT(fs::file_size(file("m.dump")), 2u << 20);
  auto plain = open_frames(file("m.dump"), DumpOptions{});
  auto gz = open_frames(file("m.dump.gz"), DumpOptions{});
  Frame fp, fg;
  int frames = 0;
  while (plain->next(fp)) {
    ASSERT_TRUE(gz->next(fg));
    const synthetic::State st = truth.frame(frames);
    EXPECT_EQ(fp.time, fg.time);
    for (size_t i = 0; i < fp.size(); ++i) {
      ASSERT_EQ(fp.x[i], fg.x[i]) << "frame " << frames << " grain " << i;
      ASSERT_EQ(fp.z[i], fg.z[i]) << "frame " << frames << " grain " << i;
      ASSERT_EQ(fp.vz_lab[i], fg.vz_lab[i]) << "frame " << frames << " grain " << i;
      ASSERT_NEAR(fg.x[i], st.x[i], 1e-7) << "frame " << frames << " grain " << i;
      ASSERT_NEAR(fg.z[i], st.z[i], 1e-7) << "frame " << frames << " grain " << i;
    }
    ++frames;
  }
  EXPECT_FALSE(gz->next(fg));
  EXPECT_EQ(frames, truth.frames());
}

// A corrupt header count must not become an allocation: the reader grows
// with the atoms it reads and names the file, frame and count.
TEST_F(Readers, HugeAtomCountIsAnErrorNotAnAllocation) {
  const std::string h = "id type x y z vx vy vz";
  const std::vector<std::string> two{"1 1 0 0 0.01 0 0 0", "2 2 0 0 0.02 0 0 0"};
  for (const std::string count : {"9000000000000000000", "1000000000000", "200000000"}) {
    for (const bool gz : {false, true}) {
      std::string first = frame_text(0, h, two);
      first.replace(first.find("\n2\n") + 1, 1, count);
      const std::string path = write("huge" + count + (gz ? ".dump.gz" : ".dump"), first, gz);
      expect_bad(path, {path, "frame 0", "NUMBER OF ATOMS = " + count, "ends after 2 atom line(s)"});
      // In a later frame, followed by another frame or by the end of the file.
      std::string later = frame_text(10, h, two);
      later.replace(later.find("\n2\n") + 1, 1, count);
      const std::string mid = write("mid" + count + (gz ? ".dump.gz" : ".dump"),
                                    frame_text(0, h, two) + later + frame_text(20, h, two), gz);
      expect_bad(mid, {mid, "frame 1", "(atom 3 of " + count + ")"});
      const std::string end = write("end" + count + (gz ? ".dump.gz" : ".dump"), frame_text(0, h, two) + later, gz);
      expect_bad(end, {end, "frame 1", "NUMBER OF ATOMS = " + count + " differs from 2"});
    }
  }
}

// Ids anywhere in the 64-bit range, contiguous or not, map to the right
// grains (a signed subtraction of their span would overflow).
TEST_F(Readers, IdsNearTheEndsOfThe64BitRange) {
  const std::string h = "id type x y z vx vy vz";
  const std::string lo = std::to_string(std::numeric_limits<long>::min());
  const std::string hi = std::to_string(std::numeric_limits<long>::max());
  const std::string hi1 = std::to_string(std::numeric_limits<long>::max() - 1);
  DumpOptions o;
  o.dt = 1e-5;
  o.heavy_types = {2};
  {
    const std::string path = write("ends.dump", frame_text(0, h, {hi + " 2 0 0 0.03 0 0 0", lo + " 1 0 0 0.01 0 0 0",
                                                                  "0 1 0 0 0.02 0 0 0"}) +
                                                    frame_text(1, h, {"0 1 0 0 0.05 0 0 0", hi + " 2 0 0 0.06 0 0 0",
                                                                      lo + " 1 0 0 0.04 0 0 0"}));
    DumpFrameSource src(path, o);
    EXPECT_EQ(src.grains().id, (std::vector<long>{std::numeric_limits<long>::min(), 0, std::numeric_limits<long>::max()}));
    EXPECT_EQ(src.grains().species, (std::vector<int>{0, 0, 1}));
    Frame fr;
    ASSERT_TRUE(src.next(fr));
    ASSERT_TRUE(src.next(fr));
    EXPECT_NEAR(fr.z[0], 0.04 - DrumDescription{}.drum_position(1e-5), 1e-15);
    EXPECT_NEAR(fr.z[2], 0.06 - DrumDescription{}.drum_position(1e-5), 1e-15);
  }
  // Contiguous ids at the top of the range; an id at the bottom is foreign.
  const std::string top = write("top.dump", frame_text(0, h, {hi1 + " 1 0 0 0.01 0 0 0", hi + " 2 0 0 0.02 0 0 0"}) +
                                                frame_text(1, h, {hi1 + " 1 0 0 0.01 0 0 0", lo + " 2 0 0 0.02 0 0 0"}));
  expect_bad(top, {top, "frame 1", "atom id " + lo + " is not in the first frame"});
  const std::string bottom = write("bottom.dump", frame_text(0, h, {lo + " 1 0 0 0.01 0 0 0", std::to_string(std::numeric_limits<long>::min() + 1) + " 2 0 0 0.02 0 0 0"}) +
                                                      frame_text(1, h, {hi + " 1 0 0 0.01 0 0 0", lo + " 2 0 0 0.02 0 0 0"}));
  expect_bad(bottom, {bottom, "frame 1", "atom id " + hi + " is not in the first frame"});
}

// Finite but absurd values stop at the reader, naming the frame and atom.
TEST_F(Readers, GrainsFarOutsideTheDrumOrTooFastAreErrors) {
  const std::string h = "id type x y z vx vy vz";
  const std::string one = "1 1 0 0.01 0.01 0 0 0";
  struct Case {
    std::string atom, piece;
  };
  const Case cases[] = {{"7 2 1e308 0.01 0.02 0 0 0", "atom id 7 at (x, y, z) = (1e+308"},
                        {"7 2 0 0.01 -1e308 0 0 0", "is outside the drum (R = 0.05 m, T_c = 0.02 m)"},
                        {"7 2 0 0.01 0.2 0 0 0", "by more than 5 grain diameters"},    // 2 R above the bottom
                        {"7 2 0 0.05 0.02 0 0 0", "is outside the drum"},               // 2 T_c along the axis
                        {"7 2 0 0.01 0.02 0 1e308 0", "atom id 7 has speed 1e+308 m/s"},
                        {"7 2 0 0.01 0.02 0 0 -2e4", "above 10000 m/s"}};
  for (const Case& c : cases) {
    const std::string p =
        write("far.dump", frame_text(0, h, {one, "7 2 0 0.01 0.02 0 0 0"}) + frame_text(10, h, {one, c.atom}));
    expect_bad(p, {p, "frame 1", c.piece});
  }
  // Slightly outside (a grain overlapping the wall, a description off by a
  // grain) is not an error.
  const std::string ok = write("ok.dump", frame_text(0, h, {"1 1 0.052 0.01 0.05 0 0 0", "2 2 0 -0.004 0.02 3 0 -5"}));
  DumpOptions o;
  o.dt = 1e-5;
  o.heavy_types = {2};
  DumpFrameSource src(ok, o);
  Frame fr;
  EXPECT_TRUE(src.next(fr));
}

TEST_F(Readers, Hdf5GrainFarOutsideTheDrumIsAnError) {
  drumseg::sim::SimConfig c;
  c.light.count = 1;
  c.heavy.count = 1;
  const std::string path = file("far.h5");
  {
    drumseg::sim::TrajectoryWriter w(path, c, {0, 1}, {0.002, 0.002}, {8.4e-5, 2.6e-4}, false);
    std::vector<drumseg::sim::Vec3> x{{0.0, 0.01, 0.01}, {0.0, 0.01, 0.02}}, v(2, drumseg::sim::Vec3::Zero());
    w.append_frame({0, 0.0, 0.0, 0.0, x, v, v});
    x[1] = drumseg::sim::Vec3(1e30, 0.01, 0.02);
    w.append_frame({1, 0.01, 0.0, 0.0, x, v, v});
    w.mark_complete();
  }
  Hdf5FrameSource src(path);
  Frame fr;
  EXPECT_TRUE(src.next(fr));
  try {
    src.next(fr);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": frame 1: atom id 1 at (x, y, z) = (1e+30"), std::string::npos)
        << e.what();
  }
}

TEST_F(Readers, TruncatedLastFrameIsSkippedWithAWarning) {
  const std::string h = "id type x y z vx vy vz";
  const std::vector<std::string> two{"1 1 0 0 0.01 0 0 0", "2 2 0 0 0.02 0 0 0"};
  std::string text = frame_text(0, h, two) + frame_text(10, h, two) + frame_text(20, h, two);
  text.resize(text.size() - 12);  // cut inside the last atom line
  const std::string path = write("cut.dump", text);
  DumpOptions o;
  o.dt = 1e-5;
  o.heavy_types = {2};
  DumpFrameSource src(path, o, recorder());
  Frame fr;
  int frames = 0;
  while (src.next(fr)) ++frames;
  EXPECT_EQ(frames, 2);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find(path + ": the last frame (frame 2, from line 23) is incomplete; skipped"),
            std::string::npos)
      << warnings_[0];
}

TEST_F(Readers, TruncatedGzipReadsUpToItsLastWholeFrame) {
  // A gzip dump of a killed run: the compressed stream cut in its middle.
  const std::string h = "id type x y z vx vy vz";
  const std::vector<std::string> two{"1 1 0 0 0.01 0 0 0", "2 2 0 0 0.02 0 0 0"};
  std::string big;
  for (int k = 0; k < 4000; ++k) big += frame_text(10 * k, h, two);
  const std::string gz = write("cut.dump.gz", big, true);
  fs::resize_file(gz, fs::file_size(gz) / 2);
  DumpOptions o;
  o.dt = 1e-5;
  o.heavy_types = {2};
  DumpFrameSource src(gz, o, recorder());
  Frame fr;
  long frames = 0;
  double last = -1;
  while (src.next(fr)) {
    EXPECT_DOUBLE_EQ(fr.time, 1e-4 * frames);
    last = fr.time;
    ++frames;
  }
  EXPECT_GT(frames, 1000);
  EXPECT_LT(frames, 4000);
  EXPECT_DOUBLE_EQ(last, 1e-4 * (frames - 1));
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("gzip stream cut short"), std::string::npos) << warnings_[0];
}

// A synthetic trajectory written both ways reads back the same in the drum frame.
TEST_F(Readers, SyntheticHdf5AndDumpAgree) {
  synthetic::Spec s;
  s.grains = 60;
  s.duration = 0.1;
  s.pattern = synthetic::Pattern::cw_two_eye;
  synthetic::Trajectory a(s), b(s);
  synthetic::write_hdf5(a, file("s.h5"));
  synthetic::DumpStyle style;
  style.gzip = true;
  style.id_offset = 101;
  synthetic::write_dump(b, file("s.dump.gz"), style);
  auto h = open_frames(file("s.h5"), DumpOptions{});
  auto d = open_frames(file("s.dump.gz"), DumpOptions{});
  EXPECT_EQ(h->grains().species, d->grains().species);
  Frame fh, fd;
  int frames = 0;
  while (h->next(fh)) {
    ASSERT_TRUE(d->next(fd));
    EXPECT_NEAR(fh.time, fd.time, 1e-9);
    for (size_t i = 0; i < fh.size(); ++i) {
      ASSERT_NEAR(fh.z[i], fd.z[i], 1e-7) << i;
      ASSERT_NEAR(fh.x[i], fd.x[i], 1e-7) << i;
      ASSERT_NEAR(fh.vz_lab[i], fd.vz_lab[i], 1e-6) << i;
    }
    ++frames;
  }
  EXPECT_FALSE(d->next(fd));
  EXPECT_EQ(frames, a.frames());
}

}  // namespace
