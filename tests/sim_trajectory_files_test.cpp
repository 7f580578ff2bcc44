// The pieces of a drumseg file other than the frames, each on a small file
// written here: an existing output is refused and left as it was;
// /parameters read back as strings and as the config, a run complete only
// when marked (trajectory_reader.h); the checkpoint's newest valid slot, and the older
// one when the newest was cut while being written (checkpoint.h); the XDMF
// sidecar's one grid per frame with its time (xdmf.h).
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>

#include "sim/checkpoint.h"
#include "sim/hdf5_io.h"
#include "sim/stored_end_of_file.h"
#include "sim/trajectory_layout.h"
#include "sim/trajectory_reader.h"
#include "sim/trajectory_writer.h"
#include "sim/xdmf.h"

namespace drumseg::sim {
namespace {

// Whether f throws, run in a child process that ends with _exit: libhdf5
// 1.10 leaks the buffers of an object header that fails its checksum (its
// error path, not drumseg's), which the sanitizer build's leak check at exit
// would report; the child's exit skips that check.
bool throws_in_child(const std::function<void()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      f();
    } catch (const std::exception&) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 1;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "-" + name)).string();
}

SimConfig two_grains() {
  SimConfig c;
  c.light.count = 1;
  c.heavy.count = 1;
  return c;
}

Simulation bed(const SimConfig& c) {
  Simulation s(c);
  s.add_grains(kLight, {Vec3(0.0, 0.01, 0.01)});
  s.add_grains(kHeavy, {Vec3(0.01, 0.01, 0.02)});
  return s;
}

TEST(TrajectoryReader, ParametersAndConfigComeBackAsWritten) {
  SimConfig c = two_grains();
  c.name = "probe";
  c.gamma = 3.1;
  c.wall_friction = 0.41;
  const std::string path = temp_path("reader.h5");
  const Simulation s = bed(c);
  { TrajectoryWriter w(path, s, true, {{"fill.report", "two grains"}}); }
  const auto params = read_parameters(path);
  EXPECT_EQ(params.at("fill.report"), "two grains");
  EXPECT_EQ(params.at("case.name"), "probe");
  const SimConfig back = read_config(path);
  EXPECT_EQ(back.name, "probe");
  EXPECT_DOUBLE_EQ(back.gamma, 3.1);
  EXPECT_DOUBLE_EQ(back.grain_wall_friction(), 0.41);
  EXPECT_EQ(back.heavy.count, 1);
  std::filesystem::remove(path);
  EXPECT_THROW(read_parameters(path), std::runtime_error);
}

// The file's metadata carries checksums (superblock v2, version-2 object
// headers): bit 0 flipped in each byte of the superblock, and in each of the
// first 44 bytes of the root group's header, is refused on open. In the
// earliest format (superblock v0, what the writer made before) a flip in a
// reserved or unused byte read on silently, and an object header had no
// checksum at all.
TEST(TrajectoryReader, AFlippedBitInTheSuperblockOrTheRootHeaderIsRefused) {
  const std::string path = temp_path("checksummed.h5");
  { TrajectoryWriter w(path, bed(two_grains()), true, {}); }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 512u);
  EXPECT_EQ(bytes[8], 2) << "superblock version";
  auto refused_with = [&](size_t at) {
    std::string changed = bytes;
    changed[at] = static_cast<char>(changed[at] ^ 0x01);
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << changed;
    }
    return throws_in_child([&] { read_parameters(path); });
  };
  // v2: signature 8, versions and sizes 4, base, extension, end-of-file and
  // root addresses 4 x 8, checksum 4.
  for (size_t at = 0; at < 48; ++at) EXPECT_TRUE(refused_with(at)) << "superblock byte " << at;
  uint64_t root = 0;
  for (int k = 7; k >= 0; --k) root = (root << 8) | static_cast<unsigned char>(bytes[36 + k]);
  ASSERT_LT(root + 64, bytes.size());
  ASSERT_EQ(bytes.substr(root, 4), "OHDR") << "a version-2 object header";
  for (size_t at = root + 4; at < root + 48; ++at) EXPECT_TRUE(refused_with(at)) << "root header byte " << at - root;
  std::filesystem::remove(path);
}

