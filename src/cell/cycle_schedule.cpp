#include "cycle_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include "takt/cell/periodic_schedule.hpp"
#include "takt/error.hpp"

namespace takt {
namespace {

// The closed form's period stands when the schedule's agrees with it to this, relatively.
constexpr double kFormulaAgreement = 1e-9;
// The least residency limit a schedule keeps is found to this [s].
constexpr double kWaitResolution = 1e-6;
// Longer waits than this are not looked for when no residency limit can be kept [s].
constexpr double kLongestWaitSought = 1e6;

// A point in time: leg `leg`'s start + offset, `shift` periods after the period described.
struct Instant {
  std::size_t leg = 0;
  int shift = 0;
  double offset = 0.0;
};

// One wafer's stay at a chamber: placed by one loaded leg, picked by the next loaded leg from it; the
// robot then works until the next place into it.
struct ChamberUse {
  const Station* station = nullptr;
  std::size_t step = 0;   // its route entry
  Instant placed;         // the place leg's end
  Instant picked;         // the pick leg's start (the empty leg before it lifts the wafer)
  Instant leaves;         // the blade out of the clearance after the place (a valved chamber)
  Instant enters;         // the blade in again for the pick (a valved chamber)
  std::size_t wafer = 0;  // the place leg, which carries the wafer
  double robot_work = 0.0;
  double exchange = 0.0;  // from the pick to the next place
};

// The legs the robot runs, in order: a period that repeats, or a lot run once.
struct PeriodLegs {
  const std::vector<CycleLeg>& legs;
  std::vector<ClearanceCrossings> crossings;
  bool periodic = true;

