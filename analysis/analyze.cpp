#include "analyze.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "json_fields.h"
#include "theory/geometry.h"
#include "theory/wall_drive.h"

namespace drumseg::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// k: the significance threshold (significance.h).
nlohmann::ordered_json flow_json(const FlowRateEstimate& e, double k) {
  nlohmann::ordered_json j;
  j["Qbar"] = json_number(e.q_bar);
  j["Qbar_plus"] = json_number(e.q_plus);
  j["Qbar_minus"] = json_number(e.q_minus);
  j["std_error"] = json_number(e.std_error);
  j["samples"] = e.samples;
  j["block_length"] = e.block_length;
  j["block_time_s"] = json_number(e.block_time);
  j["effective_samples"] = json_number(e.effective_samples);
  j["window_too_short"] = e.window_too_short;
  j["claim"] = to_string(significance_claim(e.q_bar, e.std_error, e.window_too_short, k));
  j["column_grains"] = json_number(e.column_grains);
  j["Qbar_j"] = json_numbers(e.mean);
  return j;
}

nlohmann::ordered_json difference_json(const FlowDifference& d) {
  return {{"Qbar", json_number(d.value)}, {"std_error", json_number(d.std_error)}};
}

}  // namespace

nlohmann::ordered_json flow_estimates_json(const AnalysisResult& r) {
  nlohmann::ordered_json out;
  for (const FlowEstimator e : kFlowEstimators) {
    nlohmann::ordered_json j = flow_json(r.flow(e), r.thresholds.significance);
    j["source"] = r.flow_source(e);
    const std::optional<InSituFlowRate>& in_situ = e == FlowEstimator::eulerian_lab ? r.in_situ_lab : r.in_situ_drum;
    if (e != FlowEstimator::transport && in_situ) {
      j["first_time"] = in_situ->first_time;
      j["last_time"] = in_situ->last_time;
      j["blocks"] = in_situ->blocks;
      const FlowRateEstimate& frames = e == FlowEstimator::eulerian_lab ? r.frames_lab : r.frames_drum;
      j["from_frames"] = {{"Qbar", json_number(frames.q_bar)}, {"std_error", json_number(frames.std_error)}};
    }
    if (e != FlowEstimator::transport) j["minus_transport"] = difference_json(r.minus_transport(e));
    if (e == FlowEstimator::period_mean_eulerian) {
      j["frames_per_cycle"] = r.period_mean.frames_per_cycle;
      if (!r.period_mean.unavailable.empty()) j["unavailable"] = r.period_mean.unavailable;
      j["frames_minus_paired"] = {{to_string(FlowEstimator::eulerian_lab), difference_json(r.period_mean.lab_minus)},
                                  {to_string(FlowEstimator::eulerian_drum), difference_json(r.period_mean.drum_minus)}};
    }
    out[to_string(e)] = std::move(j);
  }
  out["legacy_in_situ_ignored"] = r.legacy_in_situ;
  return out;
}

const FlowRateEstimate& AnalysisResult::flow(FlowEstimator e) const {
  switch (e) {
    case FlowEstimator::transport: return transport;
    case FlowEstimator::eulerian_lab: return in_situ_lab ? in_situ_lab->estimate : frames_lab;
    case FlowEstimator::eulerian_drum: return in_situ_drum ? in_situ_drum->estimate : frames_drum;
    case FlowEstimator::period_mean_eulerian: return period_mean.estimate;
  }
  return transport;
}

const char* AnalysisResult::flow_source(FlowEstimator e) const {
  if (e == FlowEstimator::eulerian_lab && in_situ_lab) return "in-situ";
  if (e == FlowEstimator::eulerian_drum && in_situ_drum) return "in-situ";
  return "frames";
}

