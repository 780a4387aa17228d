#include "takt/design/settling_objective.hpp"

#include <algorithm>

#include "takt/error.hpp"
#include "takt/sim/noisy_settling.hpp"

namespace takt {

RobotModel robot_variant(const RobotModel& robot, double multiple, std::optional<double> damping) {
  RobotModel r = robot;
  for (ArmMode& m : r.modes) {
    m.frequency *= multiple;
    if (damping) m.damping = *damping;
  }
  return r;
}

SettlingObjective::SettlingObjective(const RobotModel& robot, std::optional<RobustRange> robust,
                                     Against against)
    : robust_(std::move(robust)), against_(against) {
  variants_.emplace_back(robot);
  if (robust_) {
    const RobustRange& r = *robust_;
    if (!(r.frequency_lo > 0.0 && r.frequency_lo <= r.frequency_hi))
      throw InputError("robust.frequency_range must be [lo, hi] with 0 < lo <= hi");
    if (r.damping &&
        !(r.damping->first >= 0.0 && r.damping->first <= r.damping->second && r.damping->second < 1.0))
      throw InputError("robust.damping_range must be [lo, hi] with 0 <= lo <= hi < 1");
    if (r.points < 2 || r.points > 101) throw InputError("robust.points must be from 2 to 101");
    if (r.damping_points < 2 || r.damping_points > 101)
      throw InputError("robust.damping_points must be from 2 to 101");
    // The full grid: every frequency with every damping of the range (one when the range is a point).
    std::vector<std::optional<double>> dampings = {std::nullopt};
    if (r.damping) {
      dampings.clear();
      const int n = r.damping->first == r.damping->second ? 1 : r.damping_points;
      for (int j = 0; j < n; ++j)
        dampings.emplace_back(r.damping->first +
                              (r.damping->second - r.damping->first) * j / std::max(1, n - 1));
    }
    for (int i = 0; i < r.points; ++i) {
      const double multiple = r.frequency_lo + (r.frequency_hi - r.frequency_lo) * i / (r.points - 1);
      for (const auto& d : dampings) {
        try {
          variants_.emplace_back(robot_variant(robot, multiple, d));
        } catch (const InputError& e) {
          throw InputError(std::string("robust: the range reaches a robot takt cannot model: ") + e.what());
        }
      }
    }
  } else if (against_ == Against::kRobustness) {
    throw InputError("optimizer.against = \"robustness\" needs a [robust] table");
  }
  for (const auto& v : variants_) shortest_period_ = std::min(shortest_period_, v.shortest_period());
}

SettlingObjective::Score SettlingObjective::score(const Profile& profile) const {
  const CommandSamples samples = command_samples(profile, shortest_period_);
  Score s;
  const auto figure = [&](const SettlingModel& variant) {
    return mean_noisy_move_and_settle(variant.predict(samples), variant.robot());
  };
  s.nominal = figure(variants_.front());
  if (variants_.size() == 1) {
    s.robust = s.nominal;
    return s;
  }
  double worst = 0.0, sum = 0.0;
  for (std::size_t i = 1; i < variants_.size(); ++i) {
    const double m = figure(variants_[i]);
    worst = std::max(worst, m);
    sum += m;
  }
  s.robust = robust_->mode == RobustRange::Mode::kWorst ? worst : sum / double(variants_.size() - 1);
  return s;
}

void SettlingObjective::score_into(const Profile& profile, DesignEvaluation& e) const {
  if (!e.feasible()) return;
  const Score s = score(profile);
  e.move_and_settle = s.nominal;
  e.objectives = objectives(s, e.peak_jerk);
}

std::array<double, 2> SettlingObjective::objectives(const Score& s, double peak_jerk) const {
  if (against_ == Against::kRobustness) return {s.nominal, s.robust};
  return {s.robust, peak_jerk};
}

std::array<std::string, 2> SettlingObjective::names() const {
  const std::string robust_name = !robust_                                     ? "move_and_settle"
                                  : robust_->mode == RobustRange::Mode::kWorst ? "worst_move_and_settle"
                                                                               : "mean_move_and_settle";
  if (against_ == Against::kRobustness) return {"move_and_settle", robust_name};
  return {robust_name, "peak_jerk"};
}

std::vector<SensitivityPoint> settling_sensitivity(const Profile& profile, const RobotModel& robot, double lo,
                                                   double hi, int points) {
  std::vector<SensitivityPoint> out;
  for (int i = 0; i < points; ++i) {
    const double multiple = lo + (hi - lo) * i / std::max(1, points - 1);
    const RobotModel variant = robot_variant(robot, multiple, std::nullopt);
    out.push_back({multiple, variant.modes.front().frequency, SettlingModel(variant).predict(profile)});
  }
  return out;
}

}  // namespace takt
