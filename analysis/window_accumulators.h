// The accumulators analyze() runs over a window (window_accumulator.h): the
// mean mass centres, indices and filling; the Eulerian flow rates in the lab
// and the drum; the transport Q̄; the flow field; the period-mean Eulerian
// estimate; the bed's structure.
#pragma once

#include <memory>
#include <vector>

#include "analyze.h"
#include "window_accumulator.h"

namespace drumseg::analysis {

// The list for a file of `grains` in `drum`, with the analysis options and
// the flow regions (y range resolved) and the classifier's significance.
std::vector<std::unique_ptr<WindowAccumulator>> window_accumulators(const io::GrainTable& grains,
                                                                    const io::DrumDescription& drum,
                                                                    const AnalysisOptions& o,
                                                                    const FlowRegions& regions, double t_to,
                                                                    double significance);

}  // namespace drumseg::analysis