AnalysisResult analyze(FrameSource& src, WallContactSource* walls, const RunMetadata& run, const AnalysisOptions& o,
                       const ClassifierThresholds& thresholds, const FrameObserver& observer) {
  validate(thresholds);
  if (o.blocks < 2) throw std::invalid_argument("blocks = " + std::to_string(o.blocks) + " must be >= 2");
  const GrainTable& grains = src.grains();
  const DrumDescription& drum = src.drum();
  AnalysisResult r;
  r.path = src.path();
  r.format = run.format;
  r.grains = static_cast<long>(grains.size());
  r.heavy = static_cast<long>(grains.count(kHeavy));
  r.light = static_cast<long>(grains.count(kLight));
  if (r.heavy == 0 || r.light == 0)  // every index would be 0 and the label "mixed"
    throw std::invalid_argument(r.path + ": the bed has " + std::to_string(r.heavy) + " heavy and " +
                                std::to_string(r.light) +
                                " light grains; a segregation pattern needs both species (for a dump: "
                                "heavy-types/light-types)");
  r.thresholds = thresholds;
  r.gamma = drum.gamma;

  FlowRegions regions = o.regions;
  if (regions.y_min == FlowRegions{}.y_min && regions.y_max == FlowRegions{}.y_max) regions.y_max = drum.thickness;
  validate(regions);
  SegregationGeometry seg = o.segregation;
  seg.drum_radius = drum.radius;

  r.t_from = o.t_from;
  r.t_to = o.t_to;
  if (std::isnan(r.t_from) || std::isnan(r.t_to)) {
    const TimeRange range = src.time_range();
    r.t_first = range.first;
    r.t_last = range.last;
    if (std::isnan(r.t_from)) {
      r.t_from = 0.5 * (range.first + range.last);
      r.window_source = WindowSource::second_half;
    }
    if (std::isnan(r.t_to)) r.t_to = range.last;
  }
  if (r.t_to < r.t_from)
    throw std::invalid_argument("the window [" + std::to_string(r.t_from) + ", " + std::to_string(r.t_to) +
                                "] s is empty (to before from)");

  r.mu = o.wall_friction;
  if (std::isnan(r.mu)) r.mu = std::isnan(run.wall_friction) ? 0.28 : run.wall_friction;
  r.nominal_Phi = nominal_filling_fraction(grains.radius, drum.radius, drum.thickness, o.packing);
  r.nominal_Phi_source = "grain volume";
  if (!std::isnan(run.nominal_Phi)) {
    r.nominal_Phi = run.nominal_Phi;
    r.nominal_Phi_source = run.nominal_Phi_source;
  }
  if (run.flow_lab) r.in_situ_lab = in_situ_flow_rate(*run.flow_lab, r.t_from, o.blocks);
  if (run.flow_drum) r.in_situ_drum = in_situ_flow_rate(*run.flow_drum, r.t_from, o.blocks);
  r.legacy_in_situ = run.legacy_in_situ;

  FlowRateAverage lab_avg(regions.count), drum_avg(regions.count);
  StroboscopicFlowRate strobe(regions, drum.frequency, o.strobe);
  PeriodMeanFlowRate period_mean(regions, drum.frequency);
  Frame fr;
  std::vector<double> q, q_drum;
  double sum_c[4] = {0, 0, 0, 0};
  double sum_ix[4] = {0, 0, 0, 0};
  double sum_fill[3] = {0, 0, 0};
  long fill_frames = 0;
  double window_first = 0, window_last = 0;
  bool first = true;
  while (src.next(fr)) {
    if (fr.size() != grains.size())
      throw std::runtime_error(r.path + ": frame " + std::to_string(r.frames) + " has " + std::to_string(fr.size()) +
                               " grains, expected " + std::to_string(grains.size()));
    if (first) r.t_first = fr.time;
    first = false;
    r.t_last = fr.time;
    ++r.frames;
    const MassCentres c = mass_centres(grains.species, fr.x, fr.z);
    const long inside = local_flow_rates(regions, FlowEstimator::eulerian_lab, fr, q);
    const bool in_window = fr.time >= r.t_from && fr.time <= r.t_to;
    SegregationIndices ix;
    MeasuredFilling fill{kNaN, kNaN, kNaN, 0};
    if (in_window || observer) {
      ix = segregation_indices(grains.species, fr.x, fr.z, grains.radius, seg);
      fill = measured_filling(fr.x, fr.z, grains.radius, drum.radius, o.wall_band);
    }
    if (in_window) {
      if (r.window_frames == 0) window_first = fr.time;
      window_last = fr.time;
      ++r.window_frames;
      lab_avg.add(q, inside, fr.time);
      const long inside_drum = local_flow_rates(regions, FlowEstimator::eulerian_drum, fr, q_drum);
      drum_avg.add(q_drum, inside_drum, fr.time);
      strobe.add(fr);
      period_mean.add(fr, std::accumulate(q.begin(), q.end(), 0.0), std::accumulate(q_drum.begin(), q_drum.end(), 0.0));
      const double cs[4] = {c.z_heavy, c.z_light, c.x_heavy, c.x_light};
      for (int k = 0; k < 4; ++k) sum_c[k] += cs[k];
      const double is[4] = {ix.vertical, ix.radial, ix.eyes, ix.eye_symmetry};
      for (int k = 0; k < 4; ++k) sum_ix[k] += is[k];
      if (std::isfinite(fill.height)) {
        sum_fill[0] += fill.height;
        sum_fill[1] += static_cast<double>(fill.wall_grains);
        ++fill_frames;
      }
    }
    if (observer) observer(FrameMeasures{fr, c, q, ix, fill, in_window});
  }
  if (r.frames == 0) throw std::runtime_error(r.path + ": no frames");
  if (r.window_frames == 0)
    throw std::invalid_argument(r.path + ": no frame in the window [" + std::to_string(r.t_from) + ", " +
                                std::to_string(r.t_to) + "] s (file spans " + std::to_string(r.t_first) + " to " +
                                std::to_string(r.t_last) + " s)");
  const double w = static_cast<double>(r.window_frames);
  r.centres = MassCentres{sum_c[0] / w, sum_c[1] / w, sum_c[2] / w, sum_c[3] / w, r.heavy, r.light};
  r.indices = SegregationIndices{sum_ix[0] / w, sum_ix[1] / w, sum_ix[2] / w, sum_ix[3] / w};
  r.filling = MeasuredFilling{kNaN, kNaN, kNaN, 0};
  if (fill_frames > 0) {
    r.filling.height = sum_fill[0] / static_cast<double>(fill_frames);
    r.filling.wall_grains = std::lround(sum_fill[1] / static_cast<double>(fill_frames));
    r.filling.phi = theory::filling_angle_from_height(std::clamp(r.filling.height, 0.0, 2 * drum.radius), drum.radius);
    r.filling.Phi = theory::filling_fraction(r.filling.phi);
  }
  r.eq4_drive_over_mg = eq4_at_filling(r.filling.phi, r.mu, drum.gamma);
  // Frames at a few fixed phases carry the bounce as an oscillation faster
  // than any block: the error scan starts from means over whole periods
  // (blocking.h), the fewest frames that span one (1 when none up to 64 do).
  int cycle = 0;
  if (r.window_frames > 1 && window_last > window_first)
    cycle = frames_per_cycle((window_last - window_first) / static_cast<double>(r.window_frames - 1), drum.frequency);
  r.frames_lab = lab_avg.result(o.blocks, std::max(cycle, 1));
  r.frames_drum = drum_avg.result(o.blocks, std::max(cycle, 1));
  r.transport = strobe.result(o.blocks);
  r.period_mean = period_mean.result(o.blocks);
  if (o.flow == FlowEstimator::period_mean_eulerian && r.period_mean.frames_unfit)
    throw std::invalid_argument(r.path + ": " + r.period_mean.unavailable);
  if (r.in_situ_lab) r.in_situ_lab->estimate.column_grains = r.frames_lab.column_grains;
  if (r.in_situ_drum) r.in_situ_drum->estimate.column_grains = r.frames_drum.column_grains;
  r.flow_used = o.flow;
  const FlowRateEstimate* used = &r.used_flow();

  std::optional<WallDriveSeries> record_series;
  if (walls) {
    WallForceMap map = make_wall_force_map(o.theta_bins, o.phase_bins, drum.frequency);
    WallDriveRecord record(o.phase_bins, run.drive_block_time, drum.g);
    WallContactBlock block;
    while (walls->next(block)) {
      accumulate_wall_contacts(map, block, r.t_from, r.t_to, grains.mass, drum.g);
      record.add(block, r.t_from, r.t_to, grains.mass);
    }
    WallDriveSeries rows = record.finish(grains.mass);
    if (!rows.blocks.empty()) record_series = std::move(rows);
    if (map.rows > 0) {
      r.wall_map = std::move(map);
      r.wall_map_source = "wall contacts";
    }
  }
  if (!r.wall_map && run.wall_map) {
    double mean_mass = 0;
    for (const double m : grains.mass) mean_mass += m;
    mean_mass /= static_cast<double>(std::max<size_t>(1, grains.size()));
    r.wall_map = wall_force_map_of(*run.wall_map, drum.frequency, mean_mass, drum.g);
    r.wall_map_source = "in-situ";
  }
  if (r.wall_map) r.drive = wall_drive(*r.wall_map);
  const double gamma = std::max(drum.gamma, 1e-12);
  if (run.drive) {
    r.drive_in_situ = measure_wall_drive(*run.drive, r.filling.phi, r.mu, gamma, r.t_from, r.t_to);
    if (r.drive_in_situ->blocks == 0) r.drive_in_situ.reset();
  }
  if (record_series) r.drive_record = measure_wall_drive(*record_series, r.filling.phi, r.mu, gamma);
  if (r.drive_in_situ && (r.drive_in_situ->blocks >= 2 || !r.drive_record)) {
    r.drive_used = DriveSource::in_situ;
  } else if (r.drive_record) {
    r.drive_used = DriveSource::wall_contacts;
  }

  FlowEvidence evidence;
  evidence.q_bar = used->q_bar;
  evidence.std_error = used->std_error;
  evidence.window_too_short = used->window_too_short;
  evidence.column_grains = used->column_grains;
  evidence.box_height = regions.height;
  evidence.source = to_string(r.flow_used);
  if (used->samples == 0 && r.flow_used == FlowEstimator::transport)
    evidence.source += ": no two frames at one phase in the window";
  if (used->samples == 0 && r.flow_used == FlowEstimator::period_mean_eulerian) evidence.source = r.period_mean.unavailable;
  r.classification = classify(r.indices, evidence, thresholds);
  return r;
}

