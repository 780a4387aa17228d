#include "takt/export/knot_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "takt/error.hpp"

namespace takt {
namespace {

// Interior points per interval at which placement compares the interpolation with the exact
// motion, and the share of the tolerance it aims at: the dense check (kDenseCheckPoints) then
// finds the error between them below the tolerance.
constexpr int kPlacementPoints = 16;
constexpr double kPlacementMargin = 0.9;
constexpr int kDenseCheckPoints = 64;
// Acceleration may pass the exact range by this share of its size (one part in a million), velocity
// by this larger share: a cubic through exact knots overshoots the cruise velocity where a ramp
// ends with a jump in jerk, by O(j·h²) for an interval h across it, and on a period grid no knot
// can sit at that instant (docs/export.md).
constexpr double kAccelerationSlack = 1e-6;
constexpr double kVelocitySlack = 1e-4;
// Placement refines an interval's length to this share; below this share of the travel time an
// interval is taken as impossible.
constexpr double kRefinement = 1e-3;
constexpr double kShortestInterval = 1e-9;
// How often placement may back off from one knot, and in all per knot placed, before it gives up.
constexpr int kMaxBackoffs = 8;
constexpr int kBackoffsPerKnot = 4;

// Each end of the range may be passed by its share of its own size (a zero end: of the other's).
bool within(double lo, double hi, double min, double max, double share) {
  const double size = std::max(std::abs(min), std::abs(max));
  return lo >= min - share * (min != 0.0 ? std::abs(min) : size) &&
         hi <= max + share * (max != 0.0 ? std::abs(max) : size);
}

// The greedy placement: from each knot the longest interval that passes.
class Placer {
 public:
  Placer(const KnotSource& source, const KnotRequest& request)
      : source_(source),
        request_(request),
        lanes_(source.lanes.size()),
        exact_(lanes_),
        interpolated_(lanes_) {
    if (request.period) ticks_ = std::llround(source.duration / *request.period);
  }

  KnotTable place() {
    std::vector<Knot> knots{{0.0, std::vector<State>(lanes_)}};
    source_.exact(0.0, knots[0].states);
    std::vector<double> stops = forced_knots();
    stops.push_back(source_.duration);
    std::vector<State> to(lanes_);
    for (const double stop : stops) {
      const std::size_t span_start = knots.size() - 1;  // a forced knot: placement never moves it
      while (knots.back().time < stop) {
        Knot& from = knots.back();
        if (const auto next = longest_from(from, stop, to)) {
          knots.push_back({*next, to});
          continue;
        }
        back_off(knots, span_start);
      }
    }
    KnotTable table{request_.interpolation, {}, std::vector<std::vector<State>>(lanes_)};
    for (const Knot& k : knots) {
      table.times.push_back(k.time);
      for (std::size_t l = 0; l < lanes_; ++l) table.lanes[l].push_back(k.states[l]);
    }
    return table;
  }

  /// The breakpoints knots must sit on: all of them, or on a period grid those that are ticks (a
  /// constant-jerk profile put on the ticks, with_segments_on_ticks), at their tick's exact time.
  [[nodiscard]] std::vector<double> forced_knots() const {
    if (!request_.period) return source_.breakpoints;
    std::vector<double> out;
    for (const double b : source_.breakpoints) {
      if (const auto ticks = whole_periods(b, *request_.period)) out.push_back(tick_time(*ticks));
    }
    return out;
  }

  /// Does the interpolation from (t0, a) to (t1, b) keep the tolerance and the lanes' ranges?
  bool passes(double t0, const std::vector<State>& a, double t1, const std::vector<State>& b) {
    const double h = t1 - t0;
    segments_.resize(lanes_);
    for (std::size_t l = 0; l < lanes_; ++l)
      segments_[l] = hermite_segment(request_.interpolation, a[l], b[l], h);
    for (int k = 1; k < kPlacementPoints; ++k) {
      const double tau = h * k / kPlacementPoints;
      source_.exact(t0 + tau, exact_);
      for (std::size_t l = 0; l < lanes_; ++l) interpolated_[l] = segments_[l].at(tau);
      if (!(source_.position_error(exact_, interpolated_) <= kPlacementMargin * request_.tolerance))
        return false;
    }
    for (std::size_t l = 0; l < lanes_; ++l) {
      const SegmentExtremes e = segment_extremes(segments_[l]);
      const KnotLane& lane = source_.lanes[l];
      if (!within(e.min_velocity, e.max_velocity, lane.min_velocity, lane.max_velocity, kVelocitySlack))
        return false;
      if (!within(e.min_acceleration, e.max_acceleration, lane.min_acceleration, lane.max_acceleration,
                  kAccelerationSlack))
        return false;
    }
    return true;
  }

