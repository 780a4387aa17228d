#include "takt/cell/transfer_design.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "takt/cell/polar_equivalent.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/design/front_polish.hpp"
#include "takt/design/move_design.hpp"
#include "takt/design/move_scaling.hpp"
#include "takt/design/population_search.hpp"
#include "takt/error.hpp"
#include "takt/profile/synchronization.hpp"
#include "transfer_parts.hpp"
#include "transfer_schedule.hpp"

namespace takt {
namespace {

// Variables: the retract depth, five shares per travel segment, the turn's and height's delays.
constexpr std::size_t kDimension = 1 + kLimitShares * kTravelSegments + 2;
// The search starts from the sequential transfer's shape with its turn and height change this far
// into their windows (0: as early as the clearances allow, 1: once retracted).
constexpr std::array<double, 5> kSeedDelays = {1.0, 0.0, 0.5, 0.25, 0.75};
// A candidate that does not settle within the window costs the window and more, the more it rings.
constexpr double kUnsettledWeight = 1.0;

MotionLimits vertical_limits(const Cell& cell, double from, double to) {
  return vertical_slip_limits(cell.limits[Axis::kZ], cell.wafer, to > from);
}

// The sequential shape with each segment as much slower as its motors need: the segments never
// overlap, so each keeps its own pace (a polar cell's shape is unchanged).
TransferShape motor_paced(const Cell& cell, const TransferLeg& leg, TransferShape s) {
  if (cell.kinematics.polar()) return s;
  for (const TravelSegment seg : kAllTravelSegments) {
    const double k = std::max(1.0, motor_time_scale(Path(sequential_segment(leg, cell.wafer, s, seg)), cell));
    s.limits[std::size_t(seg)] = time_scaled_limits(s.limits[std::size_t(seg)], k);
  }
  return s;
}

double stroke_duration(const Cell& cell, const TransferLeg& leg) {
  if (!leg.has_stroke()) return 0.0;
  return limit_driven_profile(ProfileKind::kTimeOptimal, std::abs(leg.z_final - leg.z_clear),
                              stroke_limits(cell, leg))
      .duration();
}

// Why a run does not settle: the window, the run and what is left of the deflection.
std::string not_settled_reason(std::string_view which, const Cell& cell, const TransferLeg& leg,
                               const ArmRun& arm) {
  return "the arm does not settle within " + format_number(cell.arm.settling.window) + " s after the " +
         std::string(which) + " transfer " + leg.from.name + " → " + leg.to.name + " (residual " +
         format_number(arm.residual_magnitude) + " mm)";
}

// The travel verified on the exact model: settled (or the whole window waited out, and the run
// marked), then the final stroke; the figures of the whole.
TransferRun verify(std::string_view which, const Cell& cell, const TransferLeg& leg, const PathSpec& travel,
                   const ArmDynamics& exact) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  TransferRun out;
  out.arm = settle(travel, exact, false);
  out.travel_time = travel_end(travel);
  if (!out.arm.settling_time) out.not_settled = not_settled_reason(which, cell, leg, out.arm);
  out.settling_time = out.arm.settling_time.value_or(kNone);
  const double lowered_at = out.travel_time + out.arm.settling_time.value_or(cell.arm.settling.window);
  out.path = with_stroke(travel, leg, lowered_at, stroke_limits(cell, leg));
  const Path whole(out.path);
  out.stroke_time = stroke_duration(cell, leg);
  out.transfer_time = out.not_settled ? kNone : whole.duration();
  const WaferExtremes e = wafer_extremes(whole);
  out.peak_wafer_acceleration = e.peak_acceleration;
  if (leg.loaded && std::isfinite(e.min_margin)) out.min_slip_margin = e.min_margin;
  out.keep_out = check_keep_out(whole, leg, cell);
  out.motors = check_motors(whole, cell);
  return out;
}

// The variables of a transfer and what they make (docs/method.md §14). Every candidate runs k times
// slower with the least k that keeps the drive limits, the motors' on a frog-leg or SCARA arm, and,
// loaded, the wafer; its objective is the time to placement on the search's settling model. The
// segments' limits are shares of `polar`'s: the cell's own, or what its motors give (polar_equivalent()).
// The search's model lets the servos follow r and θ even on a frog-leg or SCARA arm: the motors'
// servos move the hand differently only by the square of their small lag, at a third of the model's
// cost; the verification runs them on the motors.
class TransferProblem {
 public:
  TransferProblem(const Cell& cell, const Cell& polar, const TransferLeg& leg)
      : cell_(cell),
        polar_(polar),
        leg_(leg),
        fast_(cell.arm, search_rate(cell), FrequencyModel::kTabulated, cell.home_radius,
              std::max(leg.from.radius, leg.to.radius)),
        stroke_(stroke_duration(cell, leg)),
        tail_(servo_tail(cell.arm.servo)) {}

