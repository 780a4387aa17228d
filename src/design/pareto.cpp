#include "takt/design/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <pagmo/utils/hypervolume.hpp>

namespace takt {

std::vector<std::size_t> strict_pareto_front(const std::vector<Objectives>& points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  // Sweeping by increasing f1 (ties by f2), a point is on the strict front when its f2 is strictly
  // below every f2 seen so far; an equal f1 with a higher f2 is weakly dominated.
  std::vector<std::size_t> front;
  double best_f2 = INFINITY;
  for (const std::size_t i : order) {
    if (points[i][1] < best_f2) {
      if (!front.empty() && points[front.back()][0] == points[i][0]) continue;  // same f1, worse f2
      front.push_back(i);
      best_f2 = points[i][1];
    }
  }
  return front;
}

std::size_t knee_index(const std::vector<Objectives>& front) {
  if (front.size() < 3) return 0;
  const Objectives& a = front.front();
  const Objectives& b = front.back();
  const double scale0 = std::abs(b[0] - a[0]);
  const double scale1 = std::abs(b[1] - a[1]);
  if (scale0 == 0.0 || scale1 == 0.0) return 0;
  // In scaled coordinates the extremes are (0, 1) and (1, 0) up to orientation: distance to the
  // line through them is |x + y − 1|/√2 with x, y the scaled offsets from the first extreme.
  std::size_t best = 0;
  double best_distance = -1.0;
  for (std::size_t i = 0; i < front.size(); ++i) {
    const double x = (front[i][0] - a[0]) / (b[0] - a[0]);
    const double y = (front[i][1] - b[1]) / (a[1] - b[1]);
    const double distance = std::abs(x + y - 1.0);
    if (distance > best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

double hypervolume(const std::vector<Objectives>& points, const Objectives& reference) {
  std::vector<pagmo::vector_double> pts;
  for (const Objectives& p : points) {
    if (p[0] < reference[0] && p[1] < reference[1]) pts.push_back({p[0], p[1]});
  }
  if (pts.empty()) return 0.0;
  return pagmo::hypervolume(pts, true).compute({reference[0], reference[1]});
}

}  // namespace takt
