#include "takt/cell/swap_design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "swap_parts.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/design/front_polish.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/design/population_search.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_parts.hpp"
#include "transfer_schedule.hpp"

namespace takt {
namespace {

// The segments whose limits a swap's design chooses, as shares of their drives' (docs/method.md §22):
// A's extension and the turn to face the station, A's retraction, the turn back, the height change
// and B's extension; then the turn's and the height change's delays.
enum class SwapSegment : std::size_t { kExtendA, kTurnIn, kRetractA, kTurnOut, kHeight, kExtendB };
constexpr std::size_t kSwapSegments = 6;
constexpr std::size_t kSwapDimension = kSwapSegments * kLimitShares + 2;
constexpr std::array<Axis, kSwapSegments> kSegmentAxes{Axis::kR,     Axis::kTheta, Axis::kR,
                                                       Axis::kTheta, Axis::kZ,     Axis::kR};
// The search starts from the sequential swap's limits with the turn and height change this far into
// their windows.
constexpr std::array<double, 3> kSwapSeedDelays = {0.0, 0.5, 1.0};

// What a swap's legs are run with: each leg's transfer shape.
struct SwapShape {
  TransferShape pick_in;
  TransferShape exchange;
};

TransferShape& shape_of(SwapShape& s, SwapSegment seg) {
  return seg == SwapSegment::kExtendA || seg == SwapSegment::kTurnIn ? s.pick_in : s.exchange;
}

MotionLimits& limits_of(SwapShape& s, SwapSegment seg) {
  switch (seg) {
    case SwapSegment::kExtendA:
      return s.pick_in.limits[std::size_t(TravelSegment::kExtend)];
    case SwapSegment::kTurnIn:
      return s.pick_in.limits[std::size_t(TravelSegment::kTurn)];
    case SwapSegment::kRetractA:
      return s.exchange.limits[std::size_t(TravelSegment::kRetract)];
    case SwapSegment::kTurnOut:
      return s.exchange.limits[std::size_t(TravelSegment::kTurn)];
    case SwapSegment::kHeight:
      return s.exchange.limits[std::size_t(TravelSegment::kHeight)];
    case SwapSegment::kExtendB:
      return s.exchange.limits[std::size_t(TravelSegment::kExtend)];
  }
  return s.pick_in.limits[0];
}

// A blade's view of a station: where the robot's z and θ put that blade's wafer plane at it.
Station seen_by(const Station& s, const Blade& b, std::string_view suffix) {
  Station out = s;
  out.name += suffix;
  out.z -= b.height;
  out.theta -= b.angle;
  return out;
}

// The segments one after another at slip-safe limits (drive limits where no wafer feels them).
SwapShape sequential_swap_shape(const Cell& cell, const SwapLeg& leg, const OptimizerOptions& o,
                                long long& evaluations) {
  SwapShape s;
  for (TransferShape* t : {&s.pick_in, &s.exchange}) {
    t->retract_radius = cell.home_radius;
    t->limits = {cell.limits[Axis::kR], cell.limits[Axis::kTheta], cell.limits[Axis::kZ],
                 cell.limits[Axis::kR]};
  }
  const auto turn = [&](const TransferLeg& l) {
    return l.theta_target != l.start[Axis::kTheta] ? turn_limits(cell, l, cell.home_radius, o, evaluations)
                                                   : cell.limits[Axis::kTheta];
  };
  limits_of(s, SwapSegment::kTurnIn) = turn(leg.pick_in);  // B's wafer turns with it
  limits_of(s, SwapSegment::kRetractA) = radial_slip_limits(cell.limits[Axis::kR], cell.wafer);
  limits_of(s, SwapSegment::kExtendB) = limits_of(s, SwapSegment::kRetractA);
  limits_of(s, SwapSegment::kTurnOut) = turn(leg.exchange);
  limits_of(s, SwapSegment::kHeight) = vertical_slip_limits(
      cell.limits[Axis::kZ], cell.wafer, leg.exchange.z_clear > leg.exchange.start[Axis::kZ]);
  return s;
}

void delayed(PathSpec& p, double dt) {
  for (const Axis a : kAllAxes) {
    for (PathSegmentSpec& s : p.axes[a]) s.start_time += dt;
  }
}

void append_axis(PathSpec& to, const PathSpec& from, Axis a) {
  to.axes[a].insert(to.axes[a].end(), from.axes[a].begin(), from.axes[a].end());
}

// The swap's two legs run and joined: A's travel in, its settling, the lift; the exchange, B's
// settling (and A home), the lowering; B back to the clearance. `settle_a` and `settle_b` give each
// blade's settling from its path and the time it settles from.
template <class SettleA, class SettleB>
SwapRun joined_swap(const Cell& cell, const SwapLeg& leg, const SwapShape& shape, bool overlapped,
                    SettleA&& settle_a, SettleB&& settle_b) {
  SwapRun out;
  PathSpec in = overlapped ? overlapped_travel(leg.pick_in, cell.wafer, shape.pick_in)
                           : sequential_travel(leg.pick_in, cell.wafer, shape.pick_in);
  const std::optional<double> a_settles = settle_a(in, travel_end(in));
  out.pick_settling = a_settles.value_or(kUnsettled);
  const double lift_at = travel_end(in) + a_settles.value_or(cell.arm.settling.window);
  in = with_stroke(in, leg.pick_in, lift_at, stroke_limits(cell, leg.pick_in));
  const double exchange_at = travel_end(in);
  BladePaths ex = overlapped
                      ? exchange_travel(leg.exchange, cell.wafer, shape.exchange, cell.home_radius)
                      : sequential_exchange(leg.exchange, cell.wafer, shape.exchange, cell.home_radius);
  delayed(ex.a, exchange_at);
  delayed(ex.b, exchange_at);
  // Blade A's path and blade B's until its lowering: A's r in and out, B's r in, θ and z shared.
  PathSpec a = in, b = in;
  b.axes[Axis::kR].clear();
  b.start[Axis::kR] = cell.home_radius;
  append_axis(a, ex.a, Axis::kR);
  append_axis(b, ex.b, Axis::kR);
  for (PathSpec* p : {&a, &b}) {
    append_axis(*p, ex.a, Axis::kTheta);
    append_axis(*p, ex.a, Axis::kZ);
  }
  const std::optional<double> b_settles = settle_b(b, travel_end(b));
  out.place_settling = b_settles.value_or(kUnsettled);
  const double lower_at =
      std::max(travel_end(b) + b_settles.value_or(cell.arm.settling.window), travel_end(a));
  const TransferLeg& ex_leg = leg.exchange;
  double lowered = lower_at;
  if (ex_leg.has_stroke()) {  // a station without a stroke places as B arrives
    const PathSegmentSpec lower =
        time_optimal_segment(ex_leg.z_clear, ex_leg.z_final, lower_at, stroke_limits(cell, ex_leg));
    a.axes[Axis::kZ].push_back(lower);
    b.axes[Axis::kZ].push_back(lower);
    lowered += lower.profile.duration();
  }
  if (leg.station.clearance < leg.station.radius)
    b.axes[Axis::kR].push_back(
        time_optimal_segment(leg.station.radius, leg.station.clearance, lowered, cell.limits[Axis::kR]));
  out.carried = {std::pair{lift_at, std::max(travel_end(a), travel_end(b))}, std::pair{0.0, lowered}};
  out.strokes = {std::pair{lift_at, exchange_at}, std::pair{lower_at, lowered}};
  out.swap_time = std::max({travel_end(a), travel_end(b), lowered});
  if (!a_settles || !b_settles) {
    out.not_settled = "the arm does not settle within " + format_number(cell.arm.settling.window) +
                      " s before the " + std::string(a_settles ? "placing" : "pick") + " at " +
                      leg.station.name;
    out.swap_time = kUnsettled;
  }
  out.path = {a, b};
  return out;
}

// A swap run on the exact model, its figures and rules.
SwapRun verified_swap(const Cell& cell, const SwapLeg& leg, const SwapShape& shape, bool overlapped,
                      const ArmDynamics& exact) {
  const auto settles = [&](const PathSpec& p, double from) {
    return simulate_arm(Path(p), exact, from, false).settling_time;
  };
  SwapRun run = joined_swap(cell, leg, shape, overlapped, settles, settles);
  check_swap_run(cell, leg, run);
  return run;
}

// The variables of a swap and what they make (docs/method.md §22): each leg runs as much slower as
// its drive limits and both wafers need; the objective is the swap's time on the search's settling
// model.
class SwapProblem {
 public:
  SwapProblem(const Cell& cell, const SwapLeg& leg)
      : cell_(cell),
        leg_(leg),
        fast_(cell.arm, search_rate(cell), FrequencyModel::kTabulated, cell.home_radius, leg.station.radius),
        tail_(servo_tail(cell.arm.servo)) {}

