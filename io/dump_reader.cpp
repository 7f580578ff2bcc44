#include "dump_reader.h"

#include "frame_check.h"
#include "line_reader.h"
#include "theory/number_text.h"


#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string_view>

namespace drumseg::io {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Splits on blanks into at most `max` fields; returns the number of fields
// (counting beyond max).
int split(std::string_view s, std::string_view* out, int max) {
  int n = 0;
  size_t i = 0;
  const size_t len = s.size();
  while (i < len) {
    while (i < len && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= len) break;
    const size_t b = i;
    while (i < len && s[i] != ' ' && s[i] != '\t') ++i;
    if (n < max) out[n] = s.substr(b, i - b);
    ++n;
  }
  return n;
}

bool parse(std::string_view s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

bool parse(std::string_view s, long& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

DumpFrameSource::Columns parse_columns(std::string_view header) {
  DumpFrameSource::Columns c;
  std::vector<std::string_view> names(256);
  const int n = split(header, names.data(), 256);
  if (n > 256) throw std::invalid_argument("more than 256 columns");
  c.count = n;
  for (int k = 0; k < n; ++k) {
    const std::string_view name = names[k];
    int* slot = nullptr;
    if (name == "id") slot = &c.id;
    else if (name == "type") slot = &c.type;
    else if (name == "x" || name == "xu") slot = &c.x;
    else if (name == "y" || name == "yu") slot = &c.y;
    else if (name == "z" || name == "zu") slot = &c.z;
    else if (name == "vx") slot = &c.vx;
    else if (name == "vy") slot = &c.vy;
    else if (name == "vz") slot = &c.vz;
    else if (name == "mass") slot = &c.mass;
    else if (name == "radius") slot = &c.radius;
    else if (name == "diameter") slot = &c.diameter;
    if (slot && *slot < 0) *slot = k;
  }
  std::string missing;
  const std::pair<const char*, int> required[] = {{"id", c.id}, {"type", c.type}, {"x", c.x},   {"y", c.y},
                                                  {"z", c.z},   {"vx", c.vx},     {"vy", c.vy}, {"vz", c.vz}};
  for (const auto& [name, index] : required)
    if (index < 0) missing += std::string(missing.empty() ? "" : ", ") + name;
  if (!missing.empty()) throw std::invalid_argument("ITEM: ATOMS lacks the required column(s) " + missing);
  return c;
}

// What each column of an atom line holds, for the one-pass parse.
enum Role : unsigned char { kSkip, kId, kType, kX, kY, kZ, kVx, kVy, kVz, kMass, kRadius, kDiameter, kRoles };

std::vector<unsigned char> column_roles(const DumpFrameSource::Columns& c) {
  std::vector<unsigned char> r(static_cast<size_t>(c.count), kSkip);
  const std::pair<int, Role> used[] = {{c.id, kId}, {c.type, kType}, {c.x, kX},         {c.y, kY},
                                       {c.z, kZ},   {c.vx, kVx},     {c.vy, kVy},       {c.vz, kVz},
                                       {c.mass, kMass}, {c.radius, kRadius}, {c.diameter, kDiameter}};
  for (const auto& [k, role] : used)
    if (k >= 0) r[static_cast<size_t>(k)] = role;
  return r;
}

struct AtomLine {
  long id = 0, type = 0;
  double v[kRoles] = {};  // by Role
};

// One atom line in one pass (fields found and converted together). False
// for anything unusual (a wrong field count, a bad or non-finite number, a
// type beyond 32 bits): the caller's careful path then names the problem.
bool parse_atom_line(std::string_view s, const unsigned char* role, int count, AtomLine& a) {
  const char* p = s.data();
  const char* const end = p + s.size();
  auto blank = [](char ch) { return ch == ' ' || ch == '\t'; };
  for (int k = 0; k < count; ++k) {
    while (p < end && blank(*p)) ++p;
    if (p == end) return false;
    const unsigned char r = role[k];
    const char* q = p;
    if (r == kSkip) {
      while (q < end && !blank(*q)) ++q;
    } else if (r == kId || r == kType) {
      long v = 0;
      const auto res = std::from_chars(p, end, v);
      if (res.ec != std::errc()) return false;
      if (r == kType && (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())) return false;
      (r == kId ? a.id : a.type) = v;
      q = res.ptr;
    } else {
      double v = 0;
      const auto res = std::from_chars(p, end, v);
      if (res.ec != std::errc() || !std::isfinite(v)) return false;
      a.v[r] = v;
      q = res.ptr;
    }
    if (q < end && !blank(*q)) return false;
    p = q;
  }
  while (p < end && blank(*p)) ++p;
  return p == end;
}

}  // namespace

DumpFrameSource::DumpFrameSource(const std::string& path, DumpOptions options, WarningSink warn)
    : path_(path), options_(std::move(options)), warn_(std::move(warn)) {
  validate(options_.drum);
  if (!std::isnan(options_.dt) && !(options_.dt > 0))
    theory::throw_out_of_range("dt", options_.dt, "> 0 s");
  reader_ = std::make_unique<LineReader>(path);
  const Status s = read_raw(raw_);
  if (s == Status::end) throw std::runtime_error(path + ": no frame in the file (empty dump?)");
  if (s == Status::truncated) {
    std::string atoms;
    if (raw_.declared_atoms >= 0)
      atoms = ": NUMBER OF ATOMS = " + std::to_string(raw_.declared_atoms) + ", the file ends after " +
              std::to_string(raw_.id.size()) + " atom line(s)";
    throw std::runtime_error(path + ": frame 0 (from line " + std::to_string(raw_.first_line) +
                             ") is incomplete (truncated file)" + atoms);
  }
  set_up_grains(raw_);
  have_pending_ = true;
}

DumpFrameSource::~DumpFrameSource() = default;

DumpFrameSource::Status DumpFrameSource::read_raw(Raw& raw) {
  LineReader& in = *reader_;
  std::string_view line;
  bool terminated = true;
  const long frame = frame_count_;
  auto where = [&] { return path_ + ": frame " + std::to_string(frame) + ", line " + std::to_string(in.line_number()); };
  auto fail = [&](const std::string& what) { throw std::runtime_error(where() + ": " + what); };
  // Next line; false when the file ends (mid-frame: truncated).
  auto next_line = [&]() { return in.next(line, terminated); };

  // Skip blank lines before the frame.
  do {
    if (!next_line()) return Status::end;
  } while (trim(line).empty());
  raw.first_line = in.line_number();
  raw.time = std::numeric_limits<double>::quiet_NaN();
  raw.declared_atoms = -1;
  raw.id.clear();
  // The value line after an ITEM; false when the file ends there.
  auto value_line = [&]() { return next_line() && terminated; };
  // LAMMPS 2021 with dump_modify time/units yes writes these before TIMESTEP.
  while (terminated && (trim(line) == "ITEM: TIME" || trim(line) == "ITEM: UNITS")) {
    const bool is_time = trim(line) == "ITEM: TIME";
    if (!value_line()) return Status::truncated;
    if (is_time && !parse(trim(line), raw.time)) fail("bad ITEM: TIME value '" + std::string(line.substr(0, 60)) + "'");
    if (!next_line()) return Status::truncated;
  }
  if (trim(line) != "ITEM: TIMESTEP") {
    if (!terminated) return Status::truncated;
    fail("expected 'ITEM: TIMESTEP', got '" + std::string(line.substr(0, 60)) + "'");
  }
  if (!value_line()) return Status::truncated;
  if (!parse(trim(line), raw.step)) fail("bad ITEM: TIMESTEP value '" + std::string(line.substr(0, 60)) + "'");
  long atoms = -1;
  for (;;) {
    if (!next_line()) return Status::truncated;
    const std::string_view item = trim(line);
    if (!terminated) return Status::truncated;
    if (item.substr(0, 6) != "ITEM: ") fail("expected an ITEM: line, got '" + std::string(item.substr(0, 60)) + "'");
    const std::string_view what = item.substr(6);
    if (what == "TIMESTEP") {
      fail("ITEM: TIMESTEP before the ATOMS of the previous frame");
    } else if (what == "TIME") {
      if (!value_line()) return Status::truncated;
      if (!parse(trim(line), raw.time)) fail("bad ITEM: TIME value '" + std::string(line.substr(0, 60)) + "'");
    } else if (what == "UNITS") {
      if (!value_line()) return Status::truncated;
    } else if (what == "NUMBER OF ATOMS") {
      if (!value_line()) return Status::truncated;
      if (!parse(trim(line), atoms) || atoms < 0)
        fail("bad ITEM: NUMBER OF ATOMS value '" + std::string(line.substr(0, 60)) + "'");
    } else if (what.substr(0, 10) == "BOX BOUNDS") {
      for (int k = 0; k < 3; ++k)
        if (!value_line()) return Status::truncated;
    } else if (what.substr(0, 5) == "ATOMS") {
      if (atoms < 0) fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
      try {
        raw.columns = parse_columns(what.substr(5));
      } catch (const std::invalid_argument& e) {
        fail(e.what());
      }
      break;
    } else {
      fail("unknown item '" + std::string(item.substr(0, 60)) + "'");
    }
  }
  const Columns& c = raw.columns;
  // The arrays grow with the atoms actually read: the header's count is not
  // trusted for an allocation (a corrupt count would ask for any memory).
  const size_t n = static_cast<size_t>(atoms);
  raw.declared_atoms = atoms;
  const size_t reserve = std::min<size_t>(n, size_t{1} << 16);
  raw.id.clear();
  raw.id.reserve(reserve);
  raw.type.clear();
  raw.type.reserve(reserve);
  for (auto* v : {&raw.x, &raw.y, &raw.z, &raw.vx, &raw.vy, &raw.vz, &raw.mass, &raw.radius}) {
    v->clear();
    v->reserve(reserve);
  }
  std::vector<std::string_view> f(static_cast<size_t>(c.count));
  const std::vector<unsigned char> roles = column_roles(c);
  AtomLine a;
  for (size_t i = 0; i < n; ++i) {
    if (!next_line()) return Status::truncated;
    if (!terminated) return Status::truncated;
    if (parse_atom_line(line, roles.data(), c.count, a)) {
      raw.id.push_back(a.id);
      raw.type.push_back(static_cast<int>(a.type));
      raw.x.push_back(a.v[kX]);
      raw.y.push_back(a.v[kY]);
      raw.z.push_back(a.v[kZ]);
      raw.vx.push_back(a.v[kVx]);
      raw.vy.push_back(a.v[kVy]);
      raw.vz.push_back(a.v[kVz]);
      if (c.mass >= 0) raw.mass.push_back(a.v[kMass]);
      if (c.radius >= 0) raw.radius.push_back(a.v[kRadius]);
      else if (c.diameter >= 0) raw.radius.push_back(0.5 * a.v[kDiameter]);
      continue;
    }
    // The careful path: finds and names what is wrong with the line.
    const int got = split(line, f.data(), c.count);
    if (got != c.count)
      fail("expected " + std::to_string(c.count) + " columns, got " + std::to_string(got) + " (atom " +
           std::to_string(i + 1) + " of " + std::to_string(n) + ")");
    long id = 0, type = 0;
    if (!parse(f[c.id], id)) fail("bad id '" + std::string(f[c.id].substr(0, 40)) + "'");
    if (!parse(f[c.type], type) || type < std::numeric_limits<int>::min() || type > std::numeric_limits<int>::max())
      fail("bad type '" + std::string(f[c.type].substr(0, 40)) + "' (allowed: an integer that fits 32 bits)");
    raw.id.push_back(id);
    raw.type.push_back(static_cast<int>(type));
    const std::pair<int, std::vector<double>*> cols[] = {{c.x, &raw.x},   {c.y, &raw.y},   {c.z, &raw.z},
                                                         {c.vx, &raw.vx}, {c.vy, &raw.vy}, {c.vz, &raw.vz}};
    for (const auto& [k, v] : cols) {
      double value = 0;
      if (!parse(f[k], value)) fail("bad number '" + std::string(f[k].substr(0, 40)) + "'");
      v->push_back(value);
    }
    double value = 0;
    if (c.mass >= 0) {
      if (!parse(f[c.mass], value)) fail("bad mass '" + std::string(f[c.mass].substr(0, 40)) + "'");
      raw.mass.push_back(value);
    }
    if (c.radius >= 0) {
      if (!parse(f[c.radius], value)) fail("bad radius '" + std::string(f[c.radius].substr(0, 40)) + "'");
      raw.radius.push_back(value);
    } else if (c.diameter >= 0) {
      if (!parse(f[c.diameter], value)) fail("bad diameter '" + std::string(f[c.diameter].substr(0, 40)) + "'");
      raw.radius.push_back(0.5 * value);
    }
  }
  return Status::ok;
}

void DumpFrameSource::set_up_grains(const Raw& raw) {
  const size_t n = raw.id.size();
  if (n == 0) throw std::runtime_error(path_ + ": the first frame has no atoms");
  std::vector<size_t> perm(n);
  for (size_t i = 0; i < n; ++i) perm[i] = i;
  std::sort(perm.begin(), perm.end(), [&](size_t a, size_t b) { return raw.id[a] < raw.id[b]; });
  grains_.id.resize(n);
  for (size_t k = 0; k < n; ++k) grains_.id[k] = raw.id[perm[k]];
  for (size_t k = 1; k < n; ++k)
    if (grains_.id[k] == grains_.id[k - 1])
      throw std::runtime_error(path_ + ": frame 0: atom id " + std::to_string(grains_.id[k]) + " appears twice");
  min_id_ = grains_.id.front();
  max_id_ = grains_.id.back();
  // The span in unsigned arithmetic: ids near both ends of the 64-bit range
  // would overflow a signed subtraction.
  contiguous_ids_ = static_cast<unsigned long>(max_id_) - static_cast<unsigned long>(min_id_) == n - 1;
  if (!contiguous_ids_)
    for (size_t k = 0; k < n; ++k) id_index_[grains_.id[k]] = static_cast<long>(k);

  grains_.radius.assign(n, 0.5 * options_.drum.grain_diameter);
  if (!raw.radius.empty())
    for (size_t k = 0; k < n; ++k) grains_.radius[k] = raw.radius[perm[k]];
  grains_.mass.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (!raw.mass.empty())
    for (size_t k = 0; k < n; ++k) grains_.mass[k] = raw.mass[perm[k]];

  first_type_.resize(n);
  for (size_t k = 0; k < n; ++k) first_type_[k] = raw.type[perm[k]];
  grains_.species.assign(n, kLight);
  const auto& heavy = options_.heavy_types;
  const auto& light = options_.light_types;
  if (!heavy.empty() || !light.empty()) {
    for (const int t : heavy)
      if (std::find(light.begin(), light.end(), t) != light.end())
        throw std::invalid_argument("type " + std::to_string(t) + " is in both heavy-types and light-types");
    for (size_t k = 0; k < n; ++k) {
      const int t = raw.type[perm[k]];
      const bool is_heavy = std::find(heavy.begin(), heavy.end(), t) != heavy.end();
      const bool is_light = std::find(light.begin(), light.end(), t) != light.end();
      if (!heavy.empty() && !light.empty() && !is_heavy && !is_light)
        throw std::invalid_argument(path_ + ": atom type " + std::to_string(t) +
                                    " is in neither heavy-types nor light-types");
      grains_.species[k] = (is_heavy || (heavy.empty() && !is_light)) ? kHeavy : kLight;
    }
    return;
  }
  std::vector<double> key(n);
  std::string basis;
  if (!raw.mass.empty()) {
    basis = raw.radius.empty() ? "mass" : "density";
    for (size_t k = 0; k < n; ++k) {
      const double r = grains_.radius[k];
      key[k] = raw.radius.empty() ? grains_.mass[k] : grains_.mass[k] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    }
  } else if (!raw.radius.empty()) {
    basis = "radius";
    key = grains_.radius;
  } else {
    throw std::invalid_argument(path_ +
                                ": cannot tell heavy from light grains: no mass or radius column; set "
                                "heavy-types and/or light-types");
  }
  const auto [lo, hi] = std::minmax_element(key.begin(), key.end());
  if (!(*hi - *lo > 1e-9 * std::abs(*hi)))
    throw std::invalid_argument(path_ + ": cannot tell heavy from light grains: every grain has the same " + basis +
                                "; set heavy-types and/or light-types");
  const double split_value = 0.5 * (*lo + *hi);
  for (size_t k = 0; k < n; ++k) grains_.species[k] = key[k] > split_value ? kHeavy : kLight;
  if (basis == "radius" && warn_)
    warn_(path_ + ": no mass column: the larger grains are taken as heavy (one material density assumed); set "
                  "heavy-types/light-types to say otherwise");
}

long DumpFrameSource::index_of(long id) const {
  if (contiguous_ids_) return id >= min_id_ && id <= max_id_ ? id - min_id_ : -1;  // the span fits: n - 1
  const auto it = id_index_.find(id);
  return it == id_index_.end() ? -1 : it->second;
}

bool DumpFrameSource::next(Frame& fr) {
  if (!have_pending_) {
    const Status s = read_raw(raw_);
    const std::string cut = reader_->stream_cut() ? " (gzip stream cut short: truncated file)" : "";
    if (s == Status::end) {
      if (warn_ && !cut.empty()) warn_(path_ + ": the file ends after frame " + std::to_string(frame_count_ - 1) + cut);
      return false;
    }
    if (s == Status::truncated) {
      // A last frame cut short is skipped; one whose header claims another
      // atom count than the first frame's is corrupt, not merely cut.
      if (raw_.declared_atoms >= 0 && raw_.declared_atoms != static_cast<long>(grains_.size()))
        throw std::runtime_error(path_ + ": frame " + std::to_string(frame_count_) + " (from line " +
                                 std::to_string(raw_.first_line) + "): NUMBER OF ATOMS = " +
                                 std::to_string(raw_.declared_atoms) + " differs from " +
                                 std::to_string(grains_.size()) + " in the first frame");
      if (warn_)
        warn_(path_ + ": the last frame (frame " + std::to_string(frame_count_) + ", from line " +
              std::to_string(raw_.first_line) + ") is incomplete; skipped" + cut);
      return false;
    }
  }
  have_pending_ = false;
  const long frame = frame_count_;
  const size_t n = grains_.size();
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path_ + ": frame " + std::to_string(frame) + " (from line " +
                             std::to_string(raw_.first_line) + "): " + what);
  };
  if (raw_.id.size() != n)
    fail("NUMBER OF ATOMS = " + std::to_string(raw_.id.size()) + " differs from " + std::to_string(n) +
         " in the first frame");
  if (std::isnan(raw_.time)) {
    if (std::isnan(options_.dt)) fail("the dump has no ITEM: TIME; set dt (seconds per timestep)");
    raw_.time = static_cast<double>(raw_.step) * options_.dt;
  }
  const DrumDescription& d = options_.drum;
  fr.step = raw_.step;
  fr.time = raw_.time;
  fr.drum_position = d.drum_position(fr.time);
  fr.drum_velocity = d.drum_velocity(fr.time);
  fr.phase = d.phase(fr.time);
  fr.resize(n);
  order_.assign(n, -1);
  for (size_t r = 0; r < n; ++r) {
    const long k = index_of(raw_.id[r]);
    if (k < 0) fail("atom id " + std::to_string(raw_.id[r]) + " is not in the first frame");
    if (order_[static_cast<size_t>(k)] >= 0) fail("atom id " + std::to_string(raw_.id[r]) + " appears twice");
    order_[static_cast<size_t>(k)] = static_cast<long>(r);
    if (raw_.type[r] != first_type_[static_cast<size_t>(k)])
      fail("atom id " + std::to_string(raw_.id[r]) + " has type " + std::to_string(raw_.type[r]) + " where frame 0 gave " +
           std::to_string(first_type_[static_cast<size_t>(k)]) + ": a grain cannot change species");
    const DrumFrameState s = to_drum_frame(d, fr.drum_position, fr.drum_velocity, raw_.x[r], raw_.y[r], raw_.z[r],
                                           raw_.vx[r], raw_.vy[r], raw_.vz[r]);
    const size_t i = static_cast<size_t>(k);
    fr.x[i] = s.x;
    fr.y[i] = s.y;
    fr.z[i] = s.z;
    fr.vx[i] = s.vx;
    fr.vy[i] = s.vy;
    fr.vz[i] = s.vz;
    fr.vz_lab[i] = s.vz_lab;
  }
  if (const std::string bad = implausible_grain(fr, grains_, d); !bad.empty()) fail(bad);
  ++frame_count_;
  return true;
}

