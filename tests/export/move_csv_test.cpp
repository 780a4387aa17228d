// The sampled move as a controller or a script reads it: the header, rows at k/rate and a last row
// at exactly the travel time at the target; each row's wafer columns recomputed from its own axis
// columns; positions the integrals of the velocities.
#include "takt/export/move_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/paper_moves.hpp"
#include "support/polar_wafer.hpp"
#include "takt/io/sha256.hpp"
#include "takt/spec/move_file.hpp"

namespace takt {
namespace {

constexpr double kRate = 2000.0;  // Hz: fine enough for the trapezoid rule to close to 1e-3 mm
using test::kPaperFriction;

// The rows after the header, read with strtod (which takes the "inf" of a still wafer's margin).
struct Rows {
  std::vector<std::vector<double>> rows;
};
Rows rows_of(const std::string& text) {
  Rows out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    const char* p = line.c_str();
    while (*p != '\0') {
      char* end = nullptr;
      row.push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
      if (end == p && *p != '\0') break;
    }
    EXPECT_EQ(row.size(), kMoveCsvColumns) << line;
    out.rows.push_back(row);
  }
  return out;
}

Move example_move() {
  return load_move(std::filesystem::path(TAKT_EXAMPLES_DIR) / "move.toml");
}

class MoveCsv : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_folder("move-csv"); }
  std::filesystem::path dir_;
};

TEST_F(MoveCsv, RowsCloseOnTheTargetAndRecomputeFromTheirOwnColumns) {
  const Move move = example_move();
  const auto path = dir_ / "m.csv";
  const TrajectoryExport written = write_move_csv(move, kRate, path);
  const Rows table = rows_of(test::text_of(path));
  ASSERT_EQ(test::text_of(path).substr(0, kMoveCsvHeader.size()), kMoveCsvHeader);
  ASSERT_EQ(table.rows.size(), std::size_t(written.samples));
  EXPECT_EQ(written.sha256, sha256_of_file(path));
  const auto& last = table.rows.back();
  EXPECT_EQ(last[0], move.duration());
  EXPECT_EQ(last[1], move.target()[Axis::kR]);
  EXPECT_EQ(last[2], move.target()[Axis::kTheta]);
  EXPECT_EQ(last[3], move.target()[Axis::kZ]);
  std::array<double, 3> integral{table.rows[0][1], table.rows[0][2], table.rows[0][3]};
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto& row = table.rows[k];
    if (k + 1 < table.rows.size()) EXPECT_DOUBLE_EQ(row[0], double(k) / kRate);
    const double r = row[1], th = row[2], dr = row[4], dth = row[5], ddz = row[9];
    const double a = test::horizontal_acceleration(r, dr, row[7], dth, row[8]);
    EXPECT_NEAR(row[12], a, 1e-9 * (1.0 + a));
    EXPECT_NEAR(row[10], r * std::cos(th), 1e-9 * r);
    EXPECT_NEAR(row[11], r * std::sin(th), 1e-9 * r);
    if (a > 0.0) EXPECT_NEAR(row[13], kPaperFriction * (kStandardGravityMm + ddz) / a, 1e-9 * row[13]);
    if (a == 0.0) EXPECT_TRUE(std::isinf(row[13]));
    if (k == 0) continue;
    const auto& prev = table.rows[k - 1];
    for (std::size_t axis = 0; axis < 3; ++axis) {
      integral[axis] += 0.5 * (row[0] - prev[0]) * (row[4 + axis] + prev[4 + axis]);
      EXPECT_NEAR(row[1 + axis], integral[axis], 2e-3 * (1.0 + std::abs(row[1 + axis]))) << k << " " << axis;
    }
  }
}

TEST_F(MoveCsv, ABadRateWritesNothing) {
  const auto path = dir_ / "m.csv";
  test::expect_input_error([&] { (void)write_move_csv(example_move(), -5.0, path); }, {"--rate", "> 0"});
  test::expect_input_error([&] { (void)write_move_csv(example_move(), 1e12, path); }, {"--rate", "at most"});
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace takt