  [[nodiscard]] SearchProblem search() const {
    std::vector<double> lower(kSwapDimension, kLeastShare), upper(kSwapDimension, 1.0);
    lower[kSwapDimension - 2] = lower[kSwapDimension - 1] = 0.0;
    return {[this](const std::vector<double>& x) { return objective(x); }, lower, upper};
  }

  [[nodiscard]] SwapShape shape(const std::vector<double>& x) const {
    SwapShape s;
    s.pick_in.retract_radius = s.exchange.retract_radius = cell_.home_radius;
    s.pick_in.limits = s.exchange.limits = {cell_.limits[Axis::kR], cell_.limits[Axis::kTheta],
                                            cell_.limits[Axis::kZ], cell_.limits[Axis::kR]};
    for (std::size_t i = 0; i < kSwapSegments; ++i)
      limits_of(s, SwapSegment(i)) = shares_of(cell_.limits[kSegmentAxes[i]], &x[kLimitShares * i]);
    s.exchange.turn_delay = x[kSwapDimension - 2];
    s.exchange.height_delay = x[kSwapDimension - 1];
    return s;
  }

  // The candidate's shape, each leg at its scale.
  [[nodiscard]] SwapShape scaled(const std::vector<double>& x) const {
    SwapShape s = shape(x);
    std::array<double, 2> floor{};
    for (std::size_t i = 0; i < kSwapSegments; ++i) {
      const auto seg = SwapSegment(i);
      double& f = floor[&shape_of(s, seg) == &s.pick_in ? 0 : 1];
      f = std::max(f, drive_scale(limits_of(s, seg), cell_.limits[kSegmentAxes[i]]));
    }
    // B's wafer turns with the robot while A goes in; both wafers feel the exchange.
    PathSpec b_in = overlapped_travel(leg_.pick_in, cell_.wafer, s.pick_in);
    b_in.axes[Axis::kR].clear();
    s.pick_in = slowed(s.pick_in, slip_scale(Path(b_in), floor[0]));
    const BladePaths ex = exchange_travel(leg_.exchange, cell_.wafer, s.exchange, cell_.home_radius);
    s.exchange =
        slowed(s.exchange, std::max(slip_scale(Path(ex.a), floor[1]), slip_scale(Path(ex.b), floor[1])));
    return s;
  }