AnalysisResult analyze_file(const std::string& path, const DumpOptions& dump, const AnalysisOptions& options,
                            const ClassifierThresholds& thresholds, const FrameObserver& observer, WarningSink warn,
                            bool use_wall_contacts) {
  AnalysisOptions o = options;
  SteadyState steady;
  double window = 0;
  if (std::isnan(o.t_from) && o.steady_window) {
    auto first_pass = open_frames(path, dump, [](const std::string&) {});  // warnings come from the main pass
    const GrainTable& grains = first_pass->grains();
    std::vector<double> t, zh, zl;
    Frame fr;
    while (first_pass->next(fr)) {
      const MassCentres c = mass_centres(grains.species, fr.x, fr.z);
      t.push_back(fr.time);
      zh.push_back(c.z_heavy);
      zl.push_back(c.z_light);
    }
    std::vector<std::vector<double>> series;
    for (auto* s : {&zh, &zl})
      if (!s->empty() && std::all_of(s->begin(), s->end(), [](double v) { return std::isfinite(v); }))
        series.push_back(std::move(*s));
    // Windows shorter than half the configured one would judge slow
    // rolls and bounces as drift: such short files keep the second half.
    window = t.size() > 1 ? std::min(o.steady.window, (t.back() - t.front()) / 3.0) : 0.0;
    if (window < 0.5 * o.steady.window) window = 0.0;
    if (window > 0 && !series.empty()) {
      SteadyStateOptions so = o.steady;
      so.window = window;
      double d = 0;
      for (const double r : grains.radius) d += 2 * r;
      so.floor += o.steady_floor_diameters * d / static_cast<double>(std::max<size_t>(1, grains.radius.size()));
      steady = detect_steady_state(t, series, so);
      if (steady.found) o.t_from = steady.time;
    }
  }
  auto frames = open_frames(path, dump, warn);
  auto walls = use_wall_contacts ? open_wall_contacts(path) : nullptr;
  AnalysisResult r = analyze(*frames, walls.get(), read_run_metadata(path), o, thresholds, observer);
  r.steady = steady;
  r.steady_window = window;
  if (steady.found) r.window_source = WindowSource::steady_state;
  return r;
}

