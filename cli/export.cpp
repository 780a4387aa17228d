#include "export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "takt/choice.hpp"
#include "takt/coordinated/move.hpp"
#include "takt/error.hpp"
#include "takt/export/controller_program.hpp"
#include "takt/export/knot_file.hpp"
#include "takt/export/knot_manifest.hpp"
#include "takt/export/knot_placement.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/sha256.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/profile/synchronization.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/version.hpp"

namespace takt::cli {
namespace {

enum class ExportFormat { kPvt, kPvat, kGalil, kPmac };
constexpr Choices<ExportFormat, 4> kExportFormats{{{"pvt", ExportFormat::kPvt},
                                                   {"pvat", ExportFormat::kPvat},
                                                   {"galil", ExportFormat::kGalil},
                                                   {"pmac", ExportFormat::kPmac}}};

// The default tolerance [unit]: 1 µm for a move in mm.
constexpr double kDefaultTolerance = 0.001;
// PMAC segments are whole milliseconds; Galil's even numbers of 1/1024 s samples.
constexpr double kPmacPeriod = 0.001;
constexpr double kGalilPeriod = double(kGalilShortestSegment) / kGalilSamplesPerSecond;

struct Controller {
  ExportFormat format;
  KnotInterpolation interpolation;
  std::optional<double> period;
  std::optional<double> max_interval;
  double time_base;
};

// A whole number (≥ 1) of base.
bool is_multiple(double value, double base) {
  const std::optional<long long> n = whole_periods(value, base);
  return n && *n >= 1;
}

Controller controller_of(const ExportOptions& o) {
  const ExportFormat f = choose(kExportFormats, o.format, "--format");
  Controller c{
      f, f == ExportFormat::kPvat ? KnotInterpolation::kQuinticHermite : KnotInterpolation::kCubicHermite,
      o.period, std::nullopt, 1.0};
  if (o.period && !(std::isfinite(*o.period) && *o.period > 0.0))
    throw InputError("--period must be a finite number > 0 [s] (got " + format_number(*o.period) + ")");
  const auto controller_period = [&](double base, const char* what) {
    if (o.period && !is_multiple(*o.period, base))
      throw InputError("--period " + format_number(*o.period) + " s is not a whole multiple of " + what);
    c.period = o.period.value_or(base);
  };
  if (f == ExportFormat::kGalil) {
    controller_period(kGalilPeriod, "the galil segment unit, 2 samples of 1/1024 s");
    c.max_interval = double(kGalilLongestSegment) / kGalilSamplesPerSecond;
    c.time_base = 1.0 / kGalilSamplesPerSecond;
  }
  if (f == ExportFormat::kPmac) {
    controller_period(kPmacPeriod, "1 ms (pmac segment times are whole milliseconds)");
    c.max_interval = double(kPmacLongestSegmentMs) * kPmacPeriod;
    c.time_base = kPmacPeriod;
  }
  if ((f == ExportFormat::kGalil || f == ExportFormat::kPmac) && o.counts_per_unit.empty())
    throw InputError("--counts-per-unit is required for --format " + o.format + " (encoder counts per unit)");
  return c;
}

// "N" for every lane, or "r=N,theta=M,…" per lane; InputError naming the option otherwise.
std::map<std::string, std::string> lane_settings(const std::string& text,
                                                 const std::vector<std::string>& lanes, const char* option) {
  std::map<std::string, std::string> out;
  if (text.find('=') == std::string::npos) {
    for (const std::string& lane : lanes) out[lane] = text;
    return out;
  }
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(std::string(option) + ": \"" + item + "\" is not AXIS=VALUE");
    const std::string lane = item.substr(0, eq);
    if (std::find(lanes.begin(), lanes.end(), lane) == lanes.end())
      throw InputError(std::string(option) + ": \"" + lane + "\" is not a moving axis of the spec");
    out[lane] = item.substr(eq + 1);
    start = comma + 1;
  }
  return out;
}

double counts_of(const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || !(v > 0.0))
    throw InputError("--counts-per-unit must be a finite number > 0 (got \"" + text + "\")");
  return v;
}

