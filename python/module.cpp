// The Python module `drumseg`: the toolkit's theory, readers, analysis and
// classifier, returning the same content as the command line's JSON (built
// by the same library functions, converted by json_to_python.h), with
// options spelt as keyword arguments (keyword_options.h) and errors as
// Python exceptions (errors.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/bed_structure.h"
#include "analysis/blocking.h"
#include "options/option_table.h"
#include "schema/analysis_options.h"
#include "schema/summary_json.h"
#include "drumseg_version.h"
#include "errors.h"
#include "frames.h"
#include "json_to_python.h"
#include "keyword_options.h"
#include "sim/species.h"
#include "theory/table.h"

namespace py = pybind11;
namespace po = boost::program_options;
using namespace drumseg;

namespace {

// The options of `drumseg analyze` and `classify` besides files and outputs.
po::options_description analysis_keywords() {
  po::options_description o;
  o.add(analysis::analysis_options()).add(analysis::classifier_options()).add(analysis::reader_options());
  return o;
}

analysis::AnalysisResult analyze_path(const std::string& path, const py::kwargs& kwargs, bool use_wall_contacts) {
  const auto vm = python::parse_keywords(kwargs, analysis_keywords());
  const io::DumpOptions dump = analysis::dump_options_from(vm);
  const analysis::AnalysisOptions options = analysis::analysis_options_from(vm);
  const analysis::ClassifierThresholds thresholds = analysis::thresholds_from(vm);
  python::check_readable(path);
  py::gil_scoped_release nogil;
  return analysis::analyze_file(path, dump, options, thresholds, {}, python::python_warnings(), use_wall_contacts);
}

std::vector<double> default_Phis() {
  std::vector<double> Phis;  // 0:1:0.01, as `drumseg theory`
  for (int i = 0; i <= 100; ++i) Phis.push_back(i / 100.0);
  return Phis;
}

}  // namespace