const WallDriveMeasure* used_wall_drive(const AnalysisResult& r) {
  if (r.drive_used == DriveSource::in_situ && r.drive_in_situ) return &*r.drive_in_situ;
  if (r.drive_used == DriveSource::wall_contacts && r.drive_record) return &*r.drive_record;
  return nullptr;
}

namespace {
// k: the significance threshold (significance.h).
nlohmann::ordered_json wall_drive_json(const WallDriveMeasure& m, double k) {
  nlohmann::ordered_json j;
  j["source"] = m.source;
  j["blocks"] = m.blocks;
  j["first_time"] = m.t_first;
  j["last_time"] = m.t_last;
  j["contacts"] = m.contacts;
  j["sampled_steps"] = m.steps;
  j["mean_contacts"] = json_number(m.mean_contacts);
  j["phase_bins"] = m.phase_bins;
  j["phase_bins_sampled"] = m.phase_bins_sampled;
  j["friction_over_mg"] = json_number(m.friction);
  j["friction_std_error"] = json_number(m.friction_error);
  j["gravity_over_mg"] = json_number(m.gravity);
  j["gravity_std_error"] = json_number(m.gravity_error);
  j["total_over_mg"] = json_number(m.total);
  j["total_std_error"] = json_number(m.total_error);
  j["total_block_time_s"] = json_number(m.total_block_time);
  j["total_effective_blocks"] = json_number(m.total_effective_blocks);
  j["window_too_short"] = m.window_too_short;
  j["friction_rise_over_mg"] = json_number(m.friction_rise);
  j["friction_descent_over_mg"] = json_number(m.friction_descent);
  j["gravity_rise_over_mg"] = json_number(m.gravity_rise);
  j["gravity_descent_over_mg"] = json_number(m.gravity_descent);
  j["verdict"] = to_string(wall_drive_verdict(m, k));
  return j;
}
}  // namespace

