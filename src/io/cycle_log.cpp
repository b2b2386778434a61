#include "slender/io/cycle_log.hpp"

#include <cerrno>
#include <algorithm>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "detail/svg_plot.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::io {

namespace {

using units::m_to_mm;

/// The columns of the cycle log, in order.
std::vector<std::string> cycle_log_header(const model::RobotModel& model, int markers) {
  std::vector<std::string> h = {"cycle", "time_s", "feed_m", "slow", "status", "markers_valid", "movable"};
  for (int k = 0; k < model.dof(); ++k) h.push_back(fmt::format("x{}_rad", k + 1));
  const auto per_cable = [&](const char* prefix, const char* unit) {
    for (const model::Cable& c : model.cables()) h.push_back(fmt::format("{}_{}_{}", prefix, c.name, unit));
  };
  per_cable("uref", "m");
  per_cable("tref", "n");
  per_cable("enc", "m");
  per_cable("cell", "n");
  for (int i = 0; i < markers; ++i)
    for (const char* axis : {"x", "y", "z"}) h.push_back(fmt::format("marker{}_{}_m", i + 1, axis));
  per_cable("mode", "pt");
  per_cable("v", "m_s");
  h.push_back("marker_error_m");
  // The reference's own marker targets (a plan's loaded arm), when it gives them (targets_given 1).
  h.push_back("targets_given");
  for (int i = 0; i < markers; ++i)
    for (const char* axis : {"x", "y", "z"}) h.push_back(fmt::format("target{}_{}_m", i + 1, axis));
  return h;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ',';
    s += v[i];
  }
  return s;
}

}  // namespace

CycleLogWriter::CycleLogWriter(const model::RobotModel& model, int markers, const std::filesystem::path& csv, int every)
    : model_(model), out_(csv), path_(csv), markers_(markers), every_(every) {
  if (every < 1) throw InvalidArgument(fmt::format("cycle log: a row every {} cycles", every));
  if (!out_) throw Error(fmt::format("cannot write {}", csv.string()));
  out_ << join(cycle_log_header(model, markers)) << '\n';
}

void CycleLogWriter::write(const sim::CycleRecord& r) {
  const control::ControlInput& in = r.input;
  const control::ControlOutput& out = r.output;
  if (r.slow)
    slow_steps_.push_back({{"cycle", out.cycle},
                           {"starts_at", r.slow->starts_at},
                           {"corrected", r.slow->corrected},
                           {"saturated", r.slow->saturated},
                           {"tension_guarded", r.slow->tension_guarded},
                           {"statics_failed", r.slow->statics_failed},
                           {"backed_off", r.slow->backed_off},
                           {"error_m", r.slow->error},
                           {"error_marker", r.slow->error_marker + 1}});
  if (out.cycle % every_ != 0) return;
  // fmt's "{}" is the shortest text that reads back to the same double.
  std::string& s = line_;
  s.clear();
  fmt::format_to(std::back_inserter(s), "{},{},{},{},{},{},", out.cycle, in.time, in.reference.feed, r.slow ? 1 : 0,
                 static_cast<int>(r.status), in.markers.valid ? 1 : 0);
  for (const bool m : in.reference.movable) s += m ? '1' : '0';
  const auto put = [&s](const VectorX& v) {
    for (int k = 0; k < v.size(); ++k) fmt::format_to(std::back_inserter(s), ",{}", v[k]);
  };
  put(in.reference.numbers);
  put(in.reference.displacements);
  put(in.reference.tensions);
  put(in.encoders);
  put(in.load_cells);
  for (int i = 0; i < markers_; ++i) {
    const Vector3 p = in.markers.valid ? in.markers.p_BM[i] : Vector3::Zero();
    fmt::format_to(std::back_inserter(s), ",{},{},{}", p.x(), p.y(), p.z());
  }
  for (const control::MotorCommand& c : out.commands) s += c.mode == control::CommandMode::Tension ? ",T" : ",P";
  for (const control::MotorCommand& c : out.commands) fmt::format_to(std::back_inserter(s), ",{}", c.velocity);
  fmt::format_to(std::back_inserter(s), ",{},{}", out.marker_error, in.reference.has_targets ? 1 : 0);
  for (int i = 0; i < markers_; ++i) {
    const Vector3 p = in.reference.has_targets ? in.reference.targets[i] : Vector3::Zero();
    fmt::format_to(std::back_inserter(s), ",{},{},{}", p.x(), p.y(), p.z());
  }
  s += '\n';
  out_ << s;
  if (!out_) throw Error(fmt::format("cannot write {}", path_.string()));
}

