#include "takt/cell/periodic_schedule.hpp"

#include <optional>
#include <stdexcept>

namespace takt {
namespace {

// Each raise of the period is to a different cycle's ratio; far fewer cycles break a real schedule.
constexpr int kMostRaises = 100000;
constexpr std::ptrdiff_t kNoRule = -1;

// The longest paths from a source before every event (all times start at 0), at period P: the times
// and the rule that last raised each event; `raising` when a pass still raised an event after as
// many passes as there are events (a cycle breaks the rules).
struct Relaxation {
  std::vector<double> times;
  std::vector<std::ptrdiff_t> raised_by;
  bool raising = false;
};

Relaxation relax(std::size_t events, const std::vector<Precedence>& rules, double period) {
  Relaxation out{std::vector<double>(events, 0.0), std::vector<std::ptrdiff_t>(events, kNoRule), false};
  for (std::size_t pass = 0; pass <= events; ++pass) {
    bool raised = false;
    for (std::size_t i = 0; i < rules.size(); ++i) {
      const Precedence& r = rules[i];
      const double earliest = out.times[r.from] + r.lag - r.shift * period;
      if (earliest > out.times[r.to] + kScheduleTolerance) {
        out.times[r.to] = earliest;
        out.raised_by[r.to] = std::ptrdiff_t(i);
        raised = true;
      }
    }
    if (!raised) return out;
  }
  out.raising = true;
  return out;
}

// A cycle of the graph of the rules that last raised each event (one exists while raising goes on).
std::vector<std::size_t> raising_cycle(const Relaxation& r, const std::vector<Precedence>& rules) {
  const std::size_t n = r.times.size();
  std::vector<int> walk(n, -1);  // the start of the walk that first reached each event
  for (std::size_t start = 0; start < n; ++start) {
    std::size_t e = start;
    while (walk[e] < 0 && r.raised_by[e] != kNoRule) {
      walk[e] = int(start);
      e = rules[std::size_t(r.raised_by[e])].from;
    }
    if (walk[e] != int(start) || r.raised_by[e] == kNoRule) continue;
    std::vector<std::size_t> cycle;  // e lies on a cycle this walk closed
    std::size_t at = e;
    do {
      cycle.push_back(std::size_t(r.raised_by[at]));
      at = rules[cycle.back()].from;
    } while (at != e);
    return cycle;
  }
  throw std::logic_error("periodic schedule: the rules keep raising the times but close no cycle");
}

}  // namespace

PeriodicSchedule solve_periodic_schedule(std::size_t events, const std::vector<Precedence>& rules,
                                         double least_period) {
  PeriodicSchedule out;
  out.period = least_period;
  for (int raise = 0; raise < kMostRaises; ++raise) {
    Relaxation r = relax(events, rules, out.period);
    if (!r.raising) {
      out.feasible = true;
      const double origin = events > 0 ? r.times[0] : 0.0;
      for (double& t : r.times) t -= origin;
      out.times = std::move(r.times);
      return out;
    }
    const std::vector<std::size_t> cycle = raising_cycle(r, rules);
    double lag = 0.0;
    int shift = 0;
    for (const std::size_t i : cycle) {
      lag += rules[i].lag;
      shift += rules[i].shift;
    }
    if (shift <= 0) {
      out.conflict = cycle;
      return out;
    }
    const double ratio = lag / shift;
    out.period = ratio > out.period ? ratio : out.period + kScheduleTolerance / shift;
  }
  throw std::logic_error("periodic schedule: the least period was not found within the raises allowed");
}

}  // namespace takt