  PeriodLegs(const std::vector<CycleLeg>& run, double rate, bool repeats) : legs(run), periodic(repeats) {
    for (const CycleLeg& leg : legs)
      crossings.push_back(clearance_crossings(Path(leg.designed.path), leg.leg, rate));
  }
  [[nodiscard]] std::size_t size() const { return legs.size(); }
  [[nodiscard]] double duration(std::size_t a) const { return legs[a].designed.transfer_time; }
  // Is there a leg `steps` after (or before) leg a? Always, in a period.
  [[nodiscard]] bool has(std::size_t a, int steps) const {
    const std::ptrdiff_t b = std::ptrdiff_t(a) + steps;
    return periodic || (b >= 0 && b < std::ptrdiff_t(size()));
  }
  // The leg `steps` after (or before) leg a, as an instant at its start.
  [[nodiscard]] Instant from(std::size_t a, int steps) const {
    const auto n = std::ptrdiff_t(size());
    const std::ptrdiff_t b = std::ptrdiff_t(a) + steps;
    const std::ptrdiff_t wrapped = ((b % n) + n) % n;
    return {std::size_t(wrapped), int((b - wrapped) / n), 0.0};
  }
  // The robot's time from instant x to the later instant y.
  [[nodiscard]] double between(const Instant& x, const Instant& y) const {
    double t = -x.offset;
    for (std::ptrdiff_t a = std::ptrdiff_t(x.leg);
         a < std::ptrdiff_t(y.leg) + (y.shift - x.shift) * std::ptrdiff_t(size()); ++a)
      t += duration(std::size_t(a) % size());
    return t + y.offset;
  }
};

// The route entry of the station of that name (the first, on a route that closes) and the cell's
// own station.
std::pair<std::size_t, const Station*> step_of(const RouteSteps& route, const std::string& name) {
  for (std::size_t i = 0; i < route.chambers.size(); ++i) {
    for (const Station* s : route.chambers[i]) {
      if (s->name == name) return {i, s};
    }
  }
  throw std::logic_error("cycle: station '" + name + "' serves no step of the route");
}

// The robot's time from a use's pick to the next place into its chamber (to its blade's exit after
// that place, and the valve's strokes, at a valved chamber).
void robot_work(const PeriodLegs& p, const Instant& pick, const Instant& refill, ChamberUse& u) {
  const Instant refilled{refill.leg, pick.shift + refill.shift, p.duration(refill.leg)};
  u.exchange = p.between(u.picked, refilled);
  if (u.station->valve_time > 0.0) {
    if (!p.has(refill.leg, 1)) return;
    Instant out_again = p.from(refill.leg, 1);
    out_again.shift += refilled.shift;
    out_again.offset = p.crossings[out_again.leg].leaves_from.value_or(0.0);
    u.robot_work = p.between(u.enters, out_again) + 2.0 * u.station->valve_time;
  } else {
    u.robot_work = u.exchange;
  }
}

// The next leg of that kind after leg `after` that matches, as an instant at its start.
template <class Matches>
std::optional<Instant> next_of_kind(const PeriodLegs& p, std::size_t after, std::string_view kind,
                                    Matches&& matches) {
  const std::size_t n = p.size();
  for (std::size_t d = 1; d <= n && p.has(after, int(d)); ++d) {
    const std::size_t a = (after + d) % n;
    if (p.legs[a].kind == kind && matches(p.legs[a])) return Instant{a, int((after + d) / n), 0.0};
  }
  return std::nullopt;
}

// A swap's stay at its chamber: placed by the swap's placing blade, picked by the next swap there
// that picks, whose picking blade enters (a valve open by then) and whose placing blade leaves at its
// end.
std::optional<ChamberUse> swap_use(const RouteSteps& route, const PeriodLegs& p, std::size_t a) {
  const std::string& here = p.legs[a].leg.from.name;
  const std::optional<Instant> next = next_of_kind(
      p, a, "swap", [&](const CycleLeg& l) { return l.leg.from.name == here && l.half != SwapHalf::kPlace; });
  if (!next) return std::nullopt;
  const auto placed_at = [&](std::size_t leg) { return p.legs[leg].swap->designed.carried[1].second; };
  const auto enters_at = [&](std::size_t leg) { return p.legs[leg].swap->designed.a_enters; };
  ChamberUse u;
  u.wafer = a;
  std::tie(u.step, u.station) = step_of(route, here);
  u.placed = {a, 0, placed_at(a)};
  u.leaves = {a, 0, p.duration(a)};
  u.picked = *next;
  u.enters = {next->leg, next->shift, enters_at(next->leg)};
  u.exchange = placed_at(next->leg);
  u.robot_work = u.station->valve_time > 0.0
                     ? p.duration(next->leg) - enters_at(next->leg) + 2.0 * u.station->valve_time
                     : u.exchange;
  return u;
}

// Every stay at every chamber in the period: each place paired with the next pick from the chamber,
// and that pick with the next place into it.
std::vector<ChamberUse> chamber_uses(const RouteSteps& route, const PeriodLegs& p) {
  std::vector<ChamberUse> out;
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a) {
    const TransferLeg& place = p.legs[a].leg;
    if (p.legs[a].kind == "swap") {
      if (p.legs[a].half == SwapHalf::kPick) continue;  // it places nothing
      if (const std::optional<ChamberUse> u = swap_use(route, p, a)) out.push_back(*u);
      continue;
    }
    if (p.legs[a].kind != "loaded") continue;
    const auto from_here = [&](const CycleLeg& l) { return l.leg.from.name == place.to.name; };
    const auto into_here = [&](const CycleLeg& l) { return l.leg.to.name == place.to.name; };
    const std::optional<Instant> pick = next_of_kind(p, a, "loaded", from_here);
    if (!pick) continue;
    const std::optional<Instant> refill = next_of_kind(p, pick->leg, "loaded", into_here);
    ChamberUse u;
    u.wafer = a;
    std::tie(u.step, u.station) = step_of(route, place.to.name);
    u.placed = {a, 0, p.duration(a)};
    u.picked = *pick;
    u.leaves = p.from(a, 1);
    u.leaves.offset = p.crossings[u.leaves.leg].leaves_from.value_or(0.0);
    u.enters = p.from(pick->leg, -1);
    u.enters.shift += pick->shift;
    u.enters.offset = p.crossings[u.enters.leg].enters_to.value_or(0.0);
    if (refill) robot_work(p, *pick, *refill, u);
    out.push_back(u);
  }
  return out;
}

// later ≥ earlier + gap, as a rule between leg starts.
void at_least(std::vector<Precedence>& rules, const Instant& earlier, const Instant& later, double gap) {
  rules.push_back({earlier.leg, later.leg, earlier.offset + gap - later.offset, later.shift - earlier.shift});
}

// The robot runs its legs in order, and lifts no wafer before it carries it away at once (a swap
// carries its wafer away within itself; the carry after it may wait).
std::vector<Precedence> robot_rules(const PeriodLegs& p) {
  std::vector<Precedence> rules;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.has(a, 1)) at_least(rules, {a, 0, 0.0}, p.from(a, 1), p.duration(a));
    if (p.legs[a].kind != "loaded" || !p.has(a, -1)) continue;
    Instant lifted = p.from(a, -1);
    lifted.offset = p.duration(lifted.leg);
    at_least(rules, {a, 0, 0.0}, lifted, 0.0);
  }
  return rules;
}

