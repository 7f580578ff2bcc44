// Command-line / INI options shared by `drumseg analyze`, `classify`, `plot`,
// `report` and the Python module's keywords, as option tables
// (option_table.h): the dump reader's options (drum description, dt, species
// types), the analysis window and settings, and the classifier thresholds.
// Conversion validates once, here: the table's check() for ranges and words
// (OptionError naming the key: "flow = 'x' is not allowed; allowed: ..."),
// code for the rest (id lists, from before to, the drum description's own
// rules), so that the Python module's keywords read the same message.
#pragma once

#include <boost/program_options.hpp>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/classify.h"
#include "io/dump_reader.h"
#include "options/option_table.h"

namespace drumseg::analysis {

// --dt, --heavy-types, --light-types, --drum FILE, --drum-centre,
// --drum-radius, --drum-thickness, --drum-axis, --frame, --frequency,
// --gamma, --g, --phase0, --grain-diameter.
const options::OptionTable& reader_table();
boost::program_options::options_description reader_options();
io::DumpOptions dump_options_from(const boost::program_options::variables_map& vm);

// --from, --to, --steady-window, --steady-floor,
// --flow transport|eulerian-lab|eulerian-drum|period-mean-eulerian, --blocks, --theta-bins, --phase-bins, --mu.
const options::OptionTable& analysis_table();
boost::program_options::options_description analysis_options();
AnalysisOptions analysis_options_from(const boost::program_options::variables_map& vm);

// --vertical-threshold, --radial-threshold, --eyes-threshold, --significance,
// --min-column-speed, --min-qbar (defaults: ClassifierThresholds).
// validate(ClassifierThresholds) checks against this table's ranges.
const options::OptionTable& classifier_table();
boost::program_options::options_description classifier_options();
ClassifierThresholds thresholds_from(const boost::program_options::variables_map& vm);

// "1,2,5" -> {1, 2, 5}; `key` names the option in errors.
std::vector<long> parse_id_list(const std::string& key, const std::string& text);

}  // namespace drumseg::analysis
