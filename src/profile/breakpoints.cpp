#include "takt/profile/breakpoints.hpp"

#include <algorithm>

namespace takt {
namespace {

// Breakpoints closer than this share of the travel time are one.
constexpr double kMergeShare = 1e-12;

}  // namespace

void add_breakpoints(const Profile& p, double offset, std::vector<double>& out) {
  if (const ShapedProfile* s = p.shaped()) {
    for (int i = 0; i < s->impulses().count; ++i)
      add_breakpoints(s->base(), offset + s->impulses().time[std::size_t(i)], out);
    return;
  }
  out.push_back(offset);
  out.push_back(offset + p.duration());
  if (const PiecewiseJerkProfile* pw = p.piecewise()) {
    for (const auto& piece : pw->pieces()) out.push_back(offset + piece.start);
  } else if (const BezierProfile* b = p.bezier()) {
    out.push_back(offset + b->accel().time());
    out.push_back(offset + b->accel().time() + b->cruise_time());
  }
}

std::vector<double> breakpoints(const Profile& p) {
  std::vector<double> b = {0.0, p.duration()};
  add_breakpoints(p, 0.0, b);
  std::sort(b.begin(), b.end());
  const double merge = kMergeShare * p.duration();
  std::vector<double> out;
  for (const double t : b) {
    if (t < 0.0 || t > p.duration()) continue;
    if (out.empty() || t - out.back() > merge) out.push_back(t);
  }
  out.back() = p.duration();
  return out;
}

}  // namespace takt