std::vector<ControllerAxis> controller_axes(const ExportOptions& o, const Controller& c,
                                            const std::vector<std::string>& lanes) {
  const bool galil = c.format == ExportFormat::kGalil;
  const std::map<std::string, std::string> defaults =
      galil ? std::map<std::string, std::string>{{"position", "A"}, {"r", "A"}, {"theta", "B"}, {"z", "C"}}
            : std::map<std::string, std::string>{{"position", "X"}, {"r", "X"}, {"theta", "C"}, {"z", "Z"}};
  const std::string allowed = galil ? "ABCDEFGH" : "XYZABCUVW";
  // A profile's one axis may be named alone ("--axes A").
  const std::string named = o.axes.find('=') == std::string::npos && !o.axes.empty() && lanes.size() == 1
                                ? lanes[0] + "=" + o.axes
                                : o.axes;
  const auto letters =
      named.empty() ? std::map<std::string, std::string>{} : lane_settings(named, lanes, "--axes");
  const auto counts = o.counts_per_unit.empty()
                          ? std::map<std::string, std::string>{}
                          : lane_settings(o.counts_per_unit, lanes, "--counts-per-unit");
  std::vector<ControllerAxis> out;
  std::string used;
  for (const std::string& lane : lanes) {
    ControllerAxis a{letters.contains(lane) ? letters.at(lane) : defaults.at(lane), 1.0};
    if (a.letter.size() != 1 || allowed.find(a.letter) == std::string::npos)
      throw InputError("--axes: \"" + a.letter + "\" is not a " + o.format + " axis (one of " + allowed +
                       ")");
    if (used.find(a.letter) != std::string::npos)
      throw InputError("--axes: two moving axes on controller axis " + a.letter +
                       " (give AXIS=LETTER for each)");
    used += a.letter;
    if (!o.counts_per_unit.empty()) {
      if (!counts.contains(lane)) throw InputError("--counts-per-unit: no value for " + lane);
      a.counts_per_unit = counts_of(counts.at(lane));
    }
    out.push_back(a);
  }
  return out;
}

// A move whose axes are all constant-jerk profiles of their own (time or no sync) with each axis'
// segments put on the ticks: then knots at the axes' segment ends keep every piece exact. The axes
// are timed as before to within a few periods (each rounds its own segments up); none otherwise.
std::optional<Move> axes_on_ticks(const Move& move, MoveSpec spec, double period) {
  if (move.sync() == Sync::kPhase) return std::nullopt;
  for (const Axis a : kAllAxes) {
    const AxisMotion* m = move.axis(a);
    if (m == nullptr) continue;
    const std::optional<Profile> on_ticks = with_segments_on_ticks(m->profile, period);
    if (!on_ticks || !whole_periods(m->start_time, period)) return std::nullopt;
    spec.axes[a]->profile = *on_ticks;
    spec.axes[a]->offset = m->start_time;
  }
  spec.sync = Sync::kNone;
  spec.duration_multiple.reset();
  return Move(spec);
}

// The motion to export, slowed to a whole number of periods, as knot lanes.
struct Exported {
  std::string kind;
  KnotSource source;
};

Exported exported_motion(const std::string& path, const std::optional<double>& period) {
  const std::string text = read_text_file(path);
  if (is_path_text(text)) throw InputError(path + ": takt export takes a profile or a move file, not a path");
  if (is_move_text(text)) {
    MoveSpec spec = parse_move_spec(text, path);
    if (period && spec.duration_multiple && !is_multiple(*spec.duration_multiple, *period))
      throw InputError("--period " + format_number(*period) +
                       " s does not divide the move's duration_multiple " +
                       format_number(*spec.duration_multiple) + " s");
    if (period && !spec.duration_multiple) spec.duration_multiple = period;
    const Move move = make_move(spec, path);
    if (period) {
      if (const std::optional<Move> on_ticks = axes_on_ticks(move, spec, *period))
        return {"move", knot_source(*on_ticks)};
    }
    return {"move", knot_source(move)};
  }
  SpecifiedProfile made = parse_specified_profile(text, path);
  made.profile = rest_to_rest(made.profile, path, "takt export");
  // A constant-jerk profile gets every segment end on a tick, where knots keep its pieces exact.
  if (period) {
    const std::optional<Profile> on_ticks = with_segments_on_ticks(made.profile, *period);
    made.profile = on_ticks ? *on_ticks : with_duration_multiple(made.profile, made.limits, *period);
  }
  return {std::string(to_string(made.profile.kind())), knot_source(made.profile)};
}

