// Builds the paper's Table 9 profile through the installed headers and prints its travel time.
#include <cstdio>
#include <takt/metrics/profile_metrics.hpp>

int main() {
  const takt::Profile p(takt::BezierProfile(680.0, 748.9721, {5, 0.4554, {0.16, 0.24, 0.44}},
                                            takt::RampShape{3, 0.7890, {0.3972}}));
  std::printf("%.5f\n", takt::compute_metrics(p).travel_time);
  return 0;
}
