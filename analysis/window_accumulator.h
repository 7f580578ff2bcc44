// The one shape of every measure analyze() takes over a file's window: it
// sees each frame of the window with what the frame pass measured of it,
// then writes its part of the result. A new measure is one accumulator
// (window_accumulators.h builds the list), one field list (schema/) and
// one test.
#pragma once

#include <vector>

#include "bed_measures.h"
#include "io/frame.h"
#include "segregation.h"

namespace drumseg::analysis {

struct AnalysisResult;

// What the frame pass gives each accumulator of one frame in the window.
struct WindowFrame {
  const io::Frame& frame;
  const io::GrainTable& grains;
  const MassCentres& centres;
  const SegregationIndices& indices;
  const MeasuredFilling& filling;
  const std::vector<double>& q_lab;       // Eulerian Q_z,j, boxes and v_z in the lab
  const std::vector<double>& counts_lab;  // grains per box
  const std::vector<double>& q_drum;      // boxes in the drum, v_z relative to it
  const std::vector<double>& counts_drum;
};

// What is known only when the window has been read: the blocks of the error
// scans and the frames that span one period (1 when none up to 64 do).
struct WindowEnd {
  int blocks = 0;
  int cycle = 1;
};

class WindowAccumulator {
 public:
  virtual ~WindowAccumulator() = default;
  virtual void add(const WindowFrame& f) = 0;
  virtual void finish(const WindowEnd& end, AnalysisResult& r) = 0;
};

}  // namespace drumseg::analysis