  [[nodiscard]] double objective(const std::vector<double>& x) const {
    const auto settles = [&](const PathSpec& p, double from) {
      return std::optional<double>(scored_settling(settling_bound(Path(p), fast_, from, tail_), cell_));
    };
    return joined_swap(cell_, leg_, scaled(x), true, settles, settles).swap_time;
  }

  [[nodiscard]] std::vector<double> variables_of(SwapShape s, double delay) const {
    std::vector<double> x(kSwapDimension, delay);
    for (std::size_t i = 0; i < kSwapSegments; ++i) {
      const MotionLimits& l = limits_of(s, SwapSegment(i));
      const MotionLimits& d = cell_.limits[kSegmentAxes[i]];
      const double shares[kLimitShares] = {l.velocity / d.velocity, l.acceleration / d.acceleration,
                                           l.deceleration / d.deceleration, l.jerk / d.jerk,
                                           l.decel_jerk / d.decel_jerk};
      for (std::size_t k = 0; k < kLimitShares; ++k)
        x[kLimitShares * i + k] = std::clamp(shares[k], kLeastShare, 1.0);
    }
    return x;
  }

 private:
  const Cell& cell_;
  const SwapLeg& leg_;
  ArmDynamics fast_;
  double tail_;
};

// Each seed's own polish spends this share of a population's (the seeds start near their floors).
constexpr unsigned kSeedPolishShare = 2;

// Seeds in the notches of A's and B's extensions' last ramps together, on the sequential limits
// (transfer_parts.hpp).
std::vector<std::vector<double>> swap_notch_seeds(const Cell& cell, const SwapLeg& leg,
                                                  const SwapProblem& problem, const SwapShape& sequential) {
  std::vector<std::vector<double>> seeds;
  for (const double ramp : notch_ramps(cell, leg.station.radius)) {
    for (const double delay : kNotchSeedDelays) {
      std::vector<double> x = problem.variables_of(sequential, delay);
      for (const SwapSegment seg : {SwapSegment::kExtendA, SwapSegment::kExtendB}) {
        const std::size_t at = kLimitShares * std::size_t(seg);
        x[at + 4] = notch_jerk_share(cell.limits[Axis::kR], x[at + 2], ramp);
      }
      seeds.push_back(std::move(x));
    }
  }
  return seeds;
}

bool swap_beats(const SwapRun& a, const SwapRun& b) {
  if (a.not_settled || !a.keep_out.ok) return false;
  return b.not_settled || !b.keep_out.ok || a.swap_time < b.swap_time;
}

}  // namespace

// Does the angle `at` (+ 2πn) lie between a and b?
bool angle_sweeps(double a, double b, double at) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double first = at + 2.0 * std::numbers::pi * std::ceil((lo - at) / (2.0 * std::numbers::pi));
  return first <= hi + kSwapTolerance;
}

