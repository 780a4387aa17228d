#include "takt/coordinated/motor_extremes.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/numeric/interval.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stretches.hpp"
#include "takt/error.hpp"
#include "takt/kinematics/linkage_jets.hpp"
#include "takt/math/bisection.hpp"

namespace takt {
namespace {

namespace ivl = boost::numeric::interval_lib;
// Enclosures without switching the FPU's rounding mode: their own rounding (~1e-16 relative) lies
// far inside kMotorPeakTolerance.
using Interval = boost::numeric::interval<
    double, ivl::policies<
                ivl::save_state_nothing<ivl::rounded_transc_exact<double, ivl::rounded_arith_exact<double>>>,
                ivl::checking_base<double>>>;

constexpr std::size_t kRates = 3;  // velocity, acceleration, jerk
template <class T>
using RatesOf = std::array<std::array<T, kRates>, 2>;  // [motor][rate]
using Rates = RatesOf<double>;

// A piece of a stretch is bisected no finer than this share of it: a safeguard, the enclosures
// shrink with the piece and the search ends long before.
constexpr double kFinestShare = 1e-12;
// Peaks this small count as reached exactly [rad/s, rad/s², rad/s³].
constexpr double kZeroPeak = 1e-12;
// The first instant out of reach, bisected to this [s].
constexpr double kInstantWidth = 1e-9;
constexpr int kInstantHalvings = 200;

// A fold with its sine and cosine, a number or an interval.
template <class T>
struct FoldOf {
  T beta, sin_beta, cos_beta;
};

// The motors' rates of the hand's r and θ jets at the fold (r and θ themselves when polar).
template <class T>
RatesOf<T> motor_rates(const Kinematics& k, const linkage::JetOf<T>& r, const linkage::JetOf<T>& theta,
                       const FoldOf<T>& beta) {
  RatesOf<T> out{};
  if (k.polar()) {
    for (std::size_t d = 0; d < kRates; ++d) {
      out[0][d] = r[d + 1];
      out[1][d] = theta[d + 1];
    }
    return out;
  }
  const linkage::JetOf<T> fold =
      linkage::fold_jet(beta.beta, linkage::radius_of_fold(k.geometry(), beta.sin_beta, beta.cos_beta), r);
  for (std::size_t d = 0; d < kRates; ++d) {
    const std::array<T, 2> q = linkage::motors_of(k.kind(), theta[d + 1], fold[d + 1]);
    out[0][d] = q[0];
    out[1][d] = q[1];
  }
  return out;
}

double most_of(const Interval& x) {
  return std::max(std::abs(x.lower()), std::abs(x.upper()));
}

// What a search is after: every peak (each to kMotorPeakTolerance), or only the time scale they set
// (only the rate that sets it need be resolved). A goal notes a value of a motor's rate and says
// whether a bound on one may still matter.
class PeakGoal {
 public:
  void note(std::size_t m, std::size_t d, double value) {
    best_[m][d] = std::max(best_[m][d], std::abs(value));
  }
  [[nodiscard]] bool matters(std::size_t m, std::size_t d, double most) const {
    return !(most <= best_[m][d] * (1.0 + kMotorPeakTolerance) + kZeroPeak);
  }
  [[nodiscard]] const Rates& best() const { return best_; }

 private:
  Rates best_{};
};

class ScaleGoal {
 public:
  explicit ScaleGoal(const MotorRateLimits& limits) : limits_(limits) {}
  void note(std::size_t m, std::size_t d, double value) { scale_ = std::max(scale_, scale_of(m, d, value)); }
  [[nodiscard]] bool matters(std::size_t m, std::size_t d, double most) const {
    return !(scale_of(m, d, most) <= scale_ * (1.0 + kMotorPeakTolerance) + kZeroPeak);
  }
  [[nodiscard]] double scale() const { return scale_; }

 private:
  // The slow-down a rate of order d + 1 asks for: its share of the limit to the power 1/(d + 1).
  [[nodiscard]] double scale_of(std::size_t m, std::size_t d, double value) const {
    const double share = std::abs(value) / limits_[m][d];
    return d == 0 ? share : d == 1 ? std::sqrt(share) : std::cbrt(share);
  }
  MotorRateLimits limits_;
  double scale_ = 0.0;
};

// Every rate of an instant, noted by the goal.
template <class Goal>
void note_all(Goal& goal, const Rates& value) {
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t d = 0; d < kRates; ++d) goal.note(m, d, value[m][d]);
  }
}

// May a piece whose rates lie within `bounds` hold a value that matters to the goal?
template <class Goal>
bool may_exceed(const Goal& goal, const RatesOf<Interval>& bounds) {
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t d = 0; d < kRates; ++d) {
      if (goal.matters(m, d, most_of(bounds[m][d]))) return true;
    }
  }
  return false;
}