  [[nodiscard]] SearchProblem search() const {
    std::vector<double> lower(kDimension, kLeastShare), upper(kDimension, 1.0);
    lower.front() = lower[kDimension - 2] = lower[kDimension - 1] = 0.0;
    return {[this](const std::vector<double>& x) { return objective(x); }, lower, upper};
  }

  [[nodiscard]] TransferShape shape(const std::vector<double>& x) const {
    TransferShape s;
    const double deepest = std::max(cell_.home_radius, leg_.deepest_clearance);
    s.retract_radius = cell_.home_radius + x[0] * (deepest - cell_.home_radius);
    for (const TravelSegment seg : kAllTravelSegments) {
      const std::size_t i = std::size_t(seg);
      s.limits[i] = shares_of(polar_.limits[axis_of(seg)], &x[1 + kLimitShares * i]);
    }
    s.turn_delay = x[kDimension - 2];
    s.height_delay = x[kDimension - 1];
    return s;
  }

  // The candidate's shape at its scale.
  [[nodiscard]] TransferShape scaled(const std::vector<double>& x) const {
    const TransferShape s = shape(x);
    double floor = 0.0;
    for (const TravelSegment seg : kAllTravelSegments)
      floor = std::max(floor, drive_scale(s.limits[std::size_t(seg)], polar_.limits[axis_of(seg)]));
    const Path unscaled(overlapped_travel(leg_, cell_.wafer, s));
    const double k = leg_.loaded ? slip_scale(unscaled, floor) : floor;
    return slowed(s, std::max(k, motor_time_scale(unscaled, cell_)));
  }

  [[nodiscard]] PathSpec travel(const std::vector<double>& x) const {
    return overlapped_travel(leg_, cell_.wafer, scaled(x));
  }

  [[nodiscard]] double objective(const std::vector<double>& x) const {
    const PathSpec t = travel(x);
    const ArmRun run = settling_bound(Path(t), fast_, travel_end(t), tail_);
    return travel_end(t) + scored_settling(run, cell_) + stroke_;
  }

  [[nodiscard]] std::vector<double> variables_of(const TransferShape& s, double delay) const {
    std::vector<double> x(kDimension, delay);
    const double deepest = std::max(cell_.home_radius, leg_.deepest_clearance);
    x[0] = deepest > cell_.home_radius
               ? (s.retract_radius - cell_.home_radius) / (deepest - cell_.home_radius)
               : 1.0;
    for (const TravelSegment seg : kAllTravelSegments) {
      const std::size_t i = std::size_t(seg);
      const MotionLimits& l = s.limits[i];
      const MotionLimits& d = polar_.limits[axis_of(seg)];
      const double shares[kLimitShares] = {l.velocity / d.velocity, l.acceleration / d.acceleration,
                                           l.deceleration / d.deceleration, l.jerk / d.jerk,
                                           l.decel_jerk / d.decel_jerk};
      for (std::size_t k = 0; k < kLimitShares; ++k)
        x[1 + kLimitShares * i + k] = std::clamp(shares[k], kLeastShare, 1.0);
    }
    return x;
  }