nlohmann::json cycle_options_to_json(const control::CycleControllerOptions& o) {
  nlohmann::json markers = nlohmann::json::array();
  for (const control::Marker& m : o.shape.markers) markers.push_back({{"disk", m.disk}, {"ahead_m", m.ahead}});
  return {{"period_s", o.period},
          {"slow_every", o.slow_every},
          {"slow_latency_cycles", o.slow_latency_cycles},
          {"ramp_cycles", o.ramp_cycles},
          {"position_gain_per_s", o.position_gain},
          {"tension_time_constant_s", o.tension_time_constant},
          {"max_speed_m_s", o.max_speed},
          {"spare_margin", o.spare_margin},
          {"load_cell_floor", o.load_cell_floor},
          {"backoff_growth", o.backoff_growth},
          {"position_deadband_m", o.position_deadband},
          {"tension_deadband_n", o.tension_deadband},
          {"gain", o.shape.gain},
          {"damping_m", o.shape.damping},
          {"posture_gain", o.shape.posture_gain},
          {"tolerance_m", o.shape.tolerance},
          {"max_step_rad", o.shape.max_step},
          {"tension_floor", o.shape.tension_floor},
          {"sections", o.shape.sections},
          {"markers", markers},
          {"correction", control::to_string(o.correction_map)},
          {"payload_kg", o.payload_mass},
          {"statics_residual_tolerance_nm", o.statics.residual_tolerance},
          {"statics_constraint_tolerance_rad", o.statics.constraint_tolerance}};
}

