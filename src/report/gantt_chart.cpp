#include "takt/report/gantt_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "takt/error.hpp"
#include "takt/report/table.hpp"

namespace takt {
namespace {

// The chart's layout [px].
constexpr double kChartWidth = 960.0;
constexpr double kLabelWidth = 110.0;
constexpr double kRowHeight = 28.0;
constexpr double kBarInset = 4.0;
constexpr double kTopMargin = 40.0;
constexpr double kAxisHeight = 36.0;
constexpr double kRightMargin = 20.0;
// A bar narrower than this carries no wafer label [px].
constexpr double kLabelledBar = 18.0;
// Time ticks: about this many across the chart.
constexpr double kTicks = 10.0;

// Each activity's colour; others grey.
constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kActivityColours{
    {{"process", "#4e79a7"},
     {"wait", "#e15759"},
     {"loaded", "#59a14f"},
     {"carry", "#8cd17d"},
     {"empty", "#bab0ac"},
     {"swap", "#f28e2b"}}};
constexpr std::string_view kOtherActivityColour = "#9c755f";
constexpr std::string_view kRobot = "robot";

std::string_view colour_of(std::string_view activity) {
  for (const auto& [name, colour] : kActivityColours) {
    if (name == activity) return colour;
  }
  return kOtherActivityColour;
}

std::vector<std::string> resources_of(const std::vector<GanttActivity>& activities) {
  std::vector<std::string> rows;
  for (const GanttActivity& a : activities) {
    if (a.resource != kRobot && std::find(rows.begin(), rows.end(), a.resource) == rows.end())
      rows.push_back(a.resource);
  }
  rows.emplace_back(kRobot);
  return rows;
}

// A round tick step near span / kTicks: 1, 2 or 5 times a power of ten.
double tick_step(double span) {
  const double raw = span / kTicks;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

std::string number(double v) {
  return format_number(std::round(v * 100.0) / 100.0);
}

}  // namespace

std::string gantt_csv(const std::vector<GanttActivity>& activities) {
  std::string out = "resource,start,end,activity,wafer\n";
  for (const GanttActivity& a : activities) {
    out += a.resource + "," + format_number(a.start) + "," + format_number(a.end) + "," + a.activity + "," +
           (a.wafer ? std::to_string(*a.wafer) : std::string()) + "\n";
  }
  return out;
}

std::string gantt_svg(const std::vector<GanttActivity>& activities, double span, std::string_view title) {
  const std::vector<std::string> rows = resources_of(activities);
  const double plot = kChartWidth - kLabelWidth - kRightMargin;
  const double height = kTopMargin + kRowHeight * double(rows.size()) + kAxisHeight;
  const double scale = span > 0.0 ? plot / span : 0.0;
  const auto x_of = [&](double t) { return kLabelWidth + t * scale; };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(kChartWidth) +
                    "\" height=\"" + number(height) + "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + number(kLabelWidth) + "\" y=\"24\" font-size=\"15\">" +
         html_escape(std::string(title)) + "</text>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = kTopMargin + kRowHeight * double(r);
    svg += "<text x=\"" + number(kLabelWidth - 8.0) + "\" y=\"" + number(y + kRowHeight * 0.65) +
           "\" font-size=\"12\" text-anchor=\"end\">" + html_escape(rows[r]) + "</text>\n";
    svg += "<line x1=\"" + number(kLabelWidth) + "\" x2=\"" + number(kLabelWidth + plot) + "\" y1=\"" +
           number(y + kRowHeight) + "\" y2=\"" + number(y + kRowHeight) + "\" stroke=\"#dddddd\"/>\n";
  }
  for (const GanttActivity& a : activities) {
    const auto row = std::size_t(std::find(rows.begin(), rows.end(), a.resource) - rows.begin());
    const double y = kTopMargin + kRowHeight * double(row) + kBarInset;
    const double x = x_of(a.start), w = std::max(0.0, x_of(a.end) - x);
    svg += "<rect x=\"" + number(x) + "\" y=\"" + number(y) + "\" width=\"" + number(w) + "\" height=\"" +
           number(kRowHeight - 2.0 * kBarInset) + "\" fill=\"" + std::string(colour_of(a.activity)) +
           "\" stroke=\"white\" stroke-width=\"0.5\"><title>" + html_escape(a.resource + ": " + a.activity) +
           (a.wafer ? " (wafer " + std::to_string(*a.wafer) + ")" : std::string()) + ", " +
           format_number(a.start) + "–" + format_number(a.end) + " s</title></rect>\n";
    if (a.wafer && w >= kLabelledBar)
      svg += "<text x=\"" + number(x + w / 2.0) + "\" y=\"" + number(y + kRowHeight * 0.5) +
             "\" font-size=\"10\" text-anchor=\"middle\" fill=\"white\">" + std::to_string(*a.wafer) +
             "</text>\n";
  }
  const double axis_y = kTopMargin + kRowHeight * double(rows.size());
  if (span > 0.0) {
    const double step = tick_step(span);
    for (double t = 0.0; t <= span + 1e-9 * span; t += step) {
      svg += "<line x1=\"" + number(x_of(t)) + "\" x2=\"" + number(x_of(t)) + "\" y1=\"" + number(axis_y) +
             "\" y2=\"" + number(axis_y + 5.0) + "\" stroke=\"black\"/>\n";
      svg += "<text x=\"" + number(x_of(t)) + "\" y=\"" + number(axis_y + 18.0) +
             "\" font-size=\"11\" text-anchor=\"middle\">" + number(t) + "</text>\n";
    }
  }
  svg += "<text x=\"" + number(kLabelWidth + plot / 2.0) + "\" y=\"" + number(axis_y + 32.0) +
         "\" font-size=\"12\" text-anchor=\"middle\">time [s]</text>\n</svg>\n";
  return svg;
}

}  // namespace takt
