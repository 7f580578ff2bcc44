// Reader of LAMMPS / LIGGGHTS text dumps (`dump custom`), plain or gzip
// (detected from the content, not the name), streaming one frame at a time.
//
// Each frame: ITEM: TIMESTEP, optionally ITEM: TIME (LAMMPS `dump_modify
// time yes`) and ITEM: UNITS, ITEM: NUMBER OF ATOMS, ITEM: BOX BOUNDS (3
// lines), ITEM: ATOMS <columns> and one line per atom. Columns are found by
// that header: id, type, x|xu, y|yu, z|zu, vx, vy, vz are required; mass,
// radius, diameter are used when present; others are ignored. Atoms may come
// in any order: they are sorted by id (the GrainTable order), and every
// frame must hold the same ids. Time = ITEM: TIME when present, else
// TIMESTEP x dt (DumpOptions::dt; no dt and no TIME is an error).
// Coordinates go to the drum frame with DumpOptions::drum (see
// drum_description.h).
//
// Species, from the first frame: DumpOptions::heavy_types / light_types
// (one list alone: the other types are the other species); else a mass
// column (density = mass / (4/3 pi r^3) with a radius or diameter column,
// else the mass itself; denser than the midpoint of the extremes = heavy);
// else a radius/diameter column with two sizes (larger = heavy, which assumes
// one material density, reported as a warning); equal values, or none of
// these, throw std::invalid_argument saying what to pass.
//
// Errors throw std::runtime_error naming the file, frame and line: missing
// columns, bad numbers, a changing atom count or id set, duplicate ids,
// corrupt gzip data, grains far outside the drum or absurdly fast
// (frame_check.h). Memory grows with the atoms actually read, never with the
// header's NUMBER OF ATOMS; ids may be any 64-bit integers. A dump whose last frame is cut short (a run still
// writing or killed; for gzip, a stream that ends early) is reported through
// the warning sink and that frame is skipped. ITEM: TIME and ITEM: UNITS may
// come before ITEM: TIMESTEP (LAMMPS 2021 with dump_modify time/units yes).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "frame.h"
#include "hdf5_reader.h"

namespace drumseg::io {

struct DumpOptions {
  DrumDescription drum;
  double dt = std::numeric_limits<double>::quiet_NaN();  // [s] per timestep; NaN: the dump must carry ITEM: TIME
  std::vector<int> heavy_types;
  std::vector<int> light_types;
};

class LineReader;

class DumpFrameSource : public FrameSource {
 public:
  DumpFrameSource(const std::string& path, DumpOptions options, WarningSink warn = stderr_warnings());
  ~DumpFrameSource() override;
  bool next(Frame& frame) override;
  const GrainTable& grains() const override { return grains_; }
  const DrumDescription& drum() const override { return options_.drum; }
  const std::string& path() const override { return path_; }
  TimeRange time_range() override;

  // Column layout of one ITEM: ATOMS header (-1: absent).
  struct Columns {
    int count = 0;
    int id = -1, type = -1, x = -1, y = -1, z = -1, vx = -1, vy = -1, vz = -1;
    int mass = -1, radius = -1, diameter = -1;
  };

 private:
  // One frame as read from the file, in file coordinates and file order.
  struct Raw {
    long step = 0;
    double time = std::numeric_limits<double>::quiet_NaN();
    long first_line = 0;
    long declared_atoms = -1;  // ITEM: NUMBER OF ATOMS (-1: not reached)
    Columns columns;
    std::vector<long> id;
    std::vector<int> type;
    std::vector<double> x, y, z, vx, vy, vz, mass, radius;
  };
  enum class Status { ok, end, truncated };
  Status read_raw(Raw& raw);
  void set_up_grains(const Raw& raw);
  long index_of(long id) const;

  std::string path_;
  DumpOptions options_;
  WarningSink warn_;
  std::unique_ptr<LineReader> reader_;
  GrainTable grains_;
  long frame_count_ = 0;
  Raw raw_;
  bool have_pending_ = false;  // raw_ holds the first frame, read by the constructor
  long min_id_ = 0, max_id_ = 0;
  bool contiguous_ids_ = false;
  std::unordered_map<long, long> id_index_;
  std::vector<long> order_;  // scratch: file row -> grain index
  std::vector<int> first_type_;  // each grain's atom type in frame 0: a grain keeps its species
};

}  // namespace drumseg::io
