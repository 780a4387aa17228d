#include "swap_legs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "leg_designs.hpp"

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

CycleLeg swap_leg(const Cell& cell, const Station& s, std::size_t picker, SwapDesign d) {
  CycleLeg out;
  out.kind = "swap";
  out.blade = cell.blades[picker].name;
  out.picker = picker;
  out.leg.from = out.leg.to = s;
  out.leg.start = {cell.home_radius, d.leg.theta_b, d.leg.pick_in.start[Axis::kZ]};
  out.leg.theta_target = d.leg.exchange.theta_target;  // where the turn back ends (θ_b + 2πn)
  out.leg.z_clear = out.leg.z_final = d.leg.exchange.z_final;
  out.leg.deepest_clearance = s.clearance;
  out.designed = as_transfer(d.designed, picker);
  out.sequential = as_transfer(d.sequential, picker);
  const BladePaths& p = d.designed.path;
  out.blades = picker == 0 ? p : BladePaths{p.b, p.a};
  out.carried[picker] = {d.designed.carried[0]};
  out.carried[1 - picker] = {d.designed.carried[1]};
  out.swap = std::move(d);
  return out;
}

CycleLeg carry_leg(const Cell& cell, const CarryDesign& c) {
  CycleLeg out;
  out.kind = "carry";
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

CycleLeg SwapLegDesigns::swap(const Station& s, std::size_t picker, std::optional<double> theta) {
  const auto at_theta = [&](CycleLeg leg) {
    return theta ? turned_leg(std::move(leg), *theta - leg.leg.start[Axis::kTheta]) : leg;
  };
  for (const CycleLeg& d : swaps_) {
    if (d.picker == picker && serves(d, s)) return at_theta(moved_to(d, s));
  }
  if (progress_) progress_("swap at " + s.name + " (blade " + cell_.blades[picker].name + " picks)");
  const Cell& ordered = by_picker_[picker];
  SwapDesign d = design_swap(ordered, plan_swap(ordered, s.name, kSwapRouteField), optimizer_);
  evaluations_ += d.evaluations;
  swaps_.push_back(swap_leg(cell_, s, picker, std::move(d)));
  return at_theta(swaps_.back());
}

CycleLeg SwapLegDesigns::carry(const Station& from, const Station& to, std::size_t carrier, double theta) {
  const CarryLeg plan = plan_carry(cell_, from, to, carrier, theta, kSwapRouteField);
  const double turn = plan.target[Axis::kTheta] - plan.start[Axis::kTheta];
  for (const CycleLeg& d : carries_) {
    const double delta = plan.start[Axis::kTheta] - d.leg.start[Axis::kTheta];
    const bool same = d.leg.from.name == from.name && d.leg.to.name == to.name &&
                      d.blade == cell_.blades[carrier].name &&
                      std::abs(d.leg.theta_target - d.leg.start[Axis::kTheta] - turn) < kSameTurn &&
                      std::abs(std::remainder(delta, 2.0 * std::numbers::pi)) < kSameTurn;
    if (same) return turned_leg(d, delta);
  }
  if (progress_)
    progress_("carry " + from.name + " → " + to.name + " (blade " + cell_.blades[carrier].name + ")");
  const CarryDesign c = design_carry(cell_, plan);
  carries_.push_back(carry_leg(cell_, c));
  return carries_.back();
}

std::vector<CycleLeg> swap_legs_in_order(const std::vector<PlannedLeg>& planned, SwapLegDesigns& designs) {
  return back_to_back(planned, [&](const PlannedLeg& p, std::optional<double> theta) {
    return p.kind == LegKind::kSwap ? designs.swap(*p.from, p.blade, theta)
                                    : designs.carry(*p.from, *p.to, p.blade, theta.value_or(0.0));
  });
}

}  // namespace takt