// When the chamber starts processing a use's wafer: at its place, or once its valve has shut.
Instant process_start(const ChamberUse& u) {
  if (u.station->valve_time <= 0.0) return u.placed;
  Instant s = u.leaves;
  s.offset += u.station->valve_time;
  return s;
}

// The wafer is processed before it is picked (before the blade enters, with the valve open again).
void process_rules(const ChamberUse& u, std::vector<Precedence>& rules) {
  const double v = u.station->valve_time;
  if (v > 0.0) {
    at_least(rules, process_start(u), u.enters, u.station->process_time + v);
  } else {
    at_least(rules, u.placed, u.picked, u.station->process_time);
  }
}

// The processed wafer is picked within the limit: pick ≤ process end + limit.
void residency_rule(const ChamberUse& u, double limit, std::vector<Precedence>& rules) {
  at_least(rules, u.picked, process_start(u), -(u.station->process_time + limit));
}

// A step between the route's first and last holds a wafer from its place to its pick (the first
// gives wafers, the last takes them).
bool holds_wafers(const RouteSteps& route, std::size_t step) {
  return step > 0 && step + 1 < route.names.size();
}

struct Rules {
  std::vector<Precedence> without_residency;
  std::vector<Precedence> all;
  std::vector<const Station*> limited;  // the station of each residency rule, after the others
};

Rules period_rules(const RouteSteps& route, const PeriodLegs& p, const std::vector<ChamberUse>& uses,
                   const Station* unlimited = nullptr) {
  Rules r;
  r.without_residency = robot_rules(p);
  for (const ChamberUse& u : uses) process_rules(u, r.without_residency);
  r.all = r.without_residency;
  for (const ChamberUse& u : uses) {
    if (!holds_wafers(route, u.step) || !u.station->max_wait || u.station == unlimited) continue;
    residency_rule(u, *u.station->max_wait, r.all);
    r.limited.push_back(u.station);
  }
  return r;
}

double robot_time(const PeriodLegs& p) {
  double t = 0.0;
  for (std::size_t a = 0; a < p.size(); ++a) t += p.duration(a);
  return t;
}

// The least residency limit of station s a schedule keeps, no other limit kept; none when even
// kLongestWaitSought is not enough.
std::optional<double> shortest_wait_possible(const RouteSteps& route, const PeriodLegs& p,
                                             const std::vector<ChamberUse>& uses, const Station* s) {
  const auto keeps = [&](double limit) {
    Rules r = period_rules(route, p, uses);
    for (const ChamberUse& u : uses) {
      if (u.station == s) residency_rule(u, limit, r.without_residency);
    }
    return solve_periodic_schedule(p.size(), r.without_residency, robot_time(p)).feasible;
  };
  double lo = *s->max_wait, hi = std::max(1.0, 2.0 * lo);
  while (!keeps(hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > kLongestWaitSought) return std::nullopt;
  }
  while (hi - lo > kWaitResolution) {
    const double mid = 0.5 * (lo + hi);
    (keeps(mid) ? hi : lo) = mid;
  }
  return hi;
}

[[noreturn]] void no_schedule_keeps(const RouteSteps& route, const PeriodLegs& p,
                                    const std::vector<ChamberUse>& uses, const Rules& rules,
                                    const PeriodicSchedule& failed) {
  const Station* s = rules.limited.front();
  for (const std::size_t i : failed.conflict) {
    if (i >= rules.without_residency.size()) s = rules.limited[i - rules.without_residency.size()];
  }
  const std::optional<double> shortest = shortest_wait_possible(route, p, uses, s);
  const std::string least =
      shortest ? format_number(std::round(*shortest / kWaitResolution) * kWaitResolution) + " s"
               : "longer than " + format_number(kLongestWaitSought) + " s";
  throw InputError(route.field_of(*s) + ".max_wait = " + format_number(*s->max_wait) +
                   " s is kept by no schedule of the sequence: processed wafers wait at '" + s->name + "' " +
                   least + " at the least");
}