nlohmann::ordered_json to_json(const AnalysisResult& r) {
  using Json = nlohmann::ordered_json;
  const FlowRateEstimate& used = r.used_flow();
  Json j;
  j["file"] = r.path;
  j["format"] = to_string(r.format);
  j["pattern"] = r.classification.label;
  j["reason"] = r.classification.reason;
  j["Qbar"] = json_number(used.q_bar);
  j["Qbar_std_error"] = json_number(used.std_error);
  j["Qbar_estimator"] = to_string(r.flow_used);
  j["Qbar_source"] = r.flow_source(r.flow_used);
  j["convection"] = r.classification.convection;
  j["column_speed_m_s"] = json_number(r.classification.column_speed);
  j["Qbar_significance"] = json_number(r.classification.significance);
  j["Qbar_claim"] = to_string(r.classification.claim);
  j["Qbar_block_time_s"] = json_number(used.block_time);
  j["Qbar_effective_samples"] = json_number(used.effective_samples);
  j["Qbar_window_too_short"] = used.window_too_short;
  j["indices"] = r.indices;
  j["grains"] = {{"total", r.grains}, {"heavy", r.heavy}, {"light", r.light}};
  j["frames"] = {{"read", r.frames}, {"in_window", r.window_frames}};
  j["time_s"] = r.time();
  j["steady_state"] = {{"found", r.steady.found},
                       {"time", r.steady.found ? json_number(r.steady.time) : nullptr},
                       {"detector_window_s", json_number(r.steady_window)},
                       {"worst_drift", r.steady.found ? json_number(r.steady.drift) : nullptr}};
  j["mass_centres_m"] = r.centres;
  j["filling"] = r.filling_summary();
  j["flow"] = flow_estimates_json(r);
  Json t;
  t["vertical"] = r.thresholds.vertical;
  t["radial"] = r.thresholds.radial;
  t["eyes"] = r.thresholds.eyes;
  t["significance"] = r.thresholds.significance;
  t["min_column_speed_m_s"] = r.thresholds.min_column_speed;
  t["min_qbar"] = r.thresholds.min_qbar;
  j["thresholds"] = std::move(t);
  Json theory;
  theory["mu"] = r.mu;
  theory["Gamma"] = r.gamma;
  theory["eq4_drive_over_mg_at_measured_phi"] = json_number(r.eq4_drive_over_mg);
  if (const WallDriveMeasure* m = used_wall_drive(r)) {
    theory["eq4_friction_over_mg"] = json_number(m->eq4.friction());
    theory["eq4_lift_over_mg"] = json_number(m->eq4.lift);
    theory["eq4_push_over_mg"] = json_number(m->eq4.push);
    theory["eq4_gravity_over_mg"] = json_number(m->eq4.gravity);
    theory["per_grain"] = wall_drive_json(*m, r.thresholds.significance);
  }
  // The other source, when the file has both, as a check.
  if (r.drive_in_situ && r.drive_used != DriveSource::in_situ) theory["per_grain_in_situ"] = wall_drive_json(*r.drive_in_situ, r.thresholds.significance);
  if (r.drive_record && r.drive_used != DriveSource::wall_contacts)
    theory["per_grain_wall_contacts"] = wall_drive_json(*r.drive_record, r.thresholds.significance);
  // The older measure: the summed friction on all right-half wall grains, which statics alone makes > 0.
  if (r.drive) theory["summed_friction_right_half_over_mg"] = json_number(r.drive->right_half_total_over_mg);
  j["wall_drive"] = std::move(theory);
  if (r.wall_map) {
    j["wall_map"] = {{"source", r.wall_map_source},
                     {"rows", r.wall_map->rows},
                     {"samples", r.wall_map->samples},
                     {"periods", r.wall_map->periods()},
                     {"theta_bins", r.wall_map->theta_bins},
                     {"phase_bins", r.wall_map->phase_bins}};
  }
  return j;
}

nlohmann::ordered_json classification_json(const AnalysisResult& r) {
  const nlohmann::ordered_json full = to_json(r);
  nlohmann::ordered_json j;
  for (const char* key : {"file", "pattern", "Qbar", "Qbar_std_error", "Qbar_estimator", "Qbar_source",
                          "Qbar_claim", "Qbar_block_time_s", "Qbar_effective_samples", "convection",
                          "column_speed_m_s", "indices", "reason", "flow", "wall_drive"})
    j[key] = full.at(key);
  j["window_s"] = {r.t_from, r.t_to};
  return j;
}

}  // namespace drumseg::analysis