 private:
  const Cell& cell_;
  const Cell& polar_;
  const TransferLeg& leg_;
  ArmDynamics fast_;
  double stroke_;
  double tail_;
};

// Seeds in the notches of the extension's last ramp, on the sequential shape (transfer_parts.hpp).
std::vector<std::vector<double>> notch_seeds(const Cell& polar, const TransferLeg& leg,
                                             const TransferProblem& problem,
                                             const TransferShape& sequential) {
  const std::size_t extend = 1 + kLimitShares * std::size_t(TravelSegment::kExtend);
  const std::size_t deceleration = extend + 2, decel_jerk = extend + 4;
  std::vector<std::vector<double>> seeds;
  for (const double ramp : notch_ramps(polar, leg.to.radius)) {
    for (const double delay : kNotchSeedDelays) {
      std::vector<double> x = problem.variables_of(sequential, delay);
      x[decel_jerk] = notch_jerk_share(polar.limits[Axis::kR], x[deceleration], ramp);
      seeds.push_back(std::move(x));
    }
  }
  return seeds;
}

// A verified transfer with the shape it was made of (at its scale) and how that shape is run.
struct Candidate {
  TransferShape shape;
  bool overlapped = true;  // false: the segments one after another
  TransferRun run;
};

PathSpec travel_of(const Cell& cell, const TransferLeg& leg, const Candidate& c) {
  return c.overlapped ? overlapped_travel(leg, cell.wafer, c.shape)
                      : sequential_travel(leg, cell.wafer, c.shape);
}

// The sequential transfer on the cell, its segments at `polar`'s limits, each as much slower as the
// cell's motors need.
Candidate sequential_candidate(const Cell& cell, const Cell& polar, const TransferLeg& leg,
                               const OptimizerOptions& o, const ArmDynamics& exact, long long& evaluations) {
  Candidate out;
  out.shape = motor_paced(cell, leg, sequential_shape(polar, leg, o, evaluations));
  out.overlapped = false;
  out.run = verify("sequential", cell, leg, travel_of(cell, leg, out), exact);
  return out;
}

// The populations' bests judged on the exact model, which moves a vibration-cancelling notch a little
// from where the search's coarser model has it: the fastest that settles (the first of equals), else
// the first. The sequential transfer instead when that is faster (the search's model is not the
// verified one) or when no best settles; never an unsettled run.
Candidate chosen(std::vector<Candidate> bests, const Candidate& sequential) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < bests.size(); ++i) {
    const TransferRun& b = bests[best].run;
    if (!bests[i].run.not_settled && (b.not_settled || bests[i].run.transfer_time < b.transfer_time))
      best = i;
  }
  const TransferRun& designed = bests[best].run;
  const TransferRun& reference = sequential.run;
  if (designed.not_settled && reference.not_settled)
    throw InputError("robot.settling.window: " + *designed.not_settled +
                     ", nor after the sequential one (residual " +
                     format_number(reference.arm.residual_magnitude) + " mm; a longer window lets it)");
  if (designed.not_settled || (!reference.not_settled && reference.transfer_time < designed.transfer_time))
    return sequential;
  return std::move(bests[best]);
}

// The search over the leg's transfers on `cell`, its limits `polar`'s (docs/method.md §14): each
// population's best polished, verified on the exact model, the fastest chosen. A `known` transfer
// that runs on the cell (the scaled polar one) seeds the search and is chosen where nothing found
// is faster.
Candidate designed_candidate(const Cell& cell, const Cell& polar, const TransferLeg& leg,
                             const OptimizerOptions& optimizer, const ArmDynamics& exact,
                             const Candidate& sequential, const Candidate* known, long long& evaluations) {
  const TransferProblem problem(cell, polar, leg);
  // Each population's best, polished: SaDE ends near a valley's floor, not on it, and which valleys
  // its populations end in moves with the seed (docs/design-spec.md, "Convergence"). A polish spends
  // no more than its population did: a small search stays small.
  const auto polish = unsigned(
      std::min<long long>(kPolishEvaluations, (long long)optimizer.population * optimizer.generations));
  std::vector<std::vector<double>> seeds;
  for (const double delay : kSeedDelays) seeds.push_back(problem.variables_of(sequential.shape, delay));
  for (std::vector<double>& x : notch_seeds(polar, leg, problem, sequential.shape))
    seeds.push_back(std::move(x));
  if (known) {
    seeds.push_back(problem.variables_of(known->shape, known->shape.turn_delay));
    seeds.back()[kDimension - 1] = known->shape.height_delay;  // and the height its own delay
  }
  const std::vector<SearchResult> found = population_bests(problem.search(), optimizer, seeds, polish);
  std::vector<Candidate> verified;
  for (std::size_t i = 0; i < found.size(); ++i) {
    evaluations += found[i].evaluations;
    // Populations that ended on the same point are verified once.
    const auto same = [&](const SearchResult& f) { return f.x == found[i].x; };
    if (std::none_of(found.begin(), found.begin() + std::ptrdiff_t(i), same)) {
      Candidate c{problem.scaled(found[i].x), true, {}};
      c.run = verify("designed", cell, leg, travel_of(cell, leg, c), exact);
      verified.push_back(std::move(c));
    }
  }
  if (known) verified.push_back(*known);  // last: the search's equals come first
  return chosen(std::move(verified), sequential);
}