// /parameters is sealed by a digest of its text: one changed value (a bit
// flip in the attribute's string, here "0.28" -> "0.78" as the audit made
// it) is refused by name, an unchanged file and one set through the writer
// read back, and a file without the digest (written before it) is read as
// it is.
TEST(TrajectoryReader, AChangedParameterIsRefusedByItsDigest) {
  const std::string path = temp_path("sealed.h5");
  {
    TrajectoryWriter w(path, bed(two_grains()), true, {});
    w.set_attribute("run.wall_seconds", "12.5");  // resealed
  }
  EXPECT_EQ(read_parameters(path).at("run.wall_seconds"), "12.5");
  EXPECT_EQ(read_parameters(path).count(hdf5::kDigestAttr), 0u) << "the digest is not a parameter";
  const auto rewrite = [&](const char* key, const char* value) {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::Group g = f.openGroup(layout::kParameters);
    g.removeAttr(key);
    const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    g.createAttribute(key, type, H5::DataSpace(H5S_SCALAR)).write(type, std::string(value));
  };
  rewrite("contact.friction", "0.78");
  try {
    read_parameters(path);
    ADD_FAILURE() << "a changed parameter was read";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("digest"), std::string::npos) << what;
  }
  EXPECT_THROW(read_config(path), std::runtime_error);
  {  // an older file: no digest
    H5::H5File f(path, H5F_ACC_RDWR);
    f.openGroup(layout::kParameters).removeAttr(hdf5::kDigestAttr);
  }
  EXPECT_DOUBLE_EQ(read_config(path).friction, 0.78);
  std::filesystem::remove(path);
  // The digest tells a shifted boundary between key and value apart.
  EXPECT_NE(hdf5::text_digest({{"ab", "c"}}), hdf5::text_digest({{"a", "bc"}}));
  EXPECT_EQ(hdf5::text_digest({{"a", "1"}}).size(), 16u);
}

// Complete is the root's mark (set when the run reached its duration), not a
// wall time found in /parameters.
TEST(TrajectoryReader, ARunIsCompleteOnlyWhenMarked) {
  const std::string path = temp_path("complete.h5");
  const Simulation s = bed(two_grains());
  {
    TrajectoryWriter w(path, s, true);
    w.set_attribute("run.wall_seconds", "12.5");
    EXPECT_FALSE(run_complete(path));
    w.mark_complete();
  }
  EXPECT_TRUE(run_complete(path));
  { std::ofstream(path) << "not hdf5"; }
  EXPECT_FALSE(run_complete(path));
  std::filesystem::remove(path);
  EXPECT_FALSE(run_complete(path));
}

TEST(TrajectoryWriter, AnExistingOutputIsKeptAndNamedWithoutCommandLineWords) {
  const std::string path = temp_path("exists.h5");
  { std::ofstream(path) << "keep me"; }
  const Simulation s = bed(two_grains());
  try {
    TrajectoryWriter w(path, s, false);
    ADD_FAILURE() << "no throw";
  } catch (const OutputExists& e) {
    EXPECT_EQ(e.path, path);
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "keep me");
  std::filesystem::remove(path);
}

TEST(Checkpoint, NewestValidSlotWinsAndACutOneIsSkipped) {
  const SimConfig c = two_grains();
  const std::string path = temp_path("checkpoint.h5");
  Simulation s = bed(c);
  const Averages av(c);
  TrajectoryWriter w(path, s, true);
  EXPECT_THROW(checkpoint_time(path), std::runtime_error) << "no checkpoint yet";
  s.step();
  w.append_frame(s);
  w.write_checkpoint(s, av);  // seq 0: one frame, at one step
  const double t0 = s.time();
  for (int k = 0; k < 3; ++k) s.step();
  w.append_frame(s);
  w.write_checkpoint(s, av);  // seq 1: two frames, at four steps
  EXPECT_DOUBLE_EQ(checkpoint_time(path), s.time());
  EXPECT_EQ(read_checkpoint_state(path).step, 4);
  {
    H5::H5File f(path, H5F_ACC_RDONLY);
    const Checkpoint newest = read_newest_checkpoint(f, path);
    EXPECT_EQ(newest.seq, 1);
    EXPECT_EQ(newest.mark.frames, 2);
    EXPECT_EQ(newest.state.x.size(), 2u);
    EXPECT_EQ(newest.state.x[1], s.positions()[1]) << "float64 state, bitwise";
    EXPECT_EQ(newest.state.order, (std::vector<int>{0, 1})) << "the identity: never renumbered";
  }
  // A kill while slot 1 was being rewritten leaves its seq < 0.
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::Group slot = f.openGroup(std::string(layout::kCheckpoint) + "/" + layout::checkpoint::kSlotPrefix + "1");
    const long invalid = -1;
    slot.openAttribute(layout::checkpoint::kSeq).write(H5::PredType::NATIVE_LONG, &invalid);
  }
  EXPECT_DOUBLE_EQ(checkpoint_time(path), t0);
  EXPECT_EQ(read_checkpoint_state(path).step, 1);
  std::filesystem::remove(path);
}