control::CycleControllerOptions cycle_options_from_json(const nlohmann::json& j, const std::string& file) {
  control::CycleControllerOptions o;
  auto get = [&](const char* key, auto& value) {
    if (!j.contains(key)) throw ParseError(file, 0, key, "the controller's options lack it");
    try {
      j.at(key).get_to(value);
    } catch (const nlohmann::json::exception& e) {
      throw ParseError(file, 0, key, e.what());
    }
  };
  get("period_s", o.period);
  get("slow_every", o.slow_every);
  get("slow_latency_cycles", o.slow_latency_cycles);
  get("ramp_cycles", o.ramp_cycles);
  get("position_gain_per_s", o.position_gain);
  get("tension_time_constant_s", o.tension_time_constant);
  get("max_speed_m_s", o.max_speed);
  get("spare_margin", o.spare_margin);
  get("load_cell_floor", o.load_cell_floor);
  get("backoff_growth", o.backoff_growth);
  get("position_deadband_m", o.position_deadband);
  get("tension_deadband_n", o.tension_deadband);
  get("gain", o.shape.gain);
  get("damping_m", o.shape.damping);
  get("posture_gain", o.shape.posture_gain);
  get("tolerance_m", o.shape.tolerance);
  get("max_step_rad", o.shape.max_step);
  get("tension_floor", o.shape.tension_floor);
  get("sections", o.shape.sections);
  std::string correction;
  get("correction", correction);
  if (correction != "statics" && correction != "kinematic")
    throw ParseError(file, 0, "correction", fmt::format("'{}' is neither statics nor kinematic", correction));
  o.correction_map = correction == "statics" ? control::CorrectionMap::Statics : control::CorrectionMap::Kinematic;
  get("payload_kg", o.payload_mass);
  get("statics_residual_tolerance_nm", o.statics.residual_tolerance);
  get("statics_constraint_tolerance_rad", o.statics.constraint_tolerance);
  nlohmann::json markers;
  get("markers", markers);
  try {
    for (const auto& m : markers) o.shape.markers.push_back({m.at("disk").get<int>(), m.at("ahead_m").get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(file, 0, "markers", e.what());
  }
  return o;
}

CycleLog read_cycle_log(const model::RobotModel& model, int markers, const std::filesystem::path& csv) {
  const std::string file = csv.string();
  std::ifstream in(csv);
  if (!in) throw ParseError(file, 0, "", "cannot read the cycle log");
  const std::vector<std::string> header = cycle_log_header(model, markers);
  std::string line;
  if (!std::getline(in, line) || line != join(header))
    throw ParseError(file, 1, "", "not a cycle log of this robot and its markers (the header differs)");
  const int n = model.cable_count(), dof = model.dof(), sections = model.section_count();
  CycleLog log;
  int line_number = 1;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    cells.clear();
    size_t start = 0;
    for (;;) {
      const size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (cells.size() != header.size())
      throw ParseError(file, line_number, "", fmt::format("{} cells for {} columns", cells.size(), header.size()));
    size_t col = 0;
    const auto number = [&]() {
      const std::string& c = cells[col];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || errno == ERANGE || !std::isfinite(v))
        throw ParseError(file, line_number, header[col], fmt::format("'{}' is not a finite number", c));
      ++col;
      return v;
    };
    control::ControlInput input;
    const double cycle = number();
    input.time = number();
    input.reference.feed = number();
    const double slow = number();
    (void)number();  // the status the run saw (the replay makes its own)
    input.markers.valid = number() != 0.0;
    const std::string& movable = cells[col];
    if (static_cast<int>(movable.size()) != sections || movable.find_first_not_of("01") != std::string::npos)
      throw ParseError(file, line_number, header[col], fmt::format("'{}' is not {} flags 0/1", movable, sections));
    for (const char c : movable) input.reference.movable.push_back(c == '1');
    ++col;
    const auto vector = [&](int size) {
      VectorX v(size);
      for (int k = 0; k < size; ++k) v[k] = number();
      return v;
    };
    input.reference.numbers = vector(dof);
    input.reference.displacements = vector(n);
    input.reference.tensions = vector(n);
    input.encoders = vector(n);
    input.load_cells = vector(n);
    input.markers.p_BM.resize(markers);
    for (int i = 0; i < markers; ++i) {
      const double x = number(), y = number(), z = number();
      input.markers.p_BM[i] = Vector3(x, y, z);
    }
    std::vector<control::MotorCommand> commands(n);
    for (int k = 0; k < n; ++k, ++col) {
      if (cells[col] != "P" && cells[col] != "T")
        throw ParseError(file, line_number, header[col], fmt::format("'{}' is not a mode (P or T)", cells[col]));
      commands[k].mode = cells[col] == "T" ? control::CommandMode::Tension : control::CommandMode::Position;
    }
    for (int k = 0; k < n; ++k) commands[k].velocity = number();
    (void)number();  // the marker error the run saw
    input.reference.has_targets = number() != 0.0;
    input.reference.targets.resize(markers);
    for (int i = 0; i < markers; ++i) {
      const double x = number(), y = number(), z = number();
      input.reference.targets[i] = Vector3(x, y, z);
    }
    log.cycle.push_back(static_cast<std::int64_t>(cycle));
    log.slow.push_back(slow != 0.0);
    log.inputs.push_back(std::move(input));
    log.commands.push_back(std::move(commands));
  }
  if (log.inputs.empty()) throw ParseError(file, line_number, "", "the cycle log has no rows");
  return log;
}

namespace {

nlohmann::json stretch_json(const sim::StretchFigures& f) {
  return {{"name", f.name},
          {"first_cycle", f.first_cycle},
          {"last_cycle", f.last_cycle},
          {"judged_solves", f.judged_solves},
          {"worst_tool_error_m", f.worst_tool_error},
          {"worst_cycle", f.worst_cycle},
          {"worst_feed_m", f.worst_feed},
          {"peak_tension_n", f.peak_tension}};
}

}  // namespace

nlohmann::json lockstep_to_json(const model::RobotModel& model, const std::string& command,
                                const control::CycleControllerOptions& options, const sim::LockstepResult& r,
                                double tool_limit) {
  (void)model;
  nlohmann::json j;
  j["schema"] = "slender.control-cycle/1";
  j["command"] = command;
  j["status"] = sim::to_string(r.status);
  j["message"] = r.message;
  j["meets"] = r.meets(tool_limit);
  j["tool_limit_m"] = tool_limit;
  j["cycles"] = r.cycles;
  j["simulated_time_s"] = r.time;
  j["controller"] = cycle_options_to_json(options);
  j["worst_tool_error_m"] = r.worst_tool_error;
  j["worst_tool_cycle"] = r.worst_tool_cycle;
  j["final_tool_error_m"] = r.final_tool_error;
  j["peak_tension_n"] = r.peak_tension;
  j["peak_tension_cable"] = r.peak_tension_cable;
  j["over_rated_solves"] = r.over_rated_solves;
  j["first_over_rated"] = r.first_over_rated;
  j["slack_solves"] = r.slack_solves;
  j["first_slack"] = r.first_slack;
  j["solves"] = r.solves;
  j["failed_solves"] = r.failed_solves;
  nlohmann::json stretches = nlohmann::json::array();
  for (const sim::StretchFigures& f : r.stretches) stretches.push_back(stretch_json(f));
  j["stretches"] = stretches;
  const control::ControlDiagnostics& d = r.diagnostics;
  j["diagnostics"] = {{"cycles", d.cycles},
                      {"speed_limited_cycles", d.speed_limited_cycles},
                      {"over_rated_cycles", d.over_rated_cycles},
                      {"below_floor_cycles", d.below_floor_cycles},
                      {"invalid_inputs", d.invalid_inputs},
                      {"slow_steps", d.slow_steps},
                      {"slow_steps_corrected", d.slow_steps_corrected},
                      {"stale_markers", d.stale_markers},
                      {"statics_failures", d.statics_failures},
                      {"backoffs", d.backoffs}};
  // Only a supervised run says what the supervisor saw (an unsupervised run's report is unchanged).
  if (r.supervised) {
    const control::Trip& t = r.trip;
    const control::SafetyDiagnostics& s = r.safety;
    j["safety"] = {{"tripped", t.kind != control::TripKind::None},
                   {"trip_kind", control::to_string(t.kind)},
                   {"trip_cycle", t.cycle},
                   {"trip_time_s", t.time},
                   {"trip_cable", t.unit >= 0 ? model.cables()[t.unit].name : std::string()},
                   {"trip_message", r.trip_message},
                   {"hold_cycles", s.hold_cycles},
                   {"hold_within_limits", s.hold_within_limits},
                   {"hold_worst_cable", s.worst_unit >= 0 ? model.cables()[s.worst_unit].name : std::string()},
                   {"hold_worst_excess_n", s.worst_excess},
                   {"hold_message", r.hold_message},
                   {"slewed_cycles", s.slewed_cycles},
                   {"floor_cut_cycles", s.floor_cut_cycles}};
  }
  return j;
}

std::string lockstep_to_text(const std::string& command, const control::CycleControllerOptions& options,
                             const sim::LockstepResult& r, double tool_limit) {
  std::string s = fmt::format("Per-cycle control, {}: {}{}\n", command, sim::to_string(r.status),
                              r.message.empty() ? "" : " — " + r.message);
  s += fmt::format("  {} cycles of {:.0f} µs ({:.2f} s simulated), a slow-loop update every {} cycles ({} made, {} "
                   "corrected); the arm solved {} times ({} without equilibrium)\n",
                   r.cycles, options.period * 1e6, r.time, options.slow_every, r.diagnostics.slow_steps,
                   r.diagnostics.slow_steps_corrected, r.solves, r.failed_solves);
  if (command == "hold")  // judged at its end
    s += fmt::format("  tool against the shape: {:.3f} mm at the start (the open loop), {:.3f} mm at the end; tolerance "
                     "{:.2f} mm: {}\n",
                     r.samples.empty() ? 0.0 : m_to_mm(r.samples.front().tool_error), m_to_mm(r.final_tool_error),
                     m_to_mm(tool_limit), r.is_complete() && r.final_tool_error <= tool_limit ? "met" : "not met");
  else
    s += fmt::format("  tool against the plan once past the port: worst {:.3f} mm (cycle {}), at the end {:.3f} mm; limit "
                     "{:.1f} mm: {}\n",
                     m_to_mm(r.worst_tool_error), r.worst_tool_cycle, m_to_mm(r.final_tool_error), m_to_mm(tool_limit),
                     r.meets(tool_limit) ? "met" : "not met");
  s += "  stretch       cycles            worst tool error   at feed    peak tension\n";
  for (const sim::StretchFigures& f : r.stretches)
    s += fmt::format("  {:<12}  {:>7} – {:<7}  {:>9.3f} mm     {:>7.1f} mm  {:>7.1f} N\n", f.name, f.first_cycle,
                     f.last_cycle, m_to_mm(f.worst_tool_error), m_to_mm(f.worst_feed), f.peak_tension);
  s += fmt::format("  peak tension {:.1f} N ({}); over rated load at {} solves{}; slack taut cables at {} solves{}\n",
                   r.peak_tension, r.peak_tension_cable, r.over_rated_solves,
                   r.first_over_rated.empty() ? "" : " (first " + r.first_over_rated + ")", r.slack_solves,
                   r.first_slack.empty() ? "" : " (first " + r.first_slack + ")");
  s += fmt::format("  speed-limited cycles {}, over-rated cycles {}, below-floor cycles {}, invalid inputs {}, slow steps "
                   "whose statics failed {}\n",
                   r.diagnostics.speed_limited_cycles, r.diagnostics.over_rated_cycles, r.diagnostics.below_floor_cycles,
                   r.diagnostics.invalid_inputs, r.diagnostics.statics_failures);
  if (r.supervised)
    s += fmt::format("  safety: {}; accelerations slewed at {} cycles, pay-outs cut at the floor at {}\n",
                     r.trip.kind == control::TripKind::None ? "no trip" : "tripped at " + r.trip_message + "; " + r.hold_message,
                     r.safety.slewed_cycles, r.safety.floor_cut_cycles);
  return s;
}

std::string lockstep_to_svg(const std::string& title, const sim::LockstepResult& r, double tool_limit) {
  detail::Plot p;
  p.title = title;
  p.x = {"simulated time", "s", 0.0, std::numeric_limits<double>::quiet_NaN()};
  p.y = {"error", "mm", 0.0, std::numeric_limits<double>::quiet_NaN()};
  detail::PlotSeries tool, markers, limit;
  tool.label = "tool against the reference (truth)";
  markers.label = "largest marker error (the controller's view)";
  limit.label = "limit";
  for (detail::PlotSeries* s : {&tool, &markers, &limit}) {
    s->line = true;
    s->points = false;
  }
  limit.dashed = true;
  // At most about 2,000 points a line: per run of samples the largest error (the envelope is what
  // the limit is judged on; a whole mission has 30,000 solves).
  const size_t every = std::max<size_t>(1, r.samples.size() / 2000);
  for (size_t i = 0; i < r.samples.size(); i += every) {
    const sim::TruthSample* worst_tool = nullptr;
    double worst_marker = 0.0;
    for (size_t k = i; k < std::min(r.samples.size(), i + every); ++k) {
      const sim::TruthSample& s = r.samples[k];
      if (s.judged && (!worst_tool || s.tool_error > worst_tool->tool_error)) worst_tool = &s;
      worst_marker = std::max(worst_marker, s.marker_error);
    }
    tool.x.push_back(r.samples[i].time);
    tool.y.push_back(worst_tool ? m_to_mm(worst_tool->tool_error) : std::numeric_limits<double>::quiet_NaN());
    markers.x.push_back(r.samples[i].time);
    markers.y.push_back(m_to_mm(worst_marker));
  }
  if (!r.samples.empty()) {
    limit.x = {0.0, r.samples.back().time};
    limit.y = {m_to_mm(tool_limit), m_to_mm(tool_limit)};
  }
  p.series = {tool, markers, limit};
  return detail::render_svg(p);
}

}  // namespace slender::io
