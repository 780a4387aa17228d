#include "takt/cell/half_swap_design.hpp"

#include <limits>
#include <optional>
#include <stdexcept>

#include "swap_parts.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_parts.hpp"

namespace takt {
namespace {

std::optional<double> settles_from(const PathSpec& p, double from, const ArmDynamics& exact) {
  return simulate_arm(Path(p), exact, from, false).settling_time;
}

// The idle blade's path: the moving blade's θ and z, its r at home radius.
PathSpec idle_blade(const Cell& cell, const PathSpec& moving) {
  PathSpec out = moving;
  out.axes[Axis::kR].clear();
  out.start[Axis::kR] = cell.home_radius;
  return out;
}

// Blade A in (its travel at drive limits, nothing on board), settled, lifting, home with the wafer.
SwapRun pick_only(const Cell& cell, const SwapLeg& leg, bool overlapped, const ArmDynamics& exact) {
  TransferShape empty;
  empty.retract_radius = cell.home_radius;
  empty.limits = {cell.limits[Axis::kR], cell.limits[Axis::kTheta], cell.limits[Axis::kZ],
                  cell.limits[Axis::kR]};
  const TransferLeg& in = leg.pick_in;
  PathSpec a =
      overlapped ? overlapped_travel(in, cell.wafer, empty) : sequential_travel(in, cell.wafer, empty);
  SwapRun out;
  const std::optional<double> settled = settles_from(a, travel_end(a), exact);
  out.pick_settling = settled.value_or(kUnsettled);
  const double lift_at = travel_end(a) + settled.value_or(cell.arm.settling.window);
  a = with_stroke(a, in, lift_at, stroke_limits(cell, in));
  const double lifted = travel_end(a);
  a.axes[Axis::kR].push_back(time_optimal_segment(in.to.radius, cell.home_radius, lifted,
                                                  radial_slip_limits(cell.limits[Axis::kR], cell.wafer)));
  out.swap_time = travel_end(a);
  out.path = {a, idle_blade(cell, a)};
  out.carried = {std::pair{lift_at, out.swap_time}, std::pair{0.0, 0.0}};
  out.strokes = {std::pair{lift_at, lifted}, std::pair{out.swap_time, out.swap_time}};
  if (!settled) out.not_settled = "the arm does not settle before the pick at " + leg.station.name;
  return out;
}

// Blade B in with its wafer from its entry height, settled, lowering, out to the clearance.
SwapRun place_only(const Cell& cell, const SwapLeg& leg, const ArmDynamics& exact) {
  const TransferLeg& ex = leg.exchange;  // its end is B's place
  PathSpec b;
  b.wafer = cell.wafer;
  b.start = {cell.home_radius, leg.theta_b, ex.z_clear};
  b.axes[Axis::kR].push_back(time_optimal_segment(cell.home_radius, ex.to.radius, 0.0,
                                                  radial_slip_limits(cell.limits[Axis::kR], cell.wafer)));
  SwapRun out;
  const std::optional<double> settled = settles_from(b, travel_end(b), exact);
  out.place_settling = settled.value_or(kUnsettled);
  const double lower_at = travel_end(b) + settled.value_or(cell.arm.settling.window);
  double lowered = lower_at;
  if (ex.has_stroke()) {
    b.axes[Axis::kZ].push_back(
        time_optimal_segment(ex.z_clear, ex.z_final, lower_at, stroke_limits(cell, ex)));
    lowered = travel_end(b);
  }
  if (leg.station.clearance < leg.station.radius)
    b.axes[Axis::kR].push_back(
        time_optimal_segment(leg.station.radius, leg.station.clearance, lowered, cell.limits[Axis::kR]));
  out.swap_time = std::max(travel_end(b), lowered);
  out.path = {idle_blade(cell, b), b};
  out.carried = {std::pair{0.0, 0.0}, std::pair{0.0, lowered}};
  out.strokes = {std::pair{0.0, 0.0}, std::pair{lower_at, lowered}};
  if (!settled) out.not_settled = "the arm does not settle before the placing at " + leg.station.name;
  return out;
}

SwapRun checked(const Cell& cell, const SwapLeg& leg, SwapRun run) {
  check_swap_run(cell, leg, run);
  if (run.not_settled) run.swap_time = kUnsettled;
  return run;
}

bool half_beats(const SwapRun& a, const SwapRun& b) {
  if (a.not_settled || !a.keep_out.ok) return false;
  return b.not_settled || !b.keep_out.ok || a.swap_time < b.swap_time;
}

}  // namespace

SwapDesign design_half_swap(const Cell& cell, const SwapLeg& leg, SwapHalf half) {
  if (half == SwapHalf::kBoth) throw std::invalid_argument("design_half_swap: a whole swap is design_swap's");
  SwapDesign out;
  out.leg = leg;
  const ArmDynamics exact = exact_arm(cell, leg.exchange);
  if (half == SwapHalf::kPick) {
    out.sequential = checked(cell, leg, pick_only(cell, leg, false, exact));
    out.designed = checked(cell, leg, pick_only(cell, leg, true, exact));
    if (!half_beats(out.designed, out.sequential)) out.designed = out.sequential;
  } else {
    out.designed = out.sequential = checked(cell, leg, place_only(cell, leg, exact));
  }
  if (out.designed.not_settled)
    throw InputError("robot.settling.window: " + *out.designed.not_settled + " within " +
                     format_number(cell.arm.settling.window) + " s");
  if (!out.designed.keep_out.ok)
    throw InputError("robot.home_radius: the half swap at " + leg.station.name +
                     " breaks a keep-out rule: " + out.designed.keep_out.violation);
  return out;
}

}  // namespace takt