TimeRange DumpFrameSource::time_range() {
  LineReader in(path_);
  std::string_view line;
  bool terminated = true;
  TimeRange r;
  bool first = true;
  auto value = [&](double& v) {
    if (!in.next(line, terminated) || !terminated) return false;
    return parse(trim(line), v);
  };
  double pending_step = 0.0;
  bool have_step = false;
  auto close_frame = [&](double t) {
    if (first) r.first = t;
    r.last = t;
    first = false;
    ++r.frames;
  };
  double time = std::numeric_limits<double>::quiet_NaN(), next_time = time;
  bool atoms_seen = false;  // the current frame's ATOMS item has passed
  while (in.next(line, terminated)) {
    if (line.size() < 6 || line[0] != 'I' || line.substr(0, 6) != "ITEM: ") continue;
    const std::string_view item = trim(line);
    if (item == "ITEM: TIMESTEP") {
      if (have_step) close_frame(std::isnan(time) ? pending_step * options_.dt : time);
      time = next_time;  // an ITEM: TIME before this TIMESTEP belongs to it
      next_time = std::numeric_limits<double>::quiet_NaN();
      atoms_seen = false;
      have_step = value(pending_step);
    } else if (item == "ITEM: TIME") {
      double t = 0;
      if (value(t)) (atoms_seen || !have_step ? next_time : time) = t;
    } else if (item.substr(0, 11) == "ITEM: ATOMS") {
      atoms_seen = true;
    }
  }
  if (have_step) close_frame(std::isnan(time) ? pending_step * options_.dt : time);
  return r;
}

}  // namespace drumseg::io
