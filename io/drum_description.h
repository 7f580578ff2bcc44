// DrumDescription: where the drum is in a trajectory file's coordinates and
// how it moves, so that a reader can bring every frame into the drum frame of
// DESIGN.md (x horizontal in the drum plane, y along the axis in [0, T_c],
// z up from the drum's bottom, circle centre at (x, z) = (0, R)).
//
// The file's drum has its axis along the file's y (default) or x, its centre
// (the midpoint of the axis, i.e. the circle centre halfway between the end
// plates) at `centre` when at rest, and moves vertically with
// z_vib(t) = A sin(2 pi f t + psi0), A = Gamma g / (2 pi f)^2. Coordinates
// in the file are either lab frame (the drum moves) or drum frame (it does
// not). With the axis along y:  X = x - c_x,  Y = y - (c_y - T/2),
// Z = z - (c_z - R) - z_vib(t) (lab) or z - (c_z - R) (drum frame); with
// the axis along x, the file's y plays the role of X and x that of Y.
// Lab vertical velocity v_z,lab = v_z,drum + z_vib'(t). SI units; the
// phase psi = (2 pi f t + psi0) mod 2 pi lies in [0, 2 pi).
//
// Defaults: the paper's drum (theory/paper_parameters.h), axis along y,
// bottom at z = 0 and front plate at y = 0 at rest, lab frame, psi0 = 0. An INI file (`--drum FILE`) holds `key = value` lines
// with the keys of set_drum_key (an optional [drum] section header and
// #/; comments are allowed).
#pragma once

#include <string>

#include "theory/paper_parameters.h"
#include "theory/wall_drive.h"

namespace drumseg::io {

struct DrumDescription {
  double centre_x = 0.0;    // [m] file coordinates of the drum centre at rest
  double centre_y = 0.5 * theory::kPaperDrumThickness;  // [m]
  double centre_z = theory::kPaperDrumRadius;  // [m]: bottom at z = 0
  double radius = theory::kPaperDrumRadius;  // R [m]
  double thickness = theory::kPaperDrumThickness;  // T_c [m]
  char axis = 'y';          // 'y' or 'x': the file axis the drum axis lies along
  bool lab_frame = true;    // file coordinates move with the drum (lab) or not
  double frequency = theory::kPaperFrequency;  // f [Hz]
  double gamma = theory::kPaperGamma;  // Gamma = A (2 pi f)^2 / g
  double g = theory::kStandardGravity;  // [m/s^2]
  double phase0 = 0.0;      // psi0 [rad]
  double grain_diameter = theory::kGrainDiameter;  // [m] used when a dump has no radius/diameter column

  double omega() const;                  // 2 pi f
  double amplitude() const;              // A
  double drum_position(double t) const;  // z_vib(t)
  double drum_velocity(double t) const;  // z_vib'(t)
  double phase(double t) const;          // psi in [0, 2 pi)
};

// Throws std::invalid_argument naming the first key out of range.
void validate(const DrumDescription& d);

// Sets one key: centre (x,y,z comma list), centre_x, centre_y, centre_z,
// radius, thickness, axis (x|y), frame (lab|drum), frequency, gamma, g,
// phase0, grain_diameter. Unknown keys and bad values throw
// std::invalid_argument naming the key.
void set_drum_key(DrumDescription& d, const std::string& key, const std::string& value);

// Reads an INI file of such keys over `base`; errors name the file and line.
DrumDescription read_drum_file(const std::string& path, DrumDescription base = {});

// File position/velocity of one grain to the drum frame; also the lab
// vertical velocity. z_vib and v_vib are d.drum_position(t) and
// d.drum_velocity(t) of the frame (computed once per frame by the caller).
struct DrumFrameState {
  double x, y, z, vx, vy, vz, vz_lab;
};
DrumFrameState to_drum_frame(const DrumDescription& d, double z_vib, double v_vib, double fx, double fy, double fz,
                             double fvx, double fvy, double fvz);

}  // namespace drumseg::io
