#pragma once
// The paper's published figures (Electronics 2023, 12, 2157) that the study sets its results beside.
// Numbers as printed; docs/method.md says where the print is read differently.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace takt::paper {

/// A Bezier profile of Table 5 or Table 9: accel ramp, optional decel ramp, printed travel time.
struct PublishedProfile {
  std::string_view name;
  double velocity;
  int accel_degree;
  double accel_time;
  std::vector<double> accel_ratios;
  int decel_degree = 0;  ///< 0: symmetric
  double decel_time = 0.0;
  std::vector<double> decel_ratios = {};
  double printed_travel_time = 0.0;
  std::optional<double> measured_settling;  ///< Table 6 / §4.2 [s], linear move only
};

inline const std::vector<PublishedProfile>& linear_profiles() {
  static const std::vector<PublishedProfile> profiles = {
      {"paper cubic", 647.8219, 3, 1.0469, {0.4032}, 0, 0.0, {}, 2.0966, 0.478},
      {"paper quintic", 748.9721, 5, 0.4554, {0.16, 0.24, 0.44}, 0, 0.0, {}, 1.3633, 0.362},
      {"paper quintic-cubic", 748.9721, 5, 0.4554, {0.16, 0.24, 0.44}, 3, 0.7890, {0.3972}, 1.5291, 0.236},
  };
  return profiles;
}

inline const std::vector<PublishedProfile>& rotation_profiles() {
  static const std::vector<PublishedProfile> profiles = {
      {"paper cubic", 1.0436, 3, 0.8207, {0.4090}, 0, 0.0, {}, 2.3259, std::nullopt},
      {"paper quintic", 1.0472, 5, 0.4200, {0.16, 0.24, 0.44}, 0, 0.0, {}, 1.9200, std::nullopt},
  };
  return profiles;
}

/// Table 6: the S-curves matched to the cubic and quintic Bezier profiles [s].
inline constexpr double kScurveCubicSettling = 0.917;
inline constexpr double kScurveQuinticSettling = 0.811;

/// The slip limits the paper's results imply (docs/method.md §2): linear [mm/s²], rotation [rad/s²], and the
/// deceleration threshold's drop from tilt (§4.1) [mm/s²].
inline constexpr double kLinearSlipLimit = 1709.0;
inline constexpr double kRotationSlipLimit = 2.591;
inline constexpr double kTiltThresholdDrop = 20.0;

/// Table 7: energy [J] in 11.9–12.1 Hz of the input profiles, Bezier and its S-curve comparison.
struct BandEnergyRow {
  int degree;
  std::string_view move;
  double bezier;
  double comparison;
};
inline constexpr std::array<BandEnergyRow, 4> kTable7 = {{{3, "rotation", 1.934e10, 1.800e10},
                                                          {3, "linear", 1.614e6, 5.347e5},
                                                          {5, "rotation", 1.198e8, 1.594e8},
                                                          {5, "linear", 1.171e2, 1.655e1}}};

/// Table 1 (runs 4–6 relabelled, docs/method.md §4): coded point and printed response.
struct Table1Run {
  std::array<double, 3> z;
  double response;
};
inline constexpr std::array<Table1Run, 20> kTable1 = {{
    {{1.0, -1.0, -1.0}, 5281.4}, {{1.0, 1.0, 1.0}, 17454.2},  {{0.0, 0.0, 0.0}, 3588.0},
    {{1.4, 0.0, 0.0}, 9714.3},   {{0.0, 0.0, -1.4}, 4646.3},  {{0.0, 0.0, 0.0}, 3588.0},
    {{0.0, 0.0, 0.0}, 3588.0},   {{-1.0, -1.0, 1.0}, 5272.8}, {{0.0, -1.4, 0.0}, 4089.1},
    {{-1.0, 1.0, 1.0}, 5200.0},  {{-1.0, 1.0, -1.0}, 4298.4}, {{1.0, -1.0, 1.0}, 4156.7},
    {{0.0, 0.0, 0.0}, 3588.0},   {{0.0, 1.4, 0.0}, 10922.3},  {{-1.0, -1.0, -1.0}, 3786.4},
    {{0.0, 0.0, 1.4}, 2787.4},   {{1.0, 1.0, -1.0}, 23117.3}, {{0.0, 0.0, 0.0}, 3588.0},
    {{0.0, 0.0, 0.0}, 3588.0},   {{-1.4, 0.0, 0.0}, 6093.8},
}};

/// Table 2: R², adjusted R², predicted R² [%] of the initial and final models.
inline constexpr std::array<double, 3> kInitialFit = {94.80, 90.11, 58.55};
inline constexpr std::array<double, 3> kFinalFit = {94.03, 90.55, 71.55};

/// Tables 3 and 4: one ANOVA row (term named as takt names it) with its printed Adj SS, F and p.
struct AnovaRow {
  std::string_view term;
  int df;
  double adj_ss;
  std::optional<double> f;
  std::optional<double> p;
};
inline const std::vector<AnovaRow>& table3() {
  static const std::vector<AnovaRow> rows = {{"model", 9, 495157351, 20.24, 0.000},
                                             {"linear", 3, 257988465, 31.64, 0.000},
                                             {"z1", 1, 111892584, 41.16, 0.000},
                                             {"z2", 1, 141982332, 52.23, 0.000},
                                             {"z3", 1, 4113549, 1.51, 0.247},
                                             {"square", 3, 105596689, 12.95, 0.001},
                                             {"z1^2", 1, 49465277, 18.20, 0.002},
                                             {"z2^2", 1, 41522954, 15.28, 0.003},
                                             {"z3^2", 1, 702284, 0.26, 0.622},
                                             {"interaction", 3, 131572197, 16.13, 0.000},
                                             {"z1*z2", 1, 117767003, 43.32, 0.000},
                                             {"z1*z3", 1, 10524409, 3.87, 0.077},
                                             {"z2*z3", 1, 3280785, 1.21, 0.298},
                                             {"error", 10, 27182697, std::nullopt, std::nullopt},
                                             {"total", 19, 522340047, std::nullopt, std::nullopt}};
  return rows;
}
inline const std::vector<AnovaRow>& table4() {
  static const std::vector<AnovaRow> rows = {{"model", 7, 491174282, 27.02, 0.000},
                                             {"linear", 3, 257988465, 33.11, 0.000},
                                             {"z1", 1, 111892584, 43.08, 0.000},
                                             {"z2", 1, 141982332, 54.67, 0.000},
                                             {"z3", 1, 4113549, 1.58, 0.232},
                                             {"square", 2, 104894405, 20.19, 0.000},
                                             {"z1^2", 1, 51042085, 19.65, 0.001},
                                             {"z2^2", 1, 42933924, 16.53, 0.002},
                                             {"interaction", 2, 128291412, 24.70, 0.000},
                                             {"z1*z2", 1, 117767003, 45.34, 0.000},
                                             {"z1*z3", 1, 10524409, 4.05, 0.067},
                                             {"error", 12, 31165765, std::nullopt, std::nullopt},
                                             {"total", 19, 522340047, std::nullopt, std::nullopt}};
  return rows;
}

}  // namespace takt::paper