  /// The time of a knot `ticks` periods in (the last one exactly the duration).
  [[nodiscard]] double tick_time(long long tick) const {
    return tick >= ticks_ ? source_.duration : double(tick) * *request_.period;
  }

 private:
  struct Knot {
    double time = 0.0;
    std::vector<State> states;
    double cap = std::numeric_limits<double>::infinity();  ///< the longest interval still tried from it [s]
    int backoffs = 0;
  };

  // No interval from the last knot passes (it sits where the interpolation cannot keep a peak, such
  // as at the acceleration's peak itself): drop it and halve the interval that led to it, so that the
  // next interval straddles that place instead.
  void back_off(std::vector<Knot>& knots, std::size_t span_start) {
    const double t = knots.back().time;
    if (knots.size() - 1 > span_start && ++backoffs_ <= kBackoffsPerKnot * int(knots.size()) + kMaxBackoffs) {
      const double stuck = knots.back().time;
      knots.pop_back();
      Knot& previous = knots.back();
      if (++previous.backoffs <= kMaxBackoffs) {
        previous.cap = 0.5 * (stuck - previous.time);
        return;
      }
    }
    const bool grid = bool(request_.period);
    const bool cubic = request_.interpolation == KnotInterpolation::kCubicHermite;
    throw InputError(
        std::string(grid ? "--period" : "--tolerance") + ": no knot interval after t = " + format_number(t) +
        " s keeps the interpolation within the tolerance and the profile's peaks" +
        (grid && cubic ? " (a cubic cannot follow a step in jerk between ticks: export as pvat, or "
                         "without --period)"
                       : ""));
  }

  bool passes_to(double t0, const std::vector<State>& a, double t1, std::vector<State>& b) {
    source_.exact(t1, b);
    return passes(t0, a, t1, b);
  }

  // The next knot after `from` (≤ stop) with its state in `to`, or none when no interval passes.
  std::optional<double> longest_from(const Knot& from, double stop, std::vector<State>& to) {
    double limit = std::min(stop - from.time, from.cap);
    if (request_.max_interval) limit = std::min(limit, *request_.max_interval);
    return request_.period ? longest_in_ticks(from, limit, to) : longest_in_time(from, limit, to);
  }

  std::optional<double> longest_in_time(const Knot& from, double limit, std::vector<State>& to) {
    const double t = from.time;
    if (passes_to(t, from.states, t + limit, to)) return t + limit;
    double hi = limit;
    double h = std::min(0.5 * limit, 2.0 * last_);
    while (!passes_to(t, from.states, t + h, to)) {
      hi = h;
      h *= 0.5;
      if (h < kShortestInterval * source_.duration) return std::nullopt;
    }
    double lo = h;
    while (hi - lo > kRefinement * lo) {
      const double mid = 0.5 * (lo + hi);
      (passes_to(t, from.states, t + mid, to) ? lo : hi) = mid;
    }
    last_ = lo;
    source_.exact(t + lo, to);
    return t + lo;
  }

  std::optional<double> longest_in_ticks(const Knot& from, double limit_time, std::vector<State>& to) {
    const double t = from.time;
    const long long at = std::llround(t / *request_.period);
    const long long limit =
        std::min(ticks_ - at, (long long)std::floor(limit_time / *request_.period + 1e-9));
    if (limit < 1) return std::nullopt;
    if (passes_to(t, from.states, tick_time(at + limit), to)) return tick_time(at + limit);
    long long hi = limit;
    long long h = std::max(1LL, std::min(limit / 2, 2 * last_ticks_));
    while (!passes_to(t, from.states, tick_time(at + h), to)) {
      hi = h;
      if (h == 1) return std::nullopt;
      h /= 2;
    }
    long long lo = h;
    while (hi - lo > 1) {
      const long long mid = (lo + hi) / 2;
      (passes_to(t, from.states, tick_time(at + mid), to) ? lo : hi) = mid;
    }
    last_ticks_ = lo;
    source_.exact(tick_time(at + lo), to);
    return tick_time(at + lo);
  }