// What a run rewrites as it goes (the loop's totals) lives in the checkpoint
// slots, never in /parameters' attributes until the run ends: the parameters
// read are those of the newest valid slot, and a string in /parameters made
// unreadable (a kill during a rewrite) does not hide them.
TEST(Checkpoint, ParametersAreReadFromTheNewestValidSlot) {
  const SimConfig c = two_grains();
  const std::string path = temp_path("parameters.h5");
  Simulation s = bed(c);
  const Averages av(c);
  {
    TrajectoryWriter w(path, s, true, {{"fill.settled", "1"}});
    w.append_frame(s);
    w.set_checkpointed_parameter("run.loop_wall_seconds", "12.5");
    w.write_checkpoint(s, av);
    w.set_checkpointed_parameter("run.loop_wall_seconds", "20");  // not yet in a checkpoint
  }
  {
    H5::H5File f(path, H5F_ACC_RDONLY);
    EXPECT_FALSE(f.openGroup(layout::kParameters).attrExists("run.loop_wall_seconds")) << "not rewritten during a run";
  }
  auto p = read_parameters(path);
  EXPECT_EQ(p.at("run.loop_wall_seconds"), "12.5");
  EXPECT_EQ(p.at("fill.settled"), "1");
  EXPECT_EQ(read_config(path).dt, c.dt);
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::Group g = f.openGroup(layout::kParameters);
    g.removeAttr("fill.settled");
    g.removeAttr("run.duration");
  }
  p = read_parameters(path);
  EXPECT_EQ(p.at("fill.settled"), "1") << "the slot's copy";
  EXPECT_EQ(p.at("run.duration"), to_key_values(c).at("run.duration"));
  std::filesystem::remove(path);
}

// The inner numbering of the grains and its step survive a checkpoint file.
TEST(Checkpoint, GrainOrderAndSortedStepRoundTrip) {
  const std::string path = temp_path("order.h5");
  const Simulation s = bed(two_grains());
  const Averages av(two_grains());
  DynamicState state = s.save();
  state.order = {1, 0};
  state.sorted_step = 1234;
  { TrajectoryWriter w(path, s, true); }
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    write_checkpoint_slot(f, 0, state, av, OutputMark{0, 0}, {});
  }
  const DynamicState back = read_checkpoint_state(path);
  EXPECT_EQ(back.order, state.order);
  EXPECT_EQ(back.sorted_step, 1234);
  std::filesystem::remove(path);
}

// A slot's attribute changed after it was sealed (its step: the resume
// would go on from the wrong step, silently) makes the slot invalid: the
// other, older slot is the newest valid one, and with both changed none is.
TEST(Checkpoint, ASlotWhoseAttributesChangedIsNotValid) {
  const std::string path = temp_path("tampered.h5");
  const Simulation s = bed(two_grains());
  const Averages av(two_grains());
  DynamicState state = s.save();
  { TrajectoryWriter w(path, s, true); }
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    state.step = 100;
    write_checkpoint_slot(f, 4, state, av, OutputMark{3, 0}, {});
    state.step = 200;
    write_checkpoint_slot(f, 5, state, av, OutputMark{6, 0}, {});
    EXPECT_EQ(hdf5::newest_checkpoint_slot(f).second, 5);
    H5::Group g = f.openGroup(hdf5::checkpoint_slot_name(5));
    hdf5::set_attr(g, layout::checkpoint::kStep, 201L, H5::PredType::NATIVE_LONG);
    EXPECT_EQ(hdf5::newest_checkpoint_slot(f).second, 4) << "the changed slot is skipped";
    H5::Group older = f.openGroup(hdf5::checkpoint_slot_name(4));
    hdf5::set_attr(older, layout::checkpoint::kFrames, 2L, H5::PredType::NATIVE_LONG);
    EXPECT_EQ(hdf5::newest_checkpoint_slot(f).second, -1);
  }
  EXPECT_THROW(read_checkpoint_state(path), std::runtime_error);
  std::filesystem::remove(path);
}