FoldOf<double> fold_of(const Kinematics& k, double r) {
  if (k.polar()) return {0.0, 0.0, 1.0};
  const FoldAt f = k.fold_at(r);
  return {f.beta, f.sin_beta, f.cos_beta};
}

Rates rates_at(const Kinematics& k, const MoveState& s) {
  const JointJets hand = polar_jets(s);
  return motor_rates<double>(k, hand.first, hand.second, fold_of(k, hand.first[0]));
}

// An axis on a constant-jerk stretch: the cubic about the stretch's midpoint, at a point and over a
// span (its Taylor form about the span's centre, exact in the powers of the offset).
struct CubicAxis {
  double p, v, a, j;
  explicit CubicAxis(const State& s) : p(s.position), v(s.velocity), a(s.acceleration), j(s.jerk) {}
  [[nodiscard]] linkage::JetOf<double> at(double x) const {
    return {p + x * (v + x * (a / 2.0 + x * j / 6.0)), v + x * (a + x * j / 2.0), a + x * j, j};
  }
  [[nodiscard]] linkage::JetOf<Interval> over(double x0, double x1) const {
    const linkage::JetOf<double> c = at(0.5 * (x0 + x1));
    const double h = 0.5 * (x1 - x0);
    const Interval d(-h, h);
    const Interval d2 = square(d);
    const Interval d3 = pow(d, 3);
    return {c[0] + c[1] * d + (c[2] / 2.0) * d2 + (j / 6.0) * d3, c[1] + c[2] * d + (j / 2.0) * d2,
            c[2] + j * d, Interval(j)};
  }
};

// The fold over a span of r inside the workspace: β falls as r grows, within [0, π/2] where sin
// rises and cos falls.
FoldOf<Interval> fold_over(const Kinematics& k, const Interval& r) {
  if (k.polar()) return {Interval(0.0), Interval(0.0), Interval(1.0)};
  const double lo = std::clamp(r.lower(), std::nextafter(k.folded_radius(), k.reach()), k.reach());
  const double hi = std::clamp(r.upper(), lo, k.reach());
  const FoldAt straightest = k.fold_at(hi);
  const FoldAt most_folded = k.fold_at(lo);
  return {Interval(straightest.beta, most_folded.beta), Interval(straightest.sin_beta, most_folded.sin_beta),
          Interval(most_folded.cos_beta, straightest.cos_beta)};
}

// A stretch [a, b] where r and θ are cubics: pieces whose enclosure may exceed a peak found are
// split, their midpoints evaluated, until none may.
template <class Motion, class Goal>
void bounded_stretch(const Motion& motion, const Kinematics& k, double a, double b, Goal& goal) {
  const double half = 0.5 * (b - a);
  const MoveState s = motion.at(a + half);
  const CubicAxis r(s.axes[Axis::kR]);
  const CubicAxis th(s.axes[Axis::kTheta]);
  const auto point = [&](double x) {
    const linkage::JetOf<double> rx = r.at(x);
    const Rates value = motor_rates<double>(k, rx, th.at(x), fold_of(k, rx[0]));
    note_all(goal, value);
    return value;
  };
  // The piece's enclosure: natural, and for the velocity and acceleration also the mean-value form
  // about the centre (its rate's next derivative enclosed over the piece), whose excess shrinks with
  // the square of the piece's width; the tighter of the two.
  const auto enclosure = [&](double x0, double x1, const Rates& centre) {
    const linkage::JetOf<Interval> rx = r.over(x0, x1);
    RatesOf<Interval> e = motor_rates<Interval>(k, rx, th.over(x0, x1), fold_over(k, rx[0]));
    const Interval offset(-0.5 * (x1 - x0), 0.5 * (x1 - x0));
    for (std::size_t m = 0; m < 2; ++m) {
      for (std::size_t d = 0; d + 1 < kRates; ++d) {
        const Interval tight = intersect(e[m][d], centre[m][d] + e[m][d + 1] * offset);
        if (!empty(tight)) e[m][d] = tight;
      }
    }
    return e;
  };
  point(-half);
  point(half);
  const double finest = kFinestShare * (b - a);
  std::vector<std::pair<double, double>> pieces{{-half, half}};
  while (!pieces.empty()) {
    const auto [x0, x1] = pieces.back();
    pieces.pop_back();
    const double c = 0.5 * (x0 + x1);
    if (!may_exceed(goal, enclosure(x0, x1, point(c))) || x1 - x0 < finest) continue;
    pieces.emplace_back(x0, c);
    pieces.emplace_back(c, x1);
  }
}