SwapLeg plan_swap(const Cell& cell, const std::string& station, std::string_view field) {
  if (cell.blades.size() != kBlades)
    throw InputError(std::string(field) +
                     ": a swap needs a robot with two blades ([[robot.blade]], docs/cell-spec.md)");
  const Station& s = cell.station(station, field);
  const Blade& a = cell.blades[0];
  const Blade& b = cell.blades[1];
  SwapLeg leg;
  leg.station = s;
  Station home = seen_by(s, a, " (home)");
  home.theta = s.theta - b.angle;
  home.radius = home.clearance = cell.home_radius;
  home.stroke = 0.0;
  leg.pick_in = plan_leg(cell, home, seen_by(s, a, " (blade A)"), false, home.theta, field);
  leg.exchange = plan_leg(cell, seen_by(s, a, " (blade A)"), seen_by(s, b, " (blade B)"), true,
                          leg.pick_in.theta_target, field);
  leg.theta_b = home.theta;
  leg.theta_a = leg.pick_in.theta_target;
  return leg;
}

SwapDesign design_swap(const Cell& cell, const SwapLeg& leg, const OptimizerOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  o.validate();
  SwapDesign out;
  out.leg = leg;
  const ArmDynamics exact = exact_arm(cell, leg.exchange);
  const SwapShape sequential = sequential_swap_shape(cell, leg, o, out.evaluations);
  out.sequential = verified_swap(cell, leg, sequential, false, exact);
  const SwapProblem problem(cell, leg);
  std::vector<std::vector<double>> seeds;
  for (const double delay : kSwapSeedDelays) seeds.push_back(problem.variables_of(sequential, delay));
  for (std::vector<double>& x : swap_notch_seeds(cell, leg, problem, sequential))
    seeds.push_back(std::move(x));
  const auto polish =
      unsigned(std::min<long long>(kPolishEvaluations, (long long)o.population * o.generations));
  // The populations' bests and every seed polished on its own: each notch is a valley of its own,
  // and its floor is found whatever valleys the populations end in.
  std::vector<SearchResult> found = population_bests(problem.search(), o, seeds, polish);
  for (SearchResult& r : polished_each(problem.search(), seeds, polish / kSeedPolishShare, o.threads))
    found.push_back(std::move(r));
  std::optional<SwapRun> best;
  for (std::size_t i = 0; i < found.size(); ++i) {
    out.evaluations += found[i].evaluations;
    const auto same = [&](const SearchResult& f) { return f.x == found[i].x; };
    if (std::any_of(found.begin(), found.begin() + std::ptrdiff_t(i), same)) continue;
    SwapRun run = verified_swap(cell, leg, problem.scaled(found[i].x), true, exact);
    if (!best || swap_beats(run, *best)) best = std::move(run);
  }
  // The sequential swap where it is faster, or where nothing found settles and keeps the rules.
  out.designed = best && !swap_beats(out.sequential, *best) ? std::move(*best) : out.sequential;
  if (out.designed.not_settled)
    throw InputError("robot.settling.window: " + *out.designed.not_settled + ", designed or sequential");
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
