#include "takt/export/knot_file.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "takt/error.hpp"

namespace takt {
namespace {

// A lane named "position" is a profile's: its columns carry no prefix.
constexpr std::string_view kProfileLane = "position";

std::string column(const std::string& lane, std::string_view quantity) {
  if (lane == kProfileLane) return std::string(quantity);
  return lane + "_" + std::string(quantity);
}

std::vector<std::string> knot_cells(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.emplace_back(
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// The lanes a header names, and whether it carries accelerations; empty when it is no knot header.
std::pair<std::vector<std::string>, KnotInterpolation> read_header(std::string_view header) {
  const std::vector<std::string> cells = knot_cells(header);
  for (const KnotInterpolation interpolation :
       {KnotInterpolation::kCubicHermite, KnotInterpolation::kQuinticHermite}) {
    const std::size_t group = interpolation == KnotInterpolation::kCubicHermite ? 2 : 3;
    if (cells.size() < 1 + group || cells[0] != "t" || (cells.size() - 1) % group != 0) continue;
    std::vector<std::string> lanes;
    for (std::size_t i = 1; i < cells.size(); i += group) lanes.push_back(cells[i]);
    if (knot_columns(lanes, interpolation) == cells) return {lanes, interpolation};
  }
  return {{}, KnotInterpolation::kCubicHermite};
}

double parse_cell(const std::string& cell, std::string_view name, long long line) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (ec != std::errc() || end != cell.data() + cell.size() || !std::isfinite(v))
    throw InputError(std::string(name) + ":" + std::to_string(line) + ": \"" + cell +
                     "\" is not a finite number");
  return v;
}

}  // namespace

std::vector<std::string> knot_columns(std::span<const std::string> lane_names,
                                      KnotInterpolation interpolation) {
  std::vector<std::string> out{"t"};
  for (const std::string& lane : lane_names) {
    out.push_back(lane);
    out.push_back(column(lane, "velocity"));
    if (interpolation == KnotInterpolation::kQuinticHermite) out.push_back(column(lane, "acceleration"));
  }
  return out;
}

bool is_knot_header(std::string_view header) {
  return !read_header(header).first.empty();
}

std::string format_knot_csv(const KnotFile& file, std::span<const double> scale) {
  const KnotTable& t = file.table;
  const bool quintic = t.interpolation == KnotInterpolation::kQuinticHermite;
  std::string out;
  const std::vector<std::string> columns = knot_columns(file.lane_names, t.interpolation);
  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? "," : "") + columns[c];
  out += '\n';
  for (std::size_t i = 0; i < t.knots(); ++i) {
    out += format_number(t.times[i]);
    for (std::size_t l = 0; l < t.lanes.size(); ++l) {
      const State& s = t.lanes[l][i];
      out.append(",").append(format_number(scale[l] * s.position)).append(",");
      out.append(format_number(scale[l] * s.velocity));
      if (quintic) out.append(",").append(format_number(scale[l] * s.acceleration));
    }
    out += '\n';
  }
  return out;
}

KnotFile parse_knot_csv(std::string_view text, std::string_view name) {
  std::istringstream in{std::string(text)};
  std::string line;
  if (!std::getline(in, line))
    throw InputError(std::string(name) + ":1: empty file (a knot header is required)");
  auto [lanes, interpolation] = read_header(line);
  if (lanes.empty())
    throw InputError(std::string(name) +
                     ":1: not a knot file header (t,position,velocity[,acceleration] or " +
                     "t,r,r_velocity,…): \"" + line + "\"");
  KnotFile file{lanes, {interpolation, {}, std::vector<std::vector<State>>(lanes.size())}};
  const std::size_t width = knot_columns(lanes, interpolation).size();
  const bool quintic = interpolation == KnotInterpolation::kQuinticHermite;
  for (long long number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> cells = knot_cells(line);
    if (cells.size() != width)
      throw InputError(std::string(name) + ":" + std::to_string(number) + ": " +
                       std::to_string(cells.size()) + " columns, the header has " + std::to_string(width));
    file.table.times.push_back(parse_cell(cells[0], name, number));
    std::size_t c = 1;
    for (auto& lane : file.table.lanes) {
      State s;
      s.position = parse_cell(cells[c++], name, number);
      s.velocity = parse_cell(cells[c++], name, number);
      if (quintic) s.acceleration = parse_cell(cells[c++], name, number);
      lane.push_back(s);
    }
  }
  if (!text.empty() && text.back() != '\n')
    throw InputError(std::string(name) + ": the last line has no newline (a cut file?)");
  return file;
}

}  // namespace takt
