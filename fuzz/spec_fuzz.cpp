// libFuzzer target: every TOML reader (profile, move, path, move design, design, robot, cell, study), and
// for a profile spec, a move or a path file that parses, its construction and evaluation. A parser may refuse
// input only with InputError; a profile that parses must be rest to rest with finite figures.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"
#include "takt/metrics/profile_metrics.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/spec/cell_file.hpp"
#include "takt/spec/design_file.hpp"
#include "takt/spec/move_design_file.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/path_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"
#include "takt/spec/study_file.hpp"

namespace {

void require(bool condition) {
  if (!condition) std::abort();  // libFuzzer records the input that got here
}

void evaluate(const takt::Profile& p) {
  const takt::ProfileMetrics m = takt::compute_metrics(p);
  const double T = p.duration();
  require(std::isfinite(T) && T > 0.0);
  require(std::isfinite(m.peak_velocity) && std::isfinite(m.peak_acceleration) &&
          std::isfinite(m.peak_deceleration));
  const takt::State end = p.at(T);
  require(end.position == p.distance() && end.velocity == 0.0);
  takt::Profile::Hint hint;
  for (int k = 0; k <= 64; ++k) {
    const takt::State s = p.at(T * k / 64.0, hint);
    require(std::isfinite(s.position) && std::isfinite(s.velocity) && std::isfinite(s.acceleration));
    require(s.velocity <= m.peak_velocity * (1 + 1e-9) + 1e-300);
  }
}

// A move that parses: at its target at the end, finite exact extremes.
void evaluate_move(const takt::Move& move) {
  const takt::WaferExtremes e = takt::wafer_extremes(move);
  require(std::isfinite(move.duration()) && std::isfinite(e.peak_acceleration));
  const takt::MoveState end = move.at(move.duration());
  for (const takt::Axis a : takt::kAllAxes) require(end.axes[a].position == move.target()[a]);
}

// A path that parses: at its target at the end, finite exact extremes.
void evaluate_path(const takt::Path& path) {
  const takt::WaferExtremes e = takt::wafer_extremes(path);
  require(std::isfinite(path.duration()) && std::isfinite(e.peak_acceleration));
  const takt::MoveState end = path.at(path.duration());
  for (const takt::Axis a : takt::kAllAxes) require(end.axes[a].position == path.target()[a]);
}

template <class F>
void refused_cleanly(F&& f) {
  try {
    f();
  } catch (const takt::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  refused_cleanly([&] { evaluate(takt::parse_profile_spec(text, "fuzz")); });
  refused_cleanly([&] { evaluate_move(takt::make_move(takt::parse_move_spec(text, "fuzz"), "fuzz")); });
  refused_cleanly([&] { evaluate_path(takt::make_path(takt::parse_path_spec(text, "fuzz"), "fuzz")); });
  refused_cleanly([&] { (void)takt::parse_cell_spec(text, "fuzz"); });
  refused_cleanly([&] { (void)takt::parse_move_design_spec(text, "fuzz"); });
  refused_cleanly([&] { (void)takt::parse_design_input(text, "fuzz"); });
  refused_cleanly([&] { (void)takt::parse_robot_spec(text, "fuzz"); });
  refused_cleanly([&] { (void)takt::parse_study_spec(text, "fuzz"); });
  return 0;
}