// What a polar planner gives on the cell's arm: the design for its polar equivalent, run uniformly
// slower until every motor limit holds, verified on the arm (docs/cell-spec.md, "Kinematics").
struct ScaledPolar {
  Candidate candidate;
  double factor = 1.0;
};

ScaledPolar scaled_polar(const Cell& cell, const Cell& polar, const TransferLeg& leg,
                         const OptimizerOptions& o, const ArmDynamics& exact, long long& evaluations) {
  const ArmDynamics polar_arm = exact_arm(polar, leg);
  const Candidate sequential = sequential_candidate(polar, polar, leg, o, polar_arm, evaluations);
  ScaledPolar out{designed_candidate(polar, polar, leg, o, polar_arm, sequential, nullptr, evaluations), 1.0};
  out.factor = std::max(1.0, motor_time_scale(Path(travel_of(polar, leg, out.candidate)), cell));
  out.candidate.shape = slowed(out.candidate.shape, out.factor);
  out.candidate.run = verify("scaled polar", cell, leg, travel_of(cell, leg, out.candidate), exact);
  return out;
}

}  // namespace

std::vector<double> notch_ramps(const Cell& cell, double radius) {
  std::vector<double> out;
  for (const ArmModeSpec& m : cell.arm.modes) {
    if (m.driven_by != Direction::kRadial) continue;
    const double period = 1.0 / m.frequency.at(radius);
    for (int n = 1; n <= kNotchPeriods; ++n) out.push_back(n * period);
  }
  return out;
}

double notch_jerk_share(const MotionLimits& drive, double deceleration_share, double ramp) {
  const double ramp_jerk = drive.deceleration * deceleration_share / ramp;
  return std::clamp(ramp_jerk / drive.decel_jerk, kLeastShare, 1.0);
}

MotionLimits shares_of(const MotionLimits& drive, const double* x) {
  return {drive.velocity * x[0], drive.acceleration * x[1], drive.deceleration * x[2], drive.jerk * x[3],
          drive.decel_jerk * x[4]};
}

MotionLimits stroke_limits(const Cell& cell, const TransferLeg& leg) {
  return vertical_limits(cell, leg.z_clear, leg.z_final);
}

// θ alone at radius r with the wafer: the fastest slip-safe time-optimal turn is itself a design.
MotionLimits turn_limits(const Cell& cell, const TransferLeg& leg, double r, const OptimizerOptions& o,
                         long long& evaluations) {
  MoveDesignSpec spec;
  spec.start = leg.start;
  spec.start[Axis::kR] = r;
  spec.target = spec.start;
  spec.target[Axis::kTheta] = leg.theta_target;
  spec.wafer = cell.wafer;
  spec.drive[Axis::kTheta] = cell.limits[Axis::kTheta];
  spec.optimizer = o;
  const MoveDesign d = design_move(spec);
  evaluations += d.evaluations;
  return *d.best.axes[Axis::kTheta]->limits;
}

// The sequential transfer's segments: each alone, time-optimal at its slip-safe limits when loaded
// (at the drive limits when empty).
TransferShape sequential_shape(const Cell& cell, const TransferLeg& leg, const OptimizerOptions& o,
                               long long& evaluations) {
  TransferShape s;
  s.retract_radius = std::max(cell.home_radius, leg.deepest_clearance);
  const bool turns = leg.theta_target != leg.start[Axis::kTheta];
  auto& l = s.limits;
  l[std::size_t(TravelSegment::kRetract)] =
      leg.loaded ? radial_slip_limits(cell.limits[Axis::kR], cell.wafer) : cell.limits[Axis::kR];
  l[std::size_t(TravelSegment::kExtend)] = l[std::size_t(TravelSegment::kRetract)];
  l[std::size_t(TravelSegment::kTurn)] = leg.loaded && turns
                                             ? turn_limits(cell, leg, s.retract_radius, o, evaluations)
                                             : cell.limits[Axis::kTheta];
  l[std::size_t(TravelSegment::kHeight)] =
      leg.loaded ? vertical_limits(cell, leg.start[Axis::kZ], leg.z_clear) : cell.limits[Axis::kZ];
  return s;
}

