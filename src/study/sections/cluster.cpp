// Section 8's third part (beyond the paper): a cluster tool's route in the single-blade backward
// sequence and the dual-blade swap sequence, and a lot in each.
#include <cmath>

#include "../study_sections.hpp"

namespace takt::study {
namespace {

std::string sequence_name(Sequence s) {
  return std::string(name_of(kSequenceNames, s));
}

// A figure of each sequence's lot (none where the sequence is unavailable).
template <class Figure>
std::vector<TableCell> row_of(const std::string& name, const ClusterStudy& k, Figure&& figure) {
  std::vector<TableCell> row{name};
  for (const ClusterSequence& s : k.sequences) row.push_back(s.lot ? figure(*s.lot) : TableCell{});
  return row;
}

ReportTable sequences_table(const ClusterStudy& k) {
  std::string why;
  for (const ClusterSequence& s : k.sequences) {
    if (!s.lot)
      why += " The " + sequence_name(s.sequence) + " sequence is unavailable: " + s.unavailable + ".";
  }
  ReportTable t{
      .id = "cluster",
      .title = "The cluster tool's route, one blade backward and two blades swapping, and a lot of " +
               std::to_string(k.spec->wafers),
      .note =
          "Backward: the pull sequence of one blade, empty from each place to the next pick. "
          "Swap: at every step the empty blade picks and the other places the wafer it brings. "
          "The steady cycle is scheduled exactly (every process, valve and residency limit); "
          "the lot runs from an empty tool until its last wafer is back." +
          why};
  t.columns = {"figure", "backward", "swap"};
  t.headings = {"figure", "one blade, backward", "two blades, swap"};
  using L = const LotResult&;
  t.add_row(row_of("steady wafers per hour", k, [](L l) { return TableCell{l.steady.wafers_per_hour}; }));
  t.add_row(row_of("cycle time [s]", k, [](L l) { return TableCell{l.steady.cycle_time}; }));
  t.add_row(row_of("the robot's own time a wafer [s]", k,
                   [](L l) { return TableCell{l.steady.robot_cycle_time}; }));
  t.add_row(row_of("bottleneck", k, [](L l) { return TableCell{l.steady.bottleneck}; }));
  t.add_row(row_of("what residency limits cost the period [s]", k,
                   [](L l) { return TableCell{l.steady.residency_cost}; }));
  t.add_row(row_of("lot: makespan [s]", k, [](L l) { return TableCell{l.makespan}; }));
  t.add_row(row_of("lot: wafers per hour", k, [](L l) { return TableCell{l.wafers_per_hour}; }));
  t.add_row(row_of("lot: the first wafer back [s]", k, [](L l) { return TableCell{l.first_wafer_out}; }));
  return t;
}

ReportTable swaps_table(const LotResult& swap) {
  ReportTable t{.id = "cluster-swaps",
                .title = "The swaps of the swap sequence, designed and sequential",
                .note =
                    "Sequential: the picking blade in, settled, lifting and out, then the placing "
                    "blade in, settled, lowering and out, each segment alone at its slip-safe limits. "
                    "Designed: overlapped within the keep-out rules, one blade inside the station at a "
                    "time, both wafers slip-safe."};
  t.columns = {"station",        "picking_blade",     "sequential_time",  "swap_time",
               "saving_percent", "min_slip_margin_A", "min_slip_margin_B"};
  t.headings = {"station",
                "picking blade",
                "sequential [s]",
                "designed [s]",
                "saving [%]",
                "min slip margin, picking blade",
                "min slip margin, placing blade"};
  for (const CycleLeg& leg : swap.steady.legs) {
    if (leg.kind != "swap" || !leg.swap) continue;
    const SwapDesign& d = *leg.swap;
    const std::optional<double> sequential =
        d.sequential.not_settled ? std::nullopt : std::optional(d.sequential.swap_time);
    t.add_row(
        {leg.leg.from.name, leg.blade, cell(sequential), d.designed.swap_time,
         cell(sequential ? std::optional(saving_percent(d.designed.swap_time, *sequential)) : std::nullopt),
         d.designed.min_slip_margin[0], d.designed.min_slip_margin[1]});
  }
  return t;
}

}  // namespace

void add_cluster(ReportSection& s, const CellStudy& c) {
  if (!c.cluster) return;
  const ClusterStudy& k = *c.cluster;
  s.paragraphs.push_back(html_paragraph(
      "The cluster tools fabs buy serve a route of chambers with a dual-blade robot: it arrives carrying "
      "the next wafer, picks the processed one with its empty blade and places the new one with the other, "
      "so a chamber stands empty only for the swap. Parallel chambers share a slow step, a processed wafer "
      "must leave some within a residency limit, and a fab plans by the lot (docs/cell-spec.md, "
      "\"Cycle\" and \"Lot\"). The shorter lot here: the " +
      sequence_name(*k.faster) + " sequence."));
  s.tables.push_back(sequences_table(k));
  if (const std::optional<LotResult>& swap = k.sequences[1].lot) s.tables.push_back(swaps_table(*swap));
}

}  // namespace takt::study
