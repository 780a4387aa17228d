#include "takt/metrics/shaped_peaks.hpp"

#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "takt/profile/breakpoints.hpp"
#include "takt/profile/profile.hpp"

namespace takt {
namespace {

// Points per smooth stretch of a Bezier-based profile at which sign changes and local extremes are
// looked for before each is solved.
constexpr int kScanPoints = 32;
// A stretch's one-sided end values are taken this share of its length inside it: the derivative
// that jumps at a breakpoint is then on the stretch's own side.
constexpr double kInsetShare = 1e-9;
// Brent's method locates an extreme to √ε in t, which gives its value to rounding; TOMS 748 a root
// to a few ulps.
constexpr int kBrentBits = std::numeric_limits<double>::digits / 2;
constexpr int kRootBits = std::numeric_limits<double>::digits - 3;
constexpr std::uintmax_t kMaxIterations = 100;

class Peaks {
 public:
  void add(const State& s) {
    peaks_.velocity = std::max(peaks_.velocity, s.velocity);
    peaks_.acceleration = std::max(peaks_.acceleration, s.acceleration);
    peaks_.deceleration = std::max(peaks_.deceleration, -s.acceleration);
    peaks_.jerk = std::max(peaks_.jerk, std::abs(s.jerk));
  }
  // Velocity and acceleration only: at a Bezier-based stretch's ends, where the jerk jumps.
  void add_continuous(const State& s) {
    peaks_.velocity = std::max(peaks_.velocity, s.velocity);
    peaks_.acceleration = std::max(peaks_.acceleration, s.acceleration);
    peaks_.deceleration = std::max(peaks_.deceleration, -s.acceleration);
  }
  [[nodiscard]] const ShapedPeaks& result() const { return peaks_; }

 private:
  ShapedPeaks peaks_;
};

// Is every delayed copy of the base a cubic between breakpoints?
bool constant_jerk_base(const ShapedProfile& s) {
  const Profile& base = s.base();
  if (const ShapedProfile* inner = base.shaped()) return constant_jerk_base(*inner);
  return base.piecewise() != nullptr;
}

// One cubic on [lo, hi]: its acceleration is linear (extremes at the ends), its velocity quadratic
// (an extreme where the acceleration crosses zero), its jerk constant.
void add_cubic_stretch(const ShapedProfile& s, double lo, double hi, Peaks& peaks) {
  const double mid = 0.5 * (lo + hi);
  const State c = s.at(mid);
  auto at = [&c](double d) {
    return State{0.0, c.velocity + d * (c.acceleration + 0.5 * d * c.jerk), c.acceleration + d * c.jerk,
                 c.jerk};
  };
  peaks.add(at(lo - mid));
  peaks.add(at(hi - mid));
  if (c.jerk != 0.0) {
    const double vertex = -c.acceleration / c.jerk;
    if (std::abs(vertex) < 0.5 * (hi - lo)) peaks.add(at(vertex));
  }
}

// The root of `f` between two scan points whose values differ in sign.
template <class F>
double bracketed_root(F f, double a, double b, double fa, double fb) {
  std::uintmax_t iterations = kMaxIterations;
  const auto r = boost::math::tools::toms748_solve(
      f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(kRootBits), iterations);
  return 0.5 * (r.first + r.second);
}

// A smooth stretch: velocity extremes where the acceleration crosses zero, acceleration extremes
// where the jerk does or at the ends (a kink, where a copy's ramp starts), jerk extremes refined
// from the scan's local maxima of |j|.
void add_smooth_stretch(const ShapedProfile& s, double lo, double hi, Peaks& peaks) {
  peaks.add_continuous(s.at(lo));
  peaks.add_continuous(s.at(hi));
  const double inset = kInsetShare * (hi - lo);
  const double a = lo + inset, b = hi - inset;
  std::array<double, kScanPoints + 1> t{};
  std::array<State, kScanPoints + 1> x{};
  for (int k = 0; k <= kScanPoints; ++k) {
    t[size_t(k)] = a + (b - a) * double(k) / kScanPoints;
    x[size_t(k)] = s.at(t[size_t(k)]);
    peaks.add(x[size_t(k)]);
  }
  auto acceleration = [&s](double time) { return s.at(time).acceleration; };
  auto jerk = [&s](double time) { return s.at(time).jerk; };
  auto minus_abs_jerk = [&s](double time) { return -std::abs(s.at(time).jerk); };
  for (size_t k = 1; k <= size_t(kScanPoints); ++k) {
    const State &p = x[k - 1], &q = x[k];
    if ((p.acceleration < 0.0) != (q.acceleration < 0.0) && p.acceleration != 0.0 && q.acceleration != 0.0)
      peaks.add(s.at(bracketed_root(acceleration, t[k - 1], t[k], p.acceleration, q.acceleration)));
    if ((p.jerk < 0.0) != (q.jerk < 0.0) && p.jerk != 0.0 && q.jerk != 0.0)
      peaks.add(s.at(bracketed_root(jerk, t[k - 1], t[k], p.jerk, q.jerk)));
    if (k < size_t(kScanPoints) && std::abs(q.jerk) >= std::abs(p.jerk) &&
        std::abs(q.jerk) >= std::abs(x[k + 1].jerk)) {
      std::uintmax_t iterations = kMaxIterations;
      const auto m =
          boost::math::tools::brent_find_minima(minus_abs_jerk, t[k - 1], t[k + 1], kBrentBits, iterations);
      peaks.add(s.at(m.first));
    }
  }
}

}  // namespace

ShapedPeaks shaped_peaks(const ShapedProfile& s) {
  const std::vector<double> b = breakpoints(Profile(s));
  const bool cubic = constant_jerk_base(s);
  Peaks peaks;
  for (size_t i = 0; i + 1 < b.size(); ++i) {
    if (cubic) {
      add_cubic_stretch(s, b[i], b[i + 1], peaks);
    } else {
      add_smooth_stretch(s, b[i], b[i + 1], peaks);
    }
  }
  return peaks.result();
}

}  // namespace takt