// A slot whose object header fails its checksum (a sector torn by a power
// loss) is skipped like an invalid one: the other slot is the newest.
TEST(Checkpoint, ASlotWhoseHeaderFailsItsChecksumLeavesTheOther) {
  const std::string path = temp_path("torn.h5");
  const Simulation s = bed(two_grains());
  const Averages av(two_grains());
  DynamicState state = s.save();
  { TrajectoryWriter w(path, s, true); }
  haddr_t header = 0;
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    state.step = 100;
    write_checkpoint_slot(f, 4, state, av, OutputMark{3, 0}, {});
    state.step = 200;
    write_checkpoint_slot(f, 5, state, av, OutputMark{6, 0}, {});
    H5O_info_t info;
    ASSERT_GE(H5Oget_info_by_name(f.getId(), hdf5::checkpoint_slot_name(5).c_str(), &info, H5P_DEFAULT), 0);
    header = info.addr;
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(header));
    char sig[4];
    f.read(sig, 4);
    ASSERT_EQ(std::string(sig, 4), "OHDR");
    f.seekp(static_cast<std::streamoff>(header + 6));
    f.put('\x7f');
  }
  EXPECT_FALSE(throws_in_child([&] {
    H5::H5File f(path, H5F_ACC_RDONLY);
    if (hdf5::newest_checkpoint_slot(f).second != 4) throw std::runtime_error("not the older slot");
  })) << "the older slot is the newest valid one";
  std::filesystem::remove(path);
}

// Each grain's radius survives a checkpoint file, and a restored simulation
// has grains of those radii and the masses that go with them.
TEST(Checkpoint, GrainRadiiRoundTrip) {
  const std::string path = temp_path("radii.h5");
  SimConfig c = two_grains();
  c.light.count = 2;
  c.heavy.count = 0;
  c.light.diameter_spread = 0.2;
  Simulation s(c);
  s.add_grains(kLight, {Vec3(-0.01, 0.01, 0.01), Vec3(0.01, 0.01, 0.01)}, {0.0017, 0.0023});
  const Averages av(c);
  { TrajectoryWriter w(path, s, true); }
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    write_checkpoint_slot(f, 0, s.save(), av, OutputMark{0, 0}, {});
  }
  const DynamicState back = read_checkpoint_state(path);
  EXPECT_EQ(back.radius, (std::vector<double>{0.0017, 0.0023}));
  Simulation t(c);
  t.restore(back);
  EXPECT_EQ(t.radius(), s.radius());
  EXPECT_EQ(t.mass(), s.mass());
  EXPECT_NEAR(t.mass()[1] / t.mass()[0], std::pow(23.0 / 17.0, 3), 1e-12);
  std::filesystem::remove(path);
}

TEST(Xdmf, OneGridPerFrameWithItsTimeAndTheFileByName) {
  const std::string path = temp_path("sidecar.xdmf");
  write_xdmf(path, "/some/dir/run.h5", 7, {0.0, 0.5, 1.25});
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  size_t grids = 0;
  for (size_t at = s.find("<Grid Name=\"frame"); at != std::string::npos; at = s.find("<Grid Name=\"frame", at + 1))
    ++grids;
  EXPECT_EQ(grids, 3u);
  EXPECT_NE(s.find("<Time Value=\"1.25\"/>"), std::string::npos);
  EXPECT_NE(s.find("NumberOfElements=\"7\""), std::string::npos);
  EXPECT_NE(s.find(">run.h5:/particles/grains/position/value<"), std::string::npos);
  EXPECT_EQ(s.find("/some/dir"), std::string::npos) << "named by file name, to move with the sidecar";
  std::filesystem::remove(path);
  EXPECT_THROW(write_xdmf("/nonexistent-dir/x.xdmf", "run.h5", 1, {0.0}), std::runtime_error);
}

TEST(Xdmf, FrameTimesReadBackToTheLastBit) {
  const std::string path = temp_path("times.xdmf");
  const double t = 0.010009036144578313;  // a frame on the step nearest 0.01 s at dt = auto
  write_xdmf(path, "run.h5", 1, {0.0, t});
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const size_t at = s.find("<Time Value=\"", s.find("frame1"));
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(std::stod(s.substr(at + 13)), t);
  std::filesystem::remove(path);
}

TEST(Xdmf, AFileNameWithXmlCharactersIsEscaped) {
  const std::string path = temp_path("escaped.xdmf");
  write_xdmf(path, "/d/a&b<c>\"d'.h5", 1, {0.0});
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find(">a&amp;b&lt;c&gt;&quot;d&apos;.h5:/particles/grains/position/value<"), std::string::npos);
  EXPECT_EQ(s.find("a&b"), std::string::npos);
  std::filesystem::remove(path);
}