// Today's closed form: exchange and workload of every chamber, the bottleneck and its period.
double closed_form(const RouteSteps& route, const std::vector<ChamberUse>& uses, CycleResult& out) {
  double worst = 0.0;
  out.bottleneck = "robot";
  for (std::size_t i = 0; i < route.steps(); ++i) {
    StepLoad step{route.names[i], {}, route.chambers[i].front()->process_time, {}, {}};
    for (const Station* s : route.chambers[i]) {
      step.stations.push_back(s->name);
      // A chamber's stays in the period follow one another: its work is their mean (the blades of a
      // swap sequence take turns at it), the step's its busiest chamber's.
      std::optional<double> exchange;
      double work = 0.0;
      int stays = 0;
      for (const ChamberUse& u : uses) {
        if (u.station != s) continue;
        exchange = std::max(exchange.value_or(0.0), u.exchange);
        work += u.robot_work;
        ++stays;
      }
      if (stays > 0) step.robot_work = std::max(step.robot_work.value_or(0.0), work / stays);
      if (exchange) out.exchange.push_back({s->name, *exchange, s->process_time});
    }
    if (step.robot_work) {
      step.workload = (step.process_time + *step.robot_work) / double(route.chambers[i].size());
      if (*step.workload > out.robot_cycle_time && *step.workload > worst) {
        worst = *step.workload;
        out.bottleneck = step.step;
      }
    }
    out.steps.push_back(std::move(step));
  }
  return std::max(out.robot_cycle_time, worst);
}

// Splits [start, end) at the period's ends, into [0, period).
void add_activity(std::vector<GanttActivity>& gantt, GanttActivity a, double period) {
  if (a.end - a.start <= kScheduleTolerance) return;
  if (!std::isfinite(period)) {  // a lot: its times as they are
    gantt.push_back(a);
    return;
  }
  const double turns = std::floor(a.start / period);
  a.start -= turns * period;
  a.end -= turns * period;
  if (a.end <= period + kScheduleTolerance) {
    a.end = std::min(a.end, period);
    gantt.push_back(a);
    return;
  }
  GanttActivity rest = a;
  a.end = period;
  rest.start = 0.0;
  rest.end -= period;
  gantt.push_back(a);
  gantt.push_back(rest);
}

// The schedule's time of an instant; a lot's has no period (its activities are not split).
struct Timing {
  const PeriodicSchedule& schedule;
  bool periodic = true;
  [[nodiscard]] double at(const Instant& x) const {
    return schedule.times[x.leg] + x.shift * schedule.period + x.offset;
  }
  [[nodiscard]] double period() const {
    return periodic ? schedule.period : std::numeric_limits<double>::infinity();
  }
};

// What the schedule's times give: the gantt's rows, the robot's waits, the residency at each chamber
// that holds wafers, and each wafer's longest wait (by its number).
struct Timelines {
  std::vector<GanttActivity> gantt;
  std::vector<RobotWait> robot_waits;
  std::vector<StationResidency> residency;
  bool residency_ok = true;
  std::map<int, double> longest_wait;
};

void robot_timeline(const PeriodLegs& p, const std::vector<PlannedLeg>& planned, const Timing& t,
                    int first_round, Timelines& out) {
  for (std::size_t a = 0; a < p.size(); ++a) {
    const double start = t.at({a, 0, 0.0}), end = start + p.duration(a);
    std::optional<int> wafer;
    if (planned[a].loaded) wafer = planned[a].wafer_round - first_round + 1;
    add_activity(out.gantt, {"robot", start, end, p.legs[a].kind, wafer}, t.period());
    if (!p.has(a, 1)) continue;
    const double next = t.at(p.from(a, 1));
    if (next - end > kScheduleTolerance) {
      out.robot_waits.push_back({p.from(a, 1).leg, p.legs[p.from(a, 1).leg].leg.from.name, next - end});
      add_activity(out.gantt, {"robot", end, next, "wait", std::nullopt}, t.period());
    }
  }
}

void station_timelines(const RouteSteps& route, const std::vector<ChamberUse>& uses,
                       const std::vector<PlannedLeg>& planned, const Timing& t, int first_round,
                       Timelines& out) {
  for (std::size_t i = 0; i < route.names.size(); ++i) {
    if (!holds_wafers(route, i)) continue;
    for (const Station* s : route.chambers[i]) {
      StationResidency r{s->name, 0.0, s->max_wait};
      for (const ChamberUse& u : uses) {
        if (u.station != s) continue;
        const int wafer = planned[u.wafer].wafer_round - first_round + 1;
        const double start = t.at(process_start(u)), done = start + s->process_time;
        const double picked = t.at(u.picked);
        r.longest_wait = std::max(r.longest_wait, picked - done);
        out.longest_wait[wafer] = std::max(out.longest_wait[wafer], picked - done);
        add_activity(out.gantt, {s->name, start, done, "process", wafer}, t.period());
        add_activity(out.gantt, {s->name, done, picked, "wait", wafer}, t.period());
      }
      if (r.limit && r.longest_wait > *r.limit + kScheduleTolerance) out.residency_ok = false;
      out.residency.push_back(r);
    }
  }
}

