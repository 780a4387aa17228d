#include "swap_legs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "leg_designs.hpp"
#include "takt/cell/half_swap_design.hpp"

namespace takt {
namespace {

constexpr std::string_view kSwapRouteField = "--route";
// Angles within this of each other are the same (sums of turns round) [rad].
constexpr double kSameTurn = 1e-9;

// A swap's figures as a transfer's, its path blade A's: the swap's time, settling and strokes.
TransferRun as_transfer(const SwapRun& r, std::size_t picker) {
  TransferRun t;
  t.path = picker == 0 ? r.path.a : r.path.b;
  t.transfer_time = r.swap_time;
  t.settling_time = r.pick_settling + r.place_settling;
  t.stroke_time = (r.strokes[0].second - r.strokes[0].first) + (r.strokes[1].second - r.strokes[1].first);
  t.travel_time = r.swap_time - t.settling_time - t.stroke_time;
  t.min_slip_margin = std::min(r.min_slip_margin[0], r.min_slip_margin[1]);
  t.peak_wafer_acceleration = std::max(r.peak_wafer_acceleration[0], r.peak_wafer_acceleration[1]);
  t.keep_out = r.keep_out;
  t.not_settled = r.not_settled;
  return t;
}

TransferRun as_transfer(const CarryRun& r) {
  TransferRun t;
  t.path = r.path.a;
  t.transfer_time = r.carry_time;
  t.travel_time = r.travel_time;
  t.settling_time = r.settling_time;
  t.min_slip_margin = r.min_slip_margin;
  t.peak_wafer_acceleration = r.peak_wafer_acceleration;
  t.keep_out = r.keep_out;
  t.not_settled = r.not_settled;
  return t;
}

// Where a swap starts: both blades home, the placing blade facing the station, z at the picking
// blade's entry height (at the placing blade's, above the station, for a place alone).
PolarPoint swap_start(const Cell& cell, const SwapLeg& l, SwapHalf half) {
  return {cell.home_radius, l.theta_b,
          half == SwapHalf::kPlace ? l.exchange.z_clear : l.pick_in.start[Axis::kZ]};
}

CycleLeg swap_leg(const Cell& cell, const Station& s, std::size_t picker, SwapHalf half, SwapDesign d) {
  CycleLeg out;
  out.kind = "swap";
  out.blade = cell.blades[picker].name;
  out.picker = picker;
  out.half = half;
  out.leg.from = out.leg.to = s;
  const SwapLeg& l = d.leg;
  out.leg.start = swap_start(cell, l, half);
  // Where it ends: a pick alone with A's lift, facing the station.
  out.leg.theta_target = half == SwapHalf::kPick    ? l.pick_in.theta_target
                         : half == SwapHalf::kPlace ? l.theta_b
                                                    : l.exchange.theta_target;  // θ_b + 2πn
  out.leg.z_final = half == SwapHalf::kPick ? l.pick_in.z_final : l.exchange.z_final;
  out.leg.z_clear = out.leg.z_final;
  out.leg.deepest_clearance = s.clearance;
  out.designed = as_transfer(d.designed, picker);
  out.sequential = as_transfer(d.sequential, picker);
  const BladePaths& p = d.designed.path;
  out.blades = picker == 0 ? p : BladePaths{p.b, p.a};
  if (half != SwapHalf::kPlace) out.carried[picker] = {d.designed.carried[0]};
  if (half != SwapHalf::kPick) out.carried[1 - picker] = {d.designed.carried[1]};
  out.swap = std::move(d);
  return out;
}

CycleLeg carry_leg(const Cell& cell, const CarryDesign& c) {
  CycleLeg out;
  out.kind = c.leg.loaded ? "carry" : "empty";
  out.blade = cell.blades[c.leg.carrier].name;
  out.picker = 1 - c.leg.carrier;
  out.leg.from = c.leg.from;
  out.leg.to = c.leg.to;
  out.leg.start = c.leg.start;
  out.leg.theta_target = c.leg.target[Axis::kTheta];
  out.leg.z_clear = out.leg.z_final = c.leg.target[Axis::kZ];
  out.leg.deepest_clearance = std::min(c.leg.from.clearance, c.leg.to.clearance);
  out.designed = as_transfer(c.designed);
  out.sequential = as_transfer(c.sequential);
  out.blades = c.designed.path;
  out.leg.loaded = c.leg.loaded;
  if (!c.leg.loaded) {
    out.designed.min_slip_margin = out.sequential.min_slip_margin = std::nullopt;
    return out;
  }
  out.carried[c.leg.carrier] = {{0.0, c.designed.carry_time}};
  return out;
}

// Can a swap designed at one station serve another? Its own, or an identical one when θ stands still
// within the swap (then no other station's clearance is swept).
bool serves(const CycleLeg& designed, const Station& s) {
  const Station& d = designed.leg.from;
  if (d.name == s.name) return true;
  return designed.swap->leg.theta_a == designed.swap->leg.theta_b && d.radius == s.radius &&
         d.clearance == s.clearance && d.z == s.z && d.stroke == s.stroke;
}

// A swap designed at an identical station, as the one at s.
CycleLeg moved_to(CycleLeg leg, const Station& s) {
  const double delta = s.theta - leg.leg.from.theta;
  leg.leg.from = leg.leg.to = s;
  leg.swap->leg.station = s;
  return turned_leg(std::move(leg), delta);
}

}  // namespace

SwapLegDesigns::SwapLegDesigns(const Cell& cell, const OptimizerOptions& o, const CycleProgress& progress)
    : cell_(cell), by_picker_{cell, cell}, optimizer_(o), progress_(progress) {
  std::swap(by_picker_[1].blades[0], by_picker_[1].blades[1]);
}

CycleLeg SwapLegDesigns::swap(const Station& s, std::size_t picker, std::optional<double> theta,
                              SwapHalf half) {
  const auto at_theta = [&](CycleLeg leg) {
    return theta ? turned_leg(std::move(leg), *theta - leg.leg.start[Axis::kTheta]) : leg;
  };
  for (const CycleLeg& d : swaps_) {
    if (d.picker == picker && d.half == half && serves(d, s)) return at_theta(moved_to(d, s));
  }
  const std::string blade = cell_.blades[picker].name;
  const std::string other = cell_.blades[1 - picker].name;
  if (progress_)
    progress_(half == SwapHalf::kBoth   ? "swap at " + s.name + " (blade " + blade + " picks)"
              : half == SwapHalf::kPick ? "pick at " + s.name + " (blade " + blade + ")"
                                        : "place at " + s.name + " (blade " + other + ")");
  const Cell& ordered = by_picker_[picker];
  const SwapLeg plan = plan_swap(ordered, s.name, kSwapRouteField);
  SwapDesign d = half == SwapHalf::kBoth ? design_swap(ordered, plan, optimizer_)
                                         : design_half_swap(ordered, plan, half);
  evaluations_ += d.evaluations;
  swaps_.push_back(swap_leg(cell_, s, picker, half, std::move(d)));
  return at_theta(swaps_.back());
}

CycleLeg SwapLegDesigns::move(const Station& from, const Station& to, const MoveEnds& ends) {
  const CarryLeg plan = plan_move(cell_, from, to, ends, kSwapRouteField);
  const auto turn = [](const CarryLeg& c) { return c.target[Axis::kTheta] - c.start[Axis::kTheta]; };
  for (const auto& [c, d] : carries_) {
    const double delta = plan.start[Axis::kTheta] - c.start[Axis::kTheta];
    const bool same = c.from.name == from.name && c.to.name == to.name && c.carrier == plan.carrier &&
                      c.loaded == plan.loaded && c.retracting == plan.retracting &&
                      c.empty_radius == plan.empty_radius && c.start[Axis::kZ] == plan.start[Axis::kZ] &&
                      c.target[Axis::kZ] == plan.target[Axis::kZ] &&
                      std::abs(turn(c) - turn(plan)) < kSameTurn &&
                      std::abs(std::remainder(delta, 2.0 * std::numbers::pi)) < kSameTurn;
    if (same) return turned_leg(d, delta);
  }
  if (progress_)
    progress_((plan.loaded ? "carry " : "empty move ") + from.name + " → " + to.name + " (blade " +
              cell_.blades[plan.carrier].name + ")");
  const CarryDesign c = design_carry(cell_, plan);
  carries_.emplace_back(plan, carry_leg(cell_, c));
  return carries_.back().second;
}

namespace {

// What the swap before a move leaves: θ and z where it ends, and its placing blade out where its path
// ends (at the station's clearance; home after a pick alone).
void left_by(const CycleLeg& swap, MoveEnds& ends) {
  ends.theta_start = swap.leg.theta_target;
  ends.z_start = swap.leg.z_final;
  ends.retracting = 1 - swap.picker;
  ends.retract_from = Path(ends.retracting == 0 ? swap.blades->a : swap.blades->b).target()[Axis::kR];
}

}  // namespace

void SwapLegDesigns::need(const PlannedLeg& swap, MoveEnds& ends) const {
  const SwapLeg plan = plan_swap(by_picker_[swap.blade], swap.from->name, kSwapRouteField);
  ends.facing = 1 - swap.blade;
  ends.z_target = swap_start(cell_, plan, swap.half)[Axis::kZ];
}

std::vector<CycleLeg> swap_legs_in_order(const std::vector<PlannedLeg>& planned, SwapLegDesigns& designs) {
  return back_to_back(planned, [&](std::size_t i, const CycleLeg* before) {
    const PlannedLeg& p = planned[i];
    if (p.kind == LegKind::kSwap) return designs.swap(*p.from, p.blade, theta_after(before), p.half);
    // A move joins two swaps: in a period the last carry leads to the first swap again.
    MoveEnds ends;
    left_by(*before, ends);
    designs.need(planned[(i + 1) % planned.size()], ends);
    ends.loaded = p.kind == LegKind::kCarry;
    return designs.move(*p.from, *p.to, ends);
  });
}

}  // namespace takt
