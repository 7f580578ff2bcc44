#include "drum_description.h"
#include "theory/number_text.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace drumseg::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double to_number(const std::string& key, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (trim(text.substr(used)).empty() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("drum " + key + " = '" + text + "' is not a number");
}

void require(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (ok) return;
  theory::throw_out_of_range("drum " + key, value, allowed);
}

}  // namespace

double DrumDescription::omega() const { return 2.0 * std::numbers::pi * frequency; }
double DrumDescription::amplitude() const { return gamma * g / (omega() * omega()); }
double DrumDescription::drum_position(double t) const { return amplitude() * std::sin(omega() * t + phase0); }
double DrumDescription::drum_velocity(double t) const {
  return amplitude() * omega() * std::cos(omega() * t + phase0);
}
double DrumDescription::phase(double t) const {
  const double two_pi = 2.0 * std::numbers::pi;
  double p = std::fmod(omega() * t + phase0, two_pi);
  if (p < 0) p += two_pi;
  return p >= two_pi ? 0.0 : p;
}

void validate(const DrumDescription& d) {
  require(d.radius > 0 && d.radius <= 10, "radius", d.radius, "(0, 10] m");
  require(d.thickness > 0 && d.thickness <= 10, "thickness", d.thickness, "(0, 10] m");
  require(d.frequency > 0 && d.frequency <= 1e4, "frequency", d.frequency, "(0, 1e4] Hz");
  require(d.gamma >= 0 && d.gamma <= 100, "gamma", d.gamma, "[0, 100]");
  require(d.g > 0 && d.g <= 1e3, "g", d.g, "(0, 1e3] m/s^2");
  require(d.grain_diameter > 0 && d.grain_diameter < d.radius, "grain_diameter", d.grain_diameter,
          "(0, radius) m");
  require(std::isfinite(d.centre_x) && std::isfinite(d.centre_y) && std::isfinite(d.centre_z), "centre",
          d.centre_x + d.centre_y + d.centre_z, "finite numbers");
  require(std::isfinite(d.phase0), "phase0", d.phase0, "a finite number");
  if (d.axis != 'x' && d.axis != 'y')
    throw std::invalid_argument(std::string("drum axis = '") + d.axis + "' is not allowed; allowed: x, y");
}

void set_drum_key(DrumDescription& d, const std::string& key, const std::string& raw) {
  const std::string value = trim(raw);
  if (key == "centre" || key == "center") {
    std::istringstream in(value);
    std::string part;
    double c[3];
    int k = 0;
    while (std::getline(in, part, ',')) {
      if (k == 3) throw std::invalid_argument("drum centre = '" + value + "' needs three numbers x,y,z");
      c[k++] = to_number("centre", trim(part));
    }
    if (k != 3) throw std::invalid_argument("drum centre = '" + value + "' needs three numbers x,y,z");
    d.centre_x = c[0];
    d.centre_y = c[1];
    d.centre_z = c[2];
  } else if (key == "centre_x" || key == "center_x") {
    d.centre_x = to_number(key, value);
  } else if (key == "centre_y" || key == "center_y") {
    d.centre_y = to_number(key, value);
  } else if (key == "centre_z" || key == "center_z") {
    d.centre_z = to_number(key, value);
  } else if (key == "radius") {
    d.radius = to_number(key, value);
  } else if (key == "thickness") {
    d.thickness = to_number(key, value);
  } else if (key == "axis") {
    if (value != "x" && value != "y")
      throw std::invalid_argument("drum axis = '" + value + "' is not allowed; allowed: x, y");
    d.axis = value[0];
  } else if (key == "frame") {
    if (value != "lab" && value != "drum")
      throw std::invalid_argument("drum frame = '" + value + "' is not allowed; allowed: lab, drum");
    d.lab_frame = value == "lab";
  } else if (key == "frequency") {
    d.frequency = to_number(key, value);
  } else if (key == "gamma") {
    d.gamma = to_number(key, value);
  } else if (key == "g") {
    d.g = to_number(key, value);
  } else if (key == "phase0") {
    d.phase0 = to_number(key, value);
  } else if (key == "grain_diameter") {
    d.grain_diameter = to_number(key, value);
  } else {
    throw std::invalid_argument("unknown drum key '" + key +
                                "'; allowed: centre, centre_x, centre_y, centre_z, radius, thickness, axis, frame, "
                                "frequency, gamma, g, phase0, grain_diameter");
  }
}

DrumDescription read_drum_file(const std::string& path, DrumDescription d) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("drum: cannot open '" + path + "'");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto comment = line.find_first_of("#;");
    const std::string text = trim(comment == std::string::npos ? line : line.substr(0, comment));
    if (text.empty() || text == "[drum]") continue;
    const auto eq = text.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": expected 'key = value', got '" + text + "'");
    try {
      set_drum_key(d, trim(text.substr(0, eq)), text.substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  try {
    validate(d);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return d;
}

DrumFrameState to_drum_frame(const DrumDescription& d, double z_vib, double v_vib, double fx, double fy, double fz,
                             double fvx, double fvy, double fvz) {
  DrumFrameState s{};
  const bool along_y = d.axis == 'y';
  s.x = along_y ? fx - d.centre_x : fy - d.centre_y;
  s.y = along_y ? fy - (d.centre_y - 0.5 * d.thickness) : fx - (d.centre_x - 0.5 * d.thickness);
  s.vx = along_y ? fvx : fvy;
  s.vy = along_y ? fvy : fvx;
  const double bottom = d.centre_z - d.radius;
  if (d.lab_frame) {
    s.z = fz - bottom - z_vib;
    s.vz = fvz - v_vib;
    s.vz_lab = fvz;
  } else {
    s.z = fz - bottom;
    s.vz = fvz;
    s.vz_lab = fvz + v_vib;
  }
  return s;
}

}  // namespace drumseg::io