// A file whose superblock records an end past its physical end (as a kill
// between HDF5's superblock write and its extension of the file leaves it)
// is refused by H5Fopen and opens once extended with zeros to that end.
TEST(StoredEndOfFile, AFileShorterThanItsSuperblockSaysIsExtendedAndOpens) {
  const std::string path = temp_path("short_of_eof.h5");
  {
    H5::H5File f(path, H5F_ACC_TRUNC);
    const hsize_t n = 1000;
    H5::DataSpace space(1, &n);
    std::vector<double> v(n, 2.5);
    f.createDataSet("x", H5::PredType::NATIVE_DOUBLE, space).write(v.data(), H5::PredType::NATIVE_DOUBLE);
  }
  const uintmax_t size = std::filesystem::file_size(path);
  EXPECT_FALSE(extend_to_stored_end_of_file(path)) << "a whole file is left as is";
  {  // record an end 4096 bytes past the file's: superblock v0, end of file at byte 40
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    unsigned char b[8];
    uint64_t end = size + 4096;
    for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(end >> (8 * k));
    f.seekp(40);
    f.write(reinterpret_cast<const char*>(b), 8);
  }
  EXPECT_THROW(H5::H5File(path, H5F_ACC_RDONLY), H5::Exception);
  EXPECT_TRUE(extend_to_stored_end_of_file(path));
  EXPECT_EQ(std::filesystem::file_size(path), size + 4096);
  H5::H5File f(path, H5F_ACC_RDONLY);
  std::vector<double> v(1000);
  f.openDataSet("x").read(v.data(), H5::PredType::NATIVE_DOUBLE);
  EXPECT_EQ(v[999], 2.5);
  EXPECT_FALSE(extend_to_stored_end_of_file(path));
  std::filesystem::remove(path);
}

// A file another process holds open through HDF5 (its flock, taken here on
// a descriptor of our own) may be mid-write: it is never resized, though its
// superblock records an end past its physical end.
TEST(StoredEndOfFile, AFileLockedByItsWriterIsLeftAsIs) {
  const std::string path = temp_path("locked_short_of_eof.h5");
  {
    H5::H5File f(path, H5F_ACC_TRUNC);
    const hsize_t n = 100;
    std::vector<double> v(n, 1.0);
    f.createDataSet("x", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n)).write(v.data(), H5::PredType::NATIVE_DOUBLE);
  }
  const uintmax_t size = std::filesystem::file_size(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    unsigned char b[8];
    const uint64_t end = size + 4096;
    for (int k = 0; k < 8; ++k) b[k] = static_cast<unsigned char>(end >> (8 * k));
    f.seekp(40);
    f.write(reinterpret_cast<const char*>(b), 8);
  }
  const int writer = ::open(path.c_str(), O_RDWR);
  ASSERT_GE(writer, 0);
  ASSERT_EQ(::flock(writer, LOCK_EX | LOCK_NB), 0);
  EXPECT_FALSE(extend_to_stored_end_of_file(path));
  EXPECT_EQ(std::filesystem::file_size(path), size) << "a locked file is not resized";
  ::close(writer);
  EXPECT_TRUE(extend_to_stored_end_of_file(path)) << "unlocked, it is repaired";
  EXPECT_EQ(std::filesystem::file_size(path), size + 4096);
  std::filesystem::remove(path);
}

// A /parameters attribute holding two strings where one belongs (a damaged
// dataspace) is refused by name: read into one pointer, HDF5 would write two.
TEST(TrajectoryReader, AParameterOfTwoStringsIsRefused) {
  const std::string path = temp_path("two_strings.h5");
  {
    H5::H5File f(path, H5F_ACC_TRUNC);
    H5::Group g = f.createGroup("/parameters");
    const hsize_t two = 2;
    const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    const char* values[2] = {"0.28", "0.78"};
    g.createAttribute("contact.friction", type, H5::DataSpace(1, &two)).write(type, values);
  }
  try {
    read_parameters(path);
    ADD_FAILURE() << "two strings read as one";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contact.friction holds more than one string"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(StoredEndOfFile, AnythingButAnHdf5FileIsLeftAsIs) {
  const std::string path = temp_path("not_hdf5.txt");
  std::ofstream(path) << "ITEM: TIMESTEP\n0\n" << std::string(100, 'x');
  EXPECT_FALSE(extend_to_stored_end_of_file(path));
  EXPECT_EQ(std::filesystem::file_size(path), 117u);
  EXPECT_FALSE(extend_to_stored_end_of_file(temp_path("does_not_exist.h5")));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace drumseg::sim