PYBIND11_MODULE(drumseg, m) {
  m.doc() =
      "drumseg: the vibrating-drum segregation toolkit from Python.\n\n"
      "theory.table, theory.zero_crossings: the closed forms (as `drumseg theory --json`);\n"
      "open(path): the frames of a trajectory; analyze(path): summary.json's content;\n"
      "classify(path): the pattern and its deciding numbers (as `drumseg classify --json`);\n"
      "blocking_error(series): drumseg's standard error of a correlated mean; flow_boxes: the Q_z,j grid;\n"
      "bed_structure(x, y, z, radius, species): one frame's layering, q6 crystalline fraction and I_x.";
  m.attr("__version__") = kVersion;
  m.attr("LIGHT") = static_cast<int>(sim::kLight);  // the species ids of Frame.species (sim/species.h)
  m.attr("HEAVY") = static_cast<int>(sim::kHeavy);
  python::register_error_translators();
  python::bind_frames(m);

  m.def(
      "analyze",
      [](const std::string& path, const py::kwargs& kwargs) {
        return python::to_python(analysis::to_json(analyze_path(path, kwargs, true)));
      },
      py::arg("path"),
      "analyze(path, **options) -> dict: the content of `drumseg analyze`'s summary.json (numbers as floats,\n"
      "arrays as numpy arrays, null as None / NaN).\n\n"
      "options: those of `drumseg analyze --help` besides --out, --force, --track, '-' written '_' and\n"
      "--from as from_ (from_=2.0, to=4.0, flow='eulerian-lab', blocks=20, dt=1e-5, heavy_types=[2], ...).\n"
      "Raises ValueError for bad options, OSError for a file that cannot be read.");
  m.def(
      "classify",
      [](const std::string& path, const py::kwargs& kwargs) {
        return python::to_python(analysis::classification_json(analyze_path(path, kwargs, false)));
      },
      py::arg("path"),
      "classify(path, **options) -> dict: the object `drumseg classify --json` prints for the file: pattern\n"
      "(bne, rbne, ccw-two-eye, dumpling, cw-two-eye, mixed), Qbar with its standard error and source,\n"
      "convection, column speed, the indices, the reason in words, and the window.\n"
      "options: as for analyze.");

  m.def(
      "blocking_error",
      [](const std::vector<double>& series, int min_blocks, int base_block, double spacing) {
        analysis::BlockingOptions o;
        o.min_blocks = min_blocks;
        o.base_block = base_block;
        o.spacing = spacing;
        const analysis::BlockingError e = analysis::blocking_error(series, o);
        py::dict d;
        d["mean"] = e.mean;
        d["std_error"] = e.std_error;
        d["window_too_short"] = e.window_too_short;
        d["samples"] = e.samples;
        d["block_length"] = e.block_length;
        d["block_time"] = e.block_time;
        d["blocks"] = e.blocks;
        d["effective_samples"] = e.effective_samples;
        return d;
      },
      py::arg("series"), py::arg("min_blocks") = 10, py::arg("base_block") = 1,
      py::arg("spacing") = std::numeric_limits<double>::quiet_NaN(),
      "blocking_error(series, min_blocks=10, base_block=1, spacing=nan) -> dict: the standard error of the\n"
      "mean of a correlated series by drumseg's one blocking rule (analysis/blocking.h): mean, std_error\n"
      "(inf below 2 samples), window_too_short (no plateau: no significance claim), samples, block_length,\n"
      "block_time (block_length x spacing [s]), blocks, effective_samples. Raises ValueError for\n"
      "min_blocks < 2, base_block < 1 or spacing <= 0.");
  {
    const analysis::GapLayeringOptions layering;
    const analysis::BondOrderOptions bonds;
    const io::DrumDescription drum;
    const auto v = [](double x) { return options::number_text(x); };
    static const std::string doc =
        "bed_structure(x, y, z, radius, species, drum_radius=" + v(drum.radius) + ", thickness=" +
        v(drum.thickness) + ", *, margin=" + v(layering.margin) + ", bin_width=" + v(layering.bin_width) +
        ", cutoff=" + v(bonds.cutoff) + ", solid_bond_threshold=" + v(bonds.solid_bond_threshold) +
        ", min_solid_bonds=" + std::to_string(bonds.min_solid_bonds) + ", wall_exclusion=" +
        v(bonds.wall_exclusion) +
        ") -> dict:\n"
        "one frame's order and sideways segregation (analysis/bed_structure.h), drum frame, SI (a Frame's x, y,\n"
        "z, radius, species): gap_layering_contrast (std/mean of the centres' y profile between the margins),\n"
        "layering_bins, mean_q6 and crystalline_fraction (grains away from the walls; solid-like bonds\n"
        "d6 > solid_bond_threshold, at least min_solid_bonds of them), bond_order_grains (those counted) and\n"
        "lateral_segregation_index (x_heavy - x_light) / R. Raises ValueError for bad values.";
    m.def(
        "bed_structure",
        [](const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
           const std::vector<double>& radius, const std::vector<int>& species, double drum_radius, double thickness,
           double margin, double bin_width, double cutoff, double solid_bond_threshold, int min_solid_bonds,
           double wall_exclusion) {
          const analysis::GapLayeringOptions lo{margin, bin_width};
          const analysis::BondOrderOptions bo{cutoff, solid_bond_threshold, min_solid_bonds, wall_exclusion};
          py::dict d;
          d["gap_layering_contrast"] = analysis::gap_layering_contrast(y, thickness, lo);
          d["layering_bins"] = analysis::gap_layering_bins(thickness, lo);
          const analysis::BondOrder b = analysis::bond_order(x, y, z, radius, drum_radius, thickness, bo);
          d["mean_q6"] = b.mean_q6;
          d["crystalline_fraction"] = b.crystalline_fraction;
          d["bond_order_grains"] = b.grains;
          d["lateral_segregation_index"] = analysis::lateral_segregation_index(species, x, drum_radius);
          return d;
        },
        py::arg("x"), py::arg("y"), py::arg("z"), py::arg("radius"), py::arg("species"),
        py::arg("drum_radius") = drum.radius, py::arg("thickness") = drum.thickness, py::kw_only(),
        py::arg("margin") = layering.margin, py::arg("bin_width") = layering.bin_width,
        py::arg("cutoff") = bonds.cutoff, py::arg("solid_bond_threshold") = bonds.solid_bond_threshold,
        py::arg("min_solid_bonds") = bonds.min_solid_bonds, py::arg("wall_exclusion") = bonds.wall_exclusion,
        doc.c_str());
  }
  {
    const analysis::FlowRegions boxes;
    py::dict d;
    d["count"] = boxes.count;
    d["half_width_m"] = boxes.half_width;
    d["height_m"] = boxes.height;
    d["bottom_m"] = boxes.bottom;
    m.attr("flow_boxes") = d;  // the Q_z,j grid of analysis/flow_rate.h (sim/trajectory_layout.h)
  }

  const theory::TableSpec defaults;  // the paper's drum and grains, as `drumseg theory`
  const auto n = [](double v) { return options::number_text(v); };
  static const std::string table_doc =
      "table(mu=" + n(defaults.mu) + ", gamma=" + n(defaults.gamma) + ", Phi=None, *, rho_heavy=" +
      n(defaults.rho_heavy) + ", rho_light=" + n(defaults.rho_light) + ", diameter=" +
      n(defaults.diameter) + ", g=" + n(defaults.g) +
      ") -> dict:\n"
      "`drumseg theory --json` for these values, its table as a dict of numpy arrays (columns Phi, phi_rad,\n"
      "H_f_m, Fbar_over_mg, direction, drive_to_buoyancy). Phi: filling fractions in [0, 1] (default\n"
      "0, 0.01, ..., 1). Drum radius " + n(defaults.R) + " m. Raises ValueError naming a value out of range.";
  static const std::string zero_crossings_doc =
      "zero_crossings(mu=" + n(defaults.mu) + ", gamma=" + n(defaults.gamma) +
      ") -> {'Phi': array, 'phi_rad': array}: the filling fractions and\n"
      "angles where Eq. 4's wall drive changes sign (phi = 0 excluded), as `drumseg theory --json`.";
  py::module_ theory = m.def_submodule("theory", "Closed forms of the paper: Eq. 4 (wall drive), Eq. 5 (buoyancy).");
  theory.def(
      "table",
      [](double mu, double gamma, const py::object& Phi, double rho_heavy, double rho_light, double diameter,
         double g) {
        theory::TableSpec spec;
        spec.mu = mu;
        spec.gamma = gamma;
        spec.Phis = Phi.is_none() ? default_Phis()
                                  : py::module_::import("numpy")
                                        .attr("ravel")(py::module_::import("numpy").attr("asarray")(Phi, "float64"))
                                        .cast<std::vector<double>>();
        spec.rho_heavy = rho_heavy;
        spec.rho_light = rho_light;
        spec.diameter = diameter;
        spec.g = g;
        theory::validate(spec);
        const auto j = theory::table_json(spec);
        py::dict d = python::to_python(j);
        d["table"] = python::to_columns(j["table"]);
        return d;
      },
      py::arg("mu") = defaults.mu, py::arg("gamma") = defaults.gamma, py::arg("Phi") = py::none(),
      py::kw_only(), py::arg("rho_heavy") = defaults.rho_heavy, py::arg("rho_light") = defaults.rho_light,
      py::arg("diameter") = defaults.diameter, py::arg("g") = defaults.g, table_doc.c_str());
  theory.def(
      "zero_crossings",
      [](double mu, double gamma) {
        theory::TableSpec spec;
        spec.mu = mu;
        spec.gamma = gamma;
        theory::validate(spec);
        const auto j = theory::table_json(spec);
        py::dict d;
        d["Phi"] = python::to_python(j["zero_crossings_Phi"]);
        d["phi_rad"] = python::to_python(j["zero_crossings_phi_rad"]);
        return d;
      },
      py::arg("mu") = defaults.mu, py::arg("gamma") = defaults.gamma,
      zero_crossings_doc.c_str());
  // `import drumseg.theory` and `from drumseg.theory import table` work too.
  py::module_::import("sys").attr("modules")["drumseg.theory"] = theory;
}