KnotManifest manifest_of(const ExportOptions& o, const Controller& c, const Exported& e,
                         const PlacedKnots& placed, const std::vector<ControllerAxis>& axes,
                         const std::string& text) {
  const bool counted = !o.counts_per_unit.empty();
  KnotManifest m{.file = std::filesystem::path(o.out).filename().string(),
                 .export_format = o.format,
                 .kind = e.kind,
                 .interpolation = c.interpolation,
                 .unit = counted            ? "counts"
                         : e.kind == "move" ? "mm (r, z), rad (theta)"
                                            : o.unit,
                 .time_base = c.time_base,
                 .knots = (long long)placed.table.knots(),
                 .travel_time = placed.table.times.back(),
                 .tolerance = o.tolerance,
                 .max_position_error = placed.errors.position,
                 .period = c.period};
  for (std::size_t l = 0; l < e.source.lanes.size(); ++l) {
    const KnotLane& lane = e.source.lanes[l];
    const double k = axes[l].counts_per_unit;
    KnotLaneFigures f{.name = lane.name,
                      .counts_per_unit = counted ? std::optional<double>(k) : std::nullopt,
                      .final_position = k * placed.table.lanes[l].back().position,
                      .max_position_error = k * placed.errors.lane_position[l],
                      .max_velocity_error = k * placed.errors.lane_velocity[l],
                      .max_acceleration_error = k * placed.errors.lane_acceleration[l],
                      .peak_velocity = k * std::max(std::abs(lane.min_velocity), std::abs(lane.max_velocity)),
                      .peak_acceleration = k * lane.max_acceleration,
                      .peak_deceleration = -k * lane.min_acceleration};
    if (std::isfinite(lane.peak_jerk)) f.peak_jerk = k * lane.peak_jerk;
    m.lanes.push_back(f);
  }
  Sha256 hash;
  hash.update(text);
  m.sha256 = hash.hex_digest();
  m.spec_sha256 = sha256_of_file(o.spec);
  return m;
}

std::string exported_text(const ExportOptions& o, const Controller& c, const KnotFile& file,
                          const std::vector<ControllerAxis>& axes) {
  const std::string comment = "takt " + std::string(version()) + ": " + o.format + " export of " +
                              std::filesystem::path(o.spec).filename().string() + ", " +
                              std::to_string(file.table.knots()) + " knots";
  if (c.format == ExportFormat::kGalil) return galil_program(file, axes, comment);
  if (c.format == ExportFormat::kPmac) return pmac_program(file, axes, comment);
  std::vector<double> scale;
  for (const ControllerAxis& a : axes) scale.push_back(a.counts_per_unit);
  return format_knot_csv(file, scale);
}

}  // namespace

CLI::App* add_export(CLI::App& app, ExportOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a profile or move as a controller's knot table or program (docs/export.md): pvt "
      "(t,position,velocity; cubic between knots), pvat (with acceleration; quintic), galil (a DMC program "
      "of "
      "PV segments) or pmac (a PVT motion program). Knots are placed so that the controller's interpolation "
      "stays within --tolerance of the exact profile in position and within its peaks in velocity and "
      "acceleration. Also writes FILE.json (format takt-knots-1) for `takt check`");
  cmd->add_option("spec", options.spec, "Profile spec or move file (TOML)")->required();
  cmd->add_option("--format", options.format, "pvt, pvat, galil or pmac")->required();
  cmd->add_option("--out", options.out, "Output file")->required();
  cmd->add_option("--tolerance", options.tolerance,
                  "Largest position error of the interpolation [unit; for a move: mm on the wafer centre]")
      ->default_val(kDefaultTolerance);
  cmd->add_option(
      "--period", options.period,
      "Make every knot interval a whole number of this [s] (the motion is first slowed to a whole "
      "number of them); galil: a multiple of 2/1024 s (default), pmac: of 1 ms (default)");
  cmd->add_option("--counts-per-unit", options.counts_per_unit,
                  "Encoder counts per unit, N or per axis r=N,theta=M,z=K (required for galil and pmac)");
  cmd->add_option(
      "--axes", options.axes,
      "Controller axes, e.g. r=A,theta=B,z=C (galil default; pmac: r=X,theta=C,z=Z; a profile: A or X)");
  cmd->add_option("--unit", options.unit, "The profile's unit, as the sidecar states it")->default_val("mm");
  return cmd;
}

int run_export(const ExportOptions& options) {
  const Controller controller = controller_of(options);
  const Exported exported = exported_motion(options.spec, controller.period);
  std::vector<std::string> lanes;
  for (const KnotLane& lane : exported.source.lanes) lanes.push_back(lane.name);
  const std::vector<ControllerAxis> axes = controller_axes(options, controller, lanes);
  const PlacedKnots placed = place_knots(exported.source, {controller.interpolation, options.tolerance,
                                                           controller.period, controller.max_interval});
  const KnotFile file{lanes, placed.table};
  const std::string text = exported_text(options, controller, file, axes);
  const KnotManifest manifest = manifest_of(options, controller, exported, placed, axes, text);
  const std::filesystem::path out(options.out);
  write_file_atomically(out, text, "--out");
  write_file_atomically(out.string() + ".json", format_knot_manifest(manifest), "--out");
  std::cerr << "export: " << placed.table.knots() << " knots over " << format_number(manifest.travel_time)
            << " s, max position error " << format_number(placed.errors.position) << " (tolerance "
            << format_number(options.tolerance) << "); wrote " << out.string() << " and " << out.string()
            << ".json\n";
  return 0;
}

}  // namespace takt::cli
