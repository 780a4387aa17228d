#include "study_output.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "takt/report/result_json.hpp"
#include "takt/report/table.hpp"
#include "takt/version.hpp"

namespace takt::study {
namespace {

using Json = nlohmann::ordered_json;

Json candidate_json(const Candidate& c) {
  return {{"profile", c.name},
          {"origin", to_string(c.origin)},
          {"travel_time", c.metrics.travel_time},
          {"settling_time", optional_json(c.sim.settling_time)},
          {"move_and_settle", optional_json(c.sim.move_and_settle())},
          {"slip_margin", c.slip_factor},
          {"peak_acceleration", c.metrics.peak_acceleration},
          {"peak_deceleration", c.metrics.peak_deceleration},
          {"peak_jerk", std::isfinite(c.metrics.peak_jerk) ? Json(c.metrics.peak_jerk) : Json(nullptr)}};
}

Json move_json(const StudySpec& spec, const MoveStudy& m) {
  Json move{{"name", m.move->name}, {"unit", m.move->unit()}, {"rotary", m.move->rotary()}};
  move["recommended"] = m.recommended ? candidate_json(m.candidates[*m.recommended]) : Json(nullptr);
  move["required_safety_factor"] = spec.safety_factor;
  move["acceleration_limit"] = m.limits.safe.acceleration;
  move["deceleration_limit"] = m.limits.safe.deceleration;
  move["candidates"] = Json::array();
  for (const auto& c : m.candidates) {
    Json j = candidate_json(c);
    j["verdict"] = verdict_text(c.verdict);
    move["candidates"].push_back(j);
  }
  return move;
}

// The route on [cell.linkage]'s arm: its cycle, each leg beside its scaled polar reference, and the
// cell's own cycle held against its motors.
Json linkage_json(const LinkageStudy& l) {
  const CycleResult& r = l.cycle;
  Json out{{"kind", to_string(l.spec->cell.kinematics.kind())},
           {"robot_cycle_time", r.robot_cycle_time},
           {"cycle_time", r.cycle_time},
           {"bottleneck", r.bottleneck},
           {"wafers_per_hour", r.wafers_per_hour},
           {"own_cycle_motor_limit_ratio", optional_json(l.polar_cycle_ratio)}};
  out["legs"] = Json::array();
  for (const CycleLeg& leg : r.legs) {
    const std::optional<double> reference =
        leg.scaled_polar ? leg.scaled_polar->run.settled_time() : std::optional<double>();
    out["legs"].push_back(
        {{"from", leg.leg.from.name},
         {"to", leg.leg.to.name},
         {"loaded", leg.leg.loaded},
         {"transfer_time", leg.designed.transfer_time},
         {"travel_time", leg.designed.travel_time},
         {"scaled_polar_time", optional_json(reference)},
         {"path_lower_bound", leg.path_lower_bound ? Json(leg.path_lower_bound->time) : Json()},
         {"motor_limit_ratio", leg.designed.motors ? Json(leg.designed.motors->worst_ratio()) : Json()}});
  }
  return out;
}

// The cluster tool: each sequence's steady cycle and lot, or why it is unavailable, and the sequence
// of the shorter lot.
Json cluster_json(const ClusterStudy& k) {
  Json out{{"route", k.spec->route}, {"wafers", k.spec->wafers}};
  out["sequences"] = Json::object();
  for (const ClusterSequence& s : k.sequences) {
    const std::string name(name_of(kSequenceNames, s.sequence));
    if (!s.lot) {
      out["sequences"][name] = {{"unavailable", s.unavailable}};
      continue;
    }
    const LotResult& l = *s.lot;
    out["sequences"][name] = {{"cycle_time", l.steady.cycle_time},
                              {"wafers_per_hour", l.steady.wafers_per_hour},
                              {"robot_cycle_time", l.steady.robot_cycle_time},
                              {"bottleneck", l.steady.bottleneck},
                              {"residency_cost", l.steady.residency_cost},
                              {"makespan", l.makespan},
                              {"lot_wafers_per_hour", l.wafers_per_hour},
                              {"first_wafer_out", l.first_wafer_out}};
  }
  out["faster"] = name_of(kSequenceNames, *k.faster);
  return out;
}

Json cell_json(const CellStudy& c) {
  const CycleResult& r = c.cycle;
  Json out{{"route", r.route},
           {"robot_cycle_time", r.robot_cycle_time},
           {"sequential_robot_cycle_time", optional_json(r.sequential_robot_cycle_time)},
           {"cycle_time", r.cycle_time},
           {"bottleneck", r.bottleneck},
           {"wafers_per_hour", r.wafers_per_hour}};
  out["legs"] = Json::array();
  for (const CycleLeg& leg : r.legs) {
    out["legs"].push_back({{"from", leg.leg.from.name},
                           {"to", leg.leg.to.name},
                           {"loaded", leg.leg.loaded},
                           {"transfer_time", leg.designed.transfer_time},
                           {"sequential_time", optional_json(leg.sequential.settled_time())}});
  }
  if (c.linkage) out["linkage"] = linkage_json(*c.linkage);
  if (c.cluster) out["cluster"] = cluster_json(*c.cluster);
  return out;
}

}  // namespace

std::string summary_json(const StudySpec& spec, const std::vector<MoveStudy>& moves,
                         const std::optional<CellStudy>& cell, double wall_time) {
  Json summary;
  summary["title"] = spec.title;
  summary["moves"] = Json::array();
  for (const MoveStudy& m : moves) summary["moves"].push_back(move_json(spec, m));
  if (cell) summary["cell"] = cell_json(*cell);
  summary["seed"] = spec.optimizer.seed;
  summary["wall_time"] = wall_time;
  summary["takt_version"] = version();
  return summary.dump(2) + "\n";
}

std::string summary_text(const std::vector<MoveStudy>& moves, const std::optional<CellStudy>& cell) {
  std::string text;
  for (const MoveStudy& m : moves) {
    text += m.move->name + ": ";
    if (!m.recommended) {
      text += "no profile settles within the window and keeps the wafer from slipping\n";
      continue;
    }
    const Candidate& c = m.candidates[*m.recommended];
    text += c.name + " (travel " + format_significant(c.metrics.travel_time, 5) + " s, settling " +
            format_significant(*c.sim.settling_time * 1000.0, 4) + " ms, move-and-settle " +
            format_significant(*c.sim.move_and_settle(), 5) + " s, slip margin " +
            format_significant(c.slip_factor, 4) + ")\n";
  }
  if (cell) {
    const CycleResult& r = cell->cycle;
    std::string route;
    for (const std::string& s : r.route) route += (route.empty() ? "" : ",") + s;
    text += "cell: route " + route + ", " + format_significant(r.wafers_per_hour, 4) +
            " wafers per hour (robot cycle " + format_significant(r.robot_cycle_time, 4) + " s, sequential " +
            (r.sequential_robot_cycle_time ? format_significant(*r.sequential_robot_cycle_time, 4) + " s"
                                           : std::string("not settled")) +
            "; bottleneck " + r.bottleneck + ")\n";
    if (const std::optional<LinkageStudy>& l = cell->linkage)
      text += "cell on the " + std::string(to_string(l->spec->cell.kinematics.kind())) +
              " arm: " + format_significant(l->cycle.wafers_per_hour, 4) + " wafers per hour (robot cycle " +
              format_significant(l->cycle.robot_cycle_time, 4) +
              " s; the cell's own cycle would ask its motors " +
              (l->polar_cycle_ratio ? format_significant(*l->polar_cycle_ratio, 3) + " × their limits"
                                    : std::string("for what they cannot reach")) +
              ")\n";
    if (const std::optional<ClusterStudy>& k = cell->cluster) {
      text += "cluster tool, a lot of " + std::to_string(k->spec->wafers) + ":";
      for (const ClusterSequence& q : k->sequences) {
        text += std::string(q.sequence == Sequence::kSwap ? ";" : "") + " " +
                std::string(name_of(kSequenceNames, q.sequence)) + " ";
        text += q.lot ? format_significant(q.lot->steady.wafers_per_hour, 4) + " wafers per hour steady, " +
                            format_significant(q.lot->makespan, 4) + " s a lot"
                      : std::string("unavailable");
      }
      text += " (the shorter lot: " + std::string(name_of(kSequenceNames, *k->faster)) + ")\n";
    }
  }
  return text;
}

}  // namespace takt::study