// A stretch where a Bezier axis moves: scanned, each rate's sampled local peak refined by Brent.
template <class Motion, class Goal>
void scanned_stretch(const Motion& motion, const Kinematics& k, double a, double b, Goal& goal) {
  std::array<double, kScanPoints + 1> t{};
  std::array<Rates, kScanPoints + 1> v{};
  for (std::size_t i = 0; i <= kScanPoints; ++i) {
    t[i] = i == kScanPoints ? b : a + (b - a) * double(i) / kScanPoints;
    v[i] = rates_at(k, motion.at(t[i]));
    note_all(goal, v[i]);
  }
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t d = 0; d < kRates; ++d) {
      const auto size = [&](std::size_t i) { return std::abs(v[i][m][d]); };
      for (std::size_t i = 0; i <= kScanPoints; ++i) {
        const bool peak = (i == 0 || size(i) >= size(i - 1)) && (i == kScanPoints || size(i) >= size(i + 1));
        if (!peak) continue;
        std::uintmax_t iterations = kMaxBrentIterations;
        const auto lowered = [&](double x) { return -std::abs(rates_at(k, motion.at(x))[m][d]); };
        const auto found = boost::math::tools::brent_find_minima(lowered, t[i == 0 ? 0 : i - 1],
                                                                 t[std::min(i + 1, std::size_t(kScanPoints))],
                                                                 kBrentBits, iterations);
        goal.note(m, d, found.second);
      }
    }
  }
}

// r is monotone over each of its rest-to-rest segments: the motion is within the workspace when
// every segment's ends are, and its straightest fold is at the largest of them. Throws naming the
// first instant out of reach.
template <class Motion>
double checked_least_fold(const Motion& motion, const Kinematics& k) {
  if (k.polar()) return 0.0;
  const auto r_at = [&](double t) { return motion.at(t).axes[Axis::kR].position; };
  const auto out_of_reach = [&](double t) {
    return InputError("motion: r leaves the " + std::string(to_string(k.kind())) + " arm's reach at t = " +
                      format_number(t) + " s (r = " + format_number(r_at(t)) + " mm; it reaches (" +
                      format_number(k.folded_radius()) + ", " + format_number(k.reach()) +
                      "] mm at kinematics.fold_limit = " + format_number(k.geometry().fold_limit) + " rad)");
  };
  if (!k.reaches(r_at(0.0))) throw out_of_reach(0.0);
  double largest = r_at(0.0);
  for (const AxisMotion& seg : motion.segments(Axis::kR)) {
    const double end = seg.start_time + seg.profile.duration();
    if (!k.reaches(r_at(end))) {
      const auto inside = [&](double t) { return k.reaches(r_at(t)); };
      throw out_of_reach(bisect(Bracket{seg.start_time, end}, inside, kInstantHalvings, kInstantWidth).hi);
    }
    largest = std::max(largest, r_at(end));
  }
  return k.fold_of_radius(largest);
}

template <class Motion, class Goal>
void search(const Motion& motion, const Kinematics& k, Goal& goal) {
  for_each_stretch(
      motion, [&](double a, double b) { bounded_stretch(motion, k, a, b, goal); },
      [&](double a, double b) { scanned_stretch(motion, k, a, b, goal); });
}

template <class Motion>
MotorExtremes extremes_of(const Motion& motion, const Kinematics& k) {
  MotorExtremes out;
  out.min_fold = checked_least_fold(motion, k);
  PeakGoal goal;
  search(motion, k, goal);
  const Rates& best = goal.best();
  for (std::size_t m = 0; m < 2; ++m) out.motors[m] = {best[m][0], best[m][1], best[m][2]};
  return out;
}

template <class Motion>
double time_scale_of(const Motion& motion, const Kinematics& k, const MotorRateLimits& limits) {
  (void)checked_least_fold(motion, k);
  ScaleGoal goal(limits);
  search(motion, k, goal);
  return goal.scale();
}

}  // namespace

MotorExtremes motor_extremes(const Path& path, const Kinematics& kinematics) {
  return extremes_of(path, kinematics);
}

MotorExtremes motor_extremes(const Move& move, const Kinematics& kinematics) {
  return extremes_of(move, kinematics);
}

double motor_time_scale(const Path& path, const Kinematics& kinematics, const MotorRateLimits& limits) {
  return time_scale_of(path, kinematics, limits);
}

double motor_time_scale(const Move& move, const Kinematics& kinematics, const MotorRateLimits& limits) {
  return time_scale_of(move, kinematics, limits);
}

double least_fold(const Path& path, const Kinematics& kinematics) {
  return checked_least_fold(path, kinematics);
}

double least_fold(const Move& move, const Kinematics& kinematics) {
  return checked_least_fold(move, kinematics);
}

JointJets polar_jets(const MoveState& s) {
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  return {{r.position, r.velocity, r.acceleration, r.jerk},
          {th.position, th.velocity, th.acceleration, th.jerk}};
}

}  // namespace takt