int first_round_of(const std::vector<PlannedLeg>& planned) {
  int first = std::numeric_limits<int>::max();
  for (const PlannedLeg& l : planned) {
    if (l.loaded) first = std::min(first, l.wafer_round);
  }
  return first;
}

Timelines timelines(const RouteSteps& route, const PeriodLegs& p, const std::vector<ChamberUse>& uses,
                    const std::vector<PlannedLeg>& planned, const Timing& t) {
  Timelines out;
  const int first = first_round_of(planned);
  robot_timeline(p, planned, t, first, out);
  station_timelines(route, uses, planned, t, first, out);
  return out;
}

// Each wafer's run in a lot: from its lift at the route's first step to its last place (a transfer
// lifts at its start and places at its end; a swap at its blades' own times).
void lot_wafers(const PeriodLegs& p, const std::vector<PlannedLeg>& planned, const PeriodicSchedule& s,
                const std::map<int, double>& longest_wait, LotResult& out) {
  out.wafers.assign(std::size_t(out.lot_size), {});
  const auto lifted = [&](int w, double t) {
    LotWafer& x = out.wafers[std::size_t(w)];
    if (x.wafer == 0) x = {w + 1, t, t, longest_wait.count(w + 1) ? longest_wait.at(w + 1) : 0.0};
  };
  const auto placed = [&](int w, double t) { out.wafers[std::size_t(w)].end = t; };
  for (std::size_t a = 0; a < p.size(); ++a) {
    const double start = s.times[a];
    if (planned[a].kind == LegKind::kTransfer && planned[a].loaded) {
      lifted(planned[a].wafer_round, start);
      placed(planned[a].wafer_round, start + p.duration(a));
    } else if (planned[a].kind == LegKind::kSwap) {
      const SwapRun& run = p.legs[a].swap->designed;
      if (planned[a].picked) lifted(*planned[a].picked, start + run.carried[0].first);
      if (planned[a].half != SwapHalf::kPick) placed(planned[a].wafer_round, start + run.carried[1].second);
    }
  }
}

}  // namespace

void schedule_period(const RouteSteps& route, const std::vector<PlannedLeg>& planned, double rate,
                     CycleResult& out) {
  const PeriodLegs p(out.legs, rate, true);
  const std::vector<ChamberUse> uses = chamber_uses(route, p);
  const double formula = closed_form(route, uses, out);
  const Rules rules = period_rules(route, p, uses);
  const PeriodicSchedule free = solve_periodic_schedule(p.size(), rules.without_residency, robot_time(p));
  if (!free.feasible) throw std::logic_error("cycle: the period has no schedule without residency limits");
  PeriodicSchedule limited = free;
  if (!rules.limited.empty()) {
    limited = solve_periodic_schedule(p.size(), rules.all, free.period);
    if (!limited.feasible) no_schedule_keeps(route, p, uses, rules, limited);
  }
  const double rounds = double(out.wafers_per_period);
  const bool formula_holds = std::abs(free.period - rounds * formula) <= kFormulaAgreement * free.period;
  out.residency_cost = limited.period - free.period > kScheduleTolerance ? limited.period - free.period : 0.0;
  out.cycle_time = formula_holds && out.residency_cost == 0.0 ? formula : limited.period / rounds;
  out.period_time = out.cycle_time * rounds;
  Timelines t = timelines(route, p, uses, planned, Timing{limited, true});
  out.gantt = std::move(t.gantt);
  out.robot_waits = std::move(t.robot_waits);
  out.residency = std::move(t.residency);
  out.residency_ok = t.residency_ok;
}

void schedule_lot(const RouteSteps& route, const std::vector<PlannedLeg>& planned, double rate,
                  LotResult& out) {
  const PeriodLegs p(out.legs, rate, false);
  const std::vector<ChamberUse> uses = chamber_uses(route, p);
  const Rules rules = period_rules(route, p, uses);
  const PeriodicSchedule s = solve_periodic_schedule(p.size(), rules.all, 0.0);
  if (!s.feasible) no_schedule_keeps(route, p, uses, rules, s);
  Timelines t = timelines(route, p, uses, planned, Timing{s, false});
  out.gantt = std::move(t.gantt);
  out.residency = std::move(t.residency);
  out.residency_ok = t.residency_ok;
  lot_wafers(p, planned, s, t.longest_wait, out);
  // The lot ends as its last wafer is back (a swap's placing blade then still leaves the FOUP).
  out.makespan = 0.0;
  for (const LotWafer& w : out.wafers) out.makespan = std::max(out.makespan, w.end);
  out.first_wafer_out = out.wafers.front().end;
}

}  // namespace takt