// The settling after `end` of a travel on an arm: noise-free, or none within the window.
ArmRun settle(const PathSpec& travel, const ArmDynamics& arm, bool keep) {
  return simulate_arm(Path(travel), arm, travel_end(travel), keep);
}

// The search simulates this long after the travel, until the servo has caught up with its command
// (that many of its time constants), and bounds the rest by the modes' free decay.
constexpr double kServoTimeConstants = 15.0;
constexpr double kIdealServoTail = 0.01;  // [s]

double servo_tail(const ServoModel& s) {
  if (s.kind == ServoModel::Kind::kIdeal) return kIdealServoTail;
  return kServoTimeConstants * (1.0 / s.position_gain + s.motor_time_constant);
}

// The search rate: kSearchRate, raised for stiff modes (ten steps a period at least), never above
// the cell's own.
constexpr double kStepsPerPeriod = 10.0;

double search_rate(const Cell& cell) {
  double highest = 0.0;
  for (const ArmModeSpec& m : cell.arm.modes) highest = std::max(highest, m.frequency.highest());
  return std::min(cell.arm.rate, std::max(kSearchRate, kStepsPerPeriod * highest));
}

ArmDynamics exact_arm(const Cell& cell, const TransferLeg& leg) {
  return ArmDynamics(cell.arm, cell.arm.rate, FrequencyModel::kPerStep, cell.home_radius,
                     std::max(leg.from.radius, leg.to.radius), cell.kinematics);
}

double scored_settling(const ArmRun& run, const Cell& cell) {
  if (run.settling_time) return *run.settling_time;
  return cell.arm.settling.window *
         (1.0 + kUnsettledWeight * run.residual_magnitude / cell.arm.settling.band);
}

PathSpec travel_of(const TransferRun& run, const TransferLeg& leg) {
  PathSpec travel = run.path;
  if (leg.has_stroke()) travel.axes[Axis::kZ].pop_back();
  return travel;
}

ArmRun with_arm_timeseries(const Cell& cell, const TransferLeg& leg, const TransferRun& run) {
  return settle(travel_of(run, leg), exact_arm(cell, leg), true);
}

TransferRun sequential_transfer(const Cell& cell, const TransferLeg& leg, const OptimizerOptions& optimizer) {
  long long evaluations = 0;
  return sequential_candidate(cell, polar_equivalent(cell), leg, optimizer, exact_arm(cell, leg), evaluations)
      .run;
}

TransferDesign design_transfer(const Cell& cell, const TransferLeg& leg, const OptimizerOptions& optimizer) {
  const auto started = std::chrono::steady_clock::now();
  optimizer.validate();
  TransferDesign out;
  out.leg = leg;
  const Cell polar = polar_equivalent(cell);
  const ArmDynamics exact = exact_arm(cell, leg);
  const Candidate sequential = sequential_candidate(cell, polar, leg, optimizer, exact, out.evaluations);
  out.sequential = sequential.run;
  // On a linkage, the scaled polar transfer first: it runs on the arm as it is, so the search starts
  // from it too, and where the search finds nothing faster it is the design.
  std::optional<ScaledPolar> reference;
  if (!cell.kinematics.polar()) {
    reference = scaled_polar(cell, polar, leg, optimizer, exact, out.evaluations);
    out.scaled_polar = ScaledPolarReference{reference->candidate.run, reference->factor};
  }
  Candidate designed = designed_candidate(cell, polar, leg, optimizer, exact, sequential,
                                          reference ? &reference->candidate : nullptr, out.evaluations);
  out.designed = std::move(designed.run);
  if (!cell.kinematics.polar())
    out.path_lower_bound = path_lower_bound(Path(travel_of(out.designed, leg)), cell, leg.loaded);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
