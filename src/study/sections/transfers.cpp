// Section 8 (beyond the paper): station-to-station transfers on the cell's arm, and wafers per hour.
#include <cmath>
#include <numbers>

#include "../study_sections.hpp"
#include "takt/coordinated/path.hpp"

namespace takt::study {
namespace {

// Figures sample the motion every 10 ms and draw a clearance circle in 180 segments.
constexpr double kFigureStep = 0.01;
constexpr int kCircleSegments = 180;

// The loaded legs, in the order a wafer meets them on the route.
std::vector<const CycleLeg*> loaded_legs(const CellStudy& c) {
  std::vector<const CycleLeg*> out;
  for (auto it = c.cycle.legs.rbegin(); it != c.cycle.legs.rend(); ++it) {
    if (it->leg.loaded) out.push_back(&*it);
  }
  return out;
}

ReportTable legs_table(const CellStudy& c) {
  ReportTable t{
      .id = "transfers",
      .title = "Transfers of the route, sequential and designed (the robot's order)",
      .note =
          "Sequential: retract to the smallest clearance, turn, change height, extend, settle, lower — "
          "each alone at its slip-safe limits. Designed: the same segments overlapped within the "
          "keep-out rules, the wafer slip-safe, placed on a settled blade; verified per step on the "
          "arm. Empty legs run at the drive limits and end with the pick."};
  t.columns = {"leg",         "loaded",        "sequential_time", "transfer_time",  "saving_percent",
               "travel_time", "settling_time", "min_slip_margin", "retract_radius", "keep_out_ok"};
  t.headings = {"leg",
                "carries a wafer",
                "sequential [s]",
                "designed [s]",
                "saving [%]",
                "designed travel [s]",
                "designed settling [s]",
                "min slip margin",
                "retract radius [mm]",
                "keep-out kept"};
  for (const CycleLeg& leg : c.cycle.legs) {
    const TransferRun& d = leg.designed;
    const std::optional<double> sequential = leg.sequential.settled_time();
    const std::optional<double> saving =
        sequential ? std::optional<double>(saving_percent(d.transfer_time, *sequential)) : std::nullopt;
    t.add_row({leg_name(leg), leg.leg.loaded ? "yes" : "no", cell(sequential), d.transfer_time, cell(saving),
               d.travel_time, d.settling_time, cell(d.min_slip_margin), d.keep_out.min_radius,
               d.keep_out.ok ? "yes" : "no"});
  }
  return t;
}

ReportTable cycle_table(const CellStudy& c) {
  const CycleResult& r = c.cycle;
  ReportTable t{
      .id = "cycle",
      .title = "The route's cycle in the pull schedule: a single-blade robot, a wafer at every station",
      .note =
          "Cycle time = max(robot cycle, max over stations of process time + exchange); wafers per "
          "hour = 3600 / cycle time. Sequential: the same schedule with every leg sequential."};
  t.columns = {"figure", "designed", "sequential"};
  t.add_row({"robot cycle time [s]", r.robot_cycle_time, cell(r.sequential_robot_cycle_time)});
  for (const StationExchange& e : r.exchange)
    t.add_row({"exchange at " + e.station + " (process " + format_significant(e.process_time, 3) + " s) [s]",
               e.exchange, std::monostate{}});
  t.add_row({"bottleneck: " + r.bottleneck, std::monostate{}, std::monostate{}});
  t.add_row({"cycle time [s]", r.cycle_time, std::monostate{}});
  const std::optional<double> sequential_rate =
      r.sequential_robot_cycle_time ? std::optional<double>(kSecondsPerHour / *r.sequential_robot_cycle_time)
                                    : std::nullopt;
  t.add_row({"wafers per hour (sequential: robot-bound)", r.wafers_per_hour, cell(sequential_rate)});
  return t;
}

// A run's motion every kFigureStep, as `row(t, state)` makes its points.
template <class Row>
FigureSeries sampled(std::string name, FigureSeries::Style style, const PathSpec& spec, Row row) {
  FigureSeries s{.name = std::move(name), .style = style};
  const Path path(spec);
  for (double t = 0.0;; t += kFigureStep) {
    const double at = std::min(t, path.duration());
    s.points.push_back(row(at, path.at(at)));
    if (at == path.duration()) break;
  }
  return s;
}

std::vector<double> plane_point(double, const MoveState& s) {
  const double r = s.axes[Axis::kR].position, th = s.axes[Axis::kTheta].position;
  return {r * std::cos(th), r * std::sin(th)};
}

ReportFigure plane_figure(const CellStudy& c) {
  ReportFigure f{.id = "transfer-plane",
                 .title = "The wafer's path in the plane, loaded legs",
                 .caption =
                     "The wafer centre seen from above, designed (lines) and sequential (dashed), with each "
                     "station's clearance circle: inside it the blade is clear of that station."};
  f.columns = {"x", "y"};
  f.panels = {{.x = 0, .y = 1, .x_label = "x [mm]", .y_label = "y [mm]"}};
  for (const CycleLeg* leg : loaded_legs(c)) {
    f.series.push_back(sampled(leg_name(*leg) + " designed", Style::kLines, leg->designed.path, plane_point));
    f.series.push_back(
        sampled(leg_name(*leg) + " sequential", Style::kDashed, leg->sequential.path, plane_point));
  }
  FigureSeries stations{.name = "stations", .style = Style::kLargePoints};
  for (const Station& s : c.spec->cell.stations) {
    FigureSeries circle{.name = "clearance of " + s.name, .style = Style::kDashed};
    for (int i = 0; i <= kCircleSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kCircleSegments;
      circle.points.push_back({s.clearance * std::cos(a), s.clearance * std::sin(a)});
    }
    f.series.push_back(std::move(circle));
    stations.points.push_back({s.radius * std::cos(s.theta), s.radius * std::sin(s.theta)});
  }
  f.series.push_back(std::move(stations));
  return f;
}

ReportFigure axes_figure(const CycleLeg& leg) {
  ReportFigure f{.id = "transfer-axes",
                 .title = "r, θ and z against time, " + leg_name(leg),
                 .caption =
                     "Designed (lines) and sequential (dashed): the turn and the height change run while r "
                     "is inside the clearances, the placement after the settling."};
  f.columns = {"t", "r", "theta", "z"};
  f.panels = {{.x = 0, .y = 1, .x_label = "time [s]", .y_label = "r [mm]"},
              {.x = 0, .y = 2, .x_label = "time [s]", .y_label = "θ [rad]"},
              {.x = 0, .y = 3, .x_label = "time [s]", .y_label = "z [mm]"}};
  // θ runs on over the cycle's legs: shown from the station's own angle.
  const double turns = leg.leg.start[Axis::kTheta] - leg.leg.from.theta;
  const auto row = [&](double t, const MoveState& s) {
    return std::vector<double>{t, s.axes[Axis::kR].position, s.axes[Axis::kTheta].position - turns,
                               s.axes[Axis::kZ].position};
  };
  f.series.push_back(sampled("designed", Style::kLines, leg.designed.path, row));
  f.series.push_back(sampled("sequential", Style::kDashed, leg.sequential.path, row));
  return f;
}

ReportFigure acceleration_figure(const CycleLeg& leg, const SlipCondition& w) {
  ReportFigure f{.id = "transfer-wafer-acceleration",
                 .title = "The wafer's acceleration against its limit, " + leg_name(leg),
                 .caption =
                     "|a| = √(a_r² + a_θ²) of the designed and the sequential transfer, and the designed "
                     "one's limit μ(g + z̈)/SF: the design rides the limit where it pays."};
  f.columns = {"t", "acceleration"};
  f.panels = {{.x = 0, .y = 1, .x_label = "time [s]", .y_label = "wafer acceleration [mm/s²]"}};
  const auto magnitude = [](double t, const MoveState& s) {
    return std::vector<double>{t, s.wafer.magnitude()};
  };
  const auto limit = [&](double t, const MoveState& s) {
    return std::vector<double>{
        t, w.friction_coefficient * (w.gravity + s.axes[Axis::kZ].acceleration) / w.safety_factor};
  };
  f.series.push_back(sampled("designed", Style::kLines, leg.designed.path, magnitude));
  f.series.push_back(sampled("sequential", Style::kDashed, leg.sequential.path, magnitude));
  f.series.push_back(sampled("limit μ(g + z̈)/SF of the designed", Style::kDashed, leg.designed.path, limit));
  return f;
}

// The residual every millisecond, from the end of the travel to half a second past the settling (past
// the window when the run does not settle).
constexpr double kResidualStep = 0.001;
constexpr double kResidualTail = 0.5;

FigureSeries residual_series(std::string name, Style style, const TransferRun& run, const ArmRun& arm,
                             const ArmModel& model) {
  FigureSeries s{.name = std::move(name), .style = style};
  const double rate = model.rate;
  const double shown = (run.not_settled ? model.settling.window : run.settling_time) + kResidualTail;
  const auto every = std::max<std::size_t>(1, std::size_t(std::lround(kResidualStep * rate)));
  for (std::size_t k = 0; k < arm.timeseries.size(); k += every) {
    const ArmSample& a = arm.timeseries[k];
    const double after = a.t - run.travel_time;
    if (after >= 0.0 && after <= shown) s.points.push_back({after, a.deflection_magnitude});
  }
  return s;
}

ReportFigure residual_figure(const CellStudy& c) {
  const CycleLeg& leg = c.cycle.legs[*c.plotted];
  const ArmModel& arm = c.spec->cell.arm;
  ReportFigure f{.id = "transfer-residual",
                 .title = "The tip's planar residual after the travel, " + leg_name(leg),
                 .caption =
                     "|deflection| (the modes summed per direction) from the end of the travel, on the "
                     "exact per-step arm model, with the settling band: the placement starts once it "
                     "stays inside."};
  f.columns = {"t", "deflection"};
  f.panels = {{.x = 0,
               .y = 1,
               .x_label = "time after the travel [s]",
               .y_label = "|deflection| [mm]",
               .reference_lines = {arm.settling.band}}};
  f.series.push_back(residual_series("designed", Style::kLines, leg.designed, c.designed_arm, arm));
  f.series.push_back(residual_series("sequential", Style::kDashed, leg.sequential, c.sequential_arm, arm));
  return f;
}

}  // namespace

ReportSection transfer_section(const CellStudy& c) {
  ReportSection s{.id = "transfers",
                  .title = "8. Beyond the paper: station-to-station transfers and throughput"};
  s.paragraphs.push_back(
      html_paragraph("A fab pays for transfers, not single moves: pick at one station, retract, turn, change "
                     "height, extend into "
                     "the next and place. Run one after another as a robot is taught axis by axis, or "
                     "overlapped wherever the "
                     "blade is clear of the stations (docs/cell-spec.md): the wafer's slip condition then "
                     "couples the axes, and "
                     "the arm, whose modes soften as it extends, must settle before the wafer is set down."));
  s.tables = {legs_table(c), cycle_table(c)};
  s.figures.push_back(plane_figure(c));
  if (c.plotted) {
    const CycleLeg& leg = c.cycle.legs[*c.plotted];
    s.figures.push_back(axes_figure(leg));
    s.figures.push_back(acceleration_figure(leg, c.spec->cell.wafer));
    s.figures.push_back(residual_figure(c));
  }
  add_linkage(s, c);
  add_cluster(s, c);
  return s;
}

}  // namespace takt::study
