// Step 8's cluster tool (beyond the paper): its route in the single-blade backward sequence and the
// dual-blade swap sequence, and a lot in each.
#include "../study_steps.hpp"
#include "takt/error.hpp"

namespace takt::study {

ClusterStudy study_cluster(const StudyCluster& spec, const StudyProgress& progress) {
  ClusterStudy out;
  out.spec = &spec;
  for (std::size_t i = 0; i < out.sequences.size(); ++i) {
    ClusterSequence& s = out.sequences[i];
    s.sequence = i == 0 ? Sequence::kBackward : Sequence::kSwap;
    const std::string name(name_of(kSequenceNames, s.sequence));
    progress("cluster: a lot of " + std::to_string(spec.wafers) + " in the " + name + " sequence");
    // A sequence the tool cannot run (one blade, a limit no schedule keeps) is reported, not fatal.
    try {
      s.lot = run_lot(
          spec.cell, spec.route, spec.wafers, spec.search,
          [&](const std::string& leg) { progress("cluster (" + name + "): " + leg); }, s.sequence);
    } catch (const InputError& e) {
      s.unavailable = e.what();
      continue;
    }
    if (!out.faster || s.lot->makespan < out.sequences[std::size_t(*out.faster)].lot->makespan)
      out.faster = s.sequence;
  }
  if (!out.faster)
    throw InputError("cluster: " + out.sequences[0].unavailable + " (backward); " +
                     out.sequences[1].unavailable + " (swap)");
  return out;
}

}  // namespace takt::study