  const KnotSource& source_;
  const KnotRequest& request_;
  std::size_t lanes_;
  std::vector<State> exact_, interpolated_;
  std::vector<HermiteSegment> segments_;
  long long ticks_ = 0;
  int backoffs_ = 0;
  double last_ = std::numeric_limits<double>::infinity();
  long long last_ticks_ = std::numeric_limits<long long>::max() / 4;
};

void validate(const KnotSource& source, const KnotRequest& request) {
  if (request.interpolation == KnotInterpolation::kQuinticHermite && source.acceleration_steps)
    throw InputError(
        "--format: the acceleration steps (a trapezoid) and a PVAT table holds one acceleration "
        "per knot; export it as pvt");
  if (!(std::isfinite(request.tolerance) && request.tolerance > 0.0))
    throw InputError("--tolerance must be a finite number > 0 (got " + format_number(request.tolerance) +
                     ")");
  if (!request.period) return;
  const double p = *request.period;
  if (!(std::isfinite(p) && p > 0.0))
    throw InputError("--period must be a finite number > 0 [s] (got " + format_number(p) + ")");
  const std::optional<long long> ticks = whole_periods(source.duration, p);
  if (!ticks || *ticks < 1)
    throw InputError("--period: the travel time " + format_number(source.duration) +
                     " s is not a whole number of periods of " + format_number(p) + " s");
}

}  // namespace

KnotErrors knot_errors(const KnotSource& source, const KnotTable& table) {
  const std::size_t lanes = source.lanes.size();
  KnotErrors e{0.0, std::vector<double>(lanes), std::vector<double>(lanes), std::vector<double>(lanes)};
  std::vector<State> exact(lanes), interpolated(lanes);
  std::vector<HermiteSegment> segments(lanes);
  for (std::size_t i = 0; i + 1 < table.knots(); ++i) {
    const double t0 = table.times[i];
    const double h = table.times[i + 1] - t0;
    for (std::size_t l = 0; l < lanes; ++l) segments[l] = table.segment(l, i);
    for (int k = 0; k <= kDenseCheckPoints; ++k) {
      const double tau = h * k / kDenseCheckPoints;
      source.exact(t0 + tau, exact);
      for (std::size_t l = 0; l < lanes; ++l) {
        interpolated[l] = segments[l].at(tau);
        e.lane_position[l] =
            std::max(e.lane_position[l], std::abs(interpolated[l].position - exact[l].position));
        e.lane_velocity[l] =
            std::max(e.lane_velocity[l], std::abs(interpolated[l].velocity - exact[l].velocity));
        e.lane_acceleration[l] =
            std::max(e.lane_acceleration[l], std::abs(interpolated[l].acceleration - exact[l].acceleration));
      }
      e.position = std::max(e.position, source.position_error(exact, interpolated));
    }
  }
  // Where the interpolation passes the exact range (between the dense points, found exactly) the
  // excess is an error too: the stated errors bound the interpolated peaks.
  for (std::size_t l = 0; l < lanes; ++l) {
    const KnotLane& lane = source.lanes[l];
    for (std::size_t i = 0; i + 1 < table.knots(); ++i) {
      const SegmentExtremes x = segment_extremes(table.segment(l, i));
      e.lane_velocity[l] = std::max(
          {e.lane_velocity[l], x.max_velocity - lane.max_velocity, lane.min_velocity - x.min_velocity});
      e.lane_acceleration[l] = std::max({e.lane_acceleration[l], x.max_acceleration - lane.max_acceleration,
                                         lane.min_acceleration - x.min_acceleration});
    }
  }
  return e;
}

PlacedKnots place_knots(const KnotSource& source, const KnotRequest& request) {
  validate(source, request);
  Placer placer(source, request);
  KnotTable table = placer.place();
  KnotErrors errors = knot_errors(source, table);
  if (errors.position > request.tolerance)
    throw InputError("--tolerance: the dense check finds a position error of " +
                     format_number(errors.position) + " above the tolerance " +
                     format_number(request.tolerance));
  return {std::move(table), std::move(errors)};
}

}  // namespace takt
