#include "takt/sweep/sweep_results.hpp"

#include <algorithm>
#include <map>
#include <unordered_set>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/report/html_report.hpp"
#include "takt/sweep/sweep_command.hpp"
#include "takt/version.hpp"

namespace takt {
namespace {

using Json = nlohmann::ordered_json;

// What describes the run rather than the case: left out of the table.
constexpr std::array<std::string_view, 3> kRunKeys{"wall_time", "threads", "takt_version"};
constexpr std::array<std::string_view, 2> kStatusColumns{"status", "message"};

void drop_run_keys(Json& value) {
  if (value.is_object()) {
    for (const std::string_view key : kRunKeys) value.erase(std::string(key));
    for (auto& [key, item] : value.items()) drop_run_keys(item);
  } else if (value.is_array()) {
    for (Json& item : value) drop_run_keys(item);
  }
}

// Nested keys joined by dots, arrays by index: every scalar of a summary under its column's name.
void flatten(const Json& value, const std::string& name,
             std::vector<std::pair<std::string, const Json*>>& out) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) flatten(item, name.empty() ? key : name + "." + key, out);
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) flatten(value[i], name + "." + std::to_string(i), out);
  } else {
    out.emplace_back(name, &value);
  }
}

std::string cell_text(const Json& value) {
  if (value.is_null()) return {};
  if (value.is_string()) return csv_field(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return value.dump();
  return format_number(value.get<double>());
}

std::string status_of(const CaseResult& r) {
  return r.outcome.ok ? "ok" : "failed";
}

std::vector<std::vector<std::pair<std::string, const Json*>>> flattened(std::span<const CaseResult> results) {
  std::vector<std::vector<std::pair<std::string, const Json*>>> rows(results.size());
  for (std::size_t i = 0; i < results.size(); ++i) flatten(results[i].figures, "", rows[i]);
  return rows;
}

// The figures' columns in the order they first appear, case by case.
std::vector<std::string> figure_columns(
    const std::vector<std::vector<std::pair<std::string, const Json*>>>& rows) {
  std::vector<std::string> columns;
  std::unordered_set<std::string> seen;
  for (const auto& row : rows) {
    for (const auto& [name, value] : row) {
      if (seen.insert(name).second) columns.push_back(name);
    }
  }
  return columns;
}

Json value_json(const SweepValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

// The plotted figure of a case, where its summary has it as a number: the column of that name.
std::optional<double> plotted(const CaseResult& r, const std::string& plot) {
  std::vector<std::pair<std::string, const Json*>> cells;
  flatten(r.figures, "", cells);
  for (const auto& [name, value] : cells) {
    if (name == plot && value->is_number()) return value->get<double>();
  }
  return std::nullopt;
}

std::optional<double> number_of(const SweepValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return double(*i);
  return std::nullopt;
}

// A key as a figure shows it: gnuplot reads '_' as a subscript.
std::string label(const std::string& key) {
  std::string text = key;
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

std::string figure_id(const std::string& key) {
  std::string id;
  for (const char c : key) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return id;
}

// The plotted figure against one varied key: with two keys, a curve for each value of the other.
std::optional<ReportFigure> figure_against(const SweepSpec& spec, std::span<const CaseResult> results,
                                           std::size_t axis) {
  ReportFigure f;
  const std::string& key = spec.vary[axis].key.key;
  f.id = figure_id(spec.plot) + "_vs_" + figure_id(key);
  f.title = label(spec.plot) + " against " + label(key);
  f.caption = "Each case that ended well; " + std::to_string(results.size()) + " cases in all.";
  f.columns = {key, spec.plot};
  f.panels.push_back({0, 1, label(key), label(spec.plot)});
  const bool by_other = spec.vary.size() == 2;
  std::map<std::string, std::vector<std::vector<double>>> series;
  std::vector<std::string> order;
  for (const CaseResult& r : results) {
    const auto x = number_of(r.values.values[axis]);
    const auto y = plotted(r, spec.plot);
    if (!x || !y) continue;
    const std::string name =
        by_other ? label(spec.vary[1 - axis].key.key) + " = " + value_text(r.values.values[1 - axis])
                 : std::string("cases");
    if (!series.contains(name)) order.push_back(name);
    series[name].push_back({*x, *y});
  }
  if (order.empty()) return std::nullopt;  // no case has the figure: nothing to plot
  for (const std::string& name : order) {
    auto& points = series[name];
    std::sort(points.begin(), points.end());
    f.series.push_back({name,
                        spec.sampling.kind == SamplingKind::kGrid ? FigureSeries::Style::kLinesPoints
                                                                  : FigureSeries::Style::kLargePoints,
                        points});
  }
  return f;
}

std::optional<ReportFigure> heat_map(const SweepSpec& spec, std::span<const CaseResult> results) {
  ReportFigure f;
  const std::string& x = spec.vary[0].key.key;
  const std::string& y = spec.vary[1].key.key;
  f.id = figure_id(spec.plot) + "_heat_map";
  f.title = label(spec.plot) + " over " + label(x) + " and " + label(y);
  f.caption = "Each case that ended well, coloured by " + spec.plot + ".";
  f.columns = {x, y, spec.plot};
  FigurePanel panel{0, 1, label(x), label(y)};
  panel.colour = 2;
  panel.colour_label = label(spec.plot);
  f.panels.push_back(panel);
  FigureSeries cases{"cases", FigureSeries::Style::kLargePoints, {}};
  for (const CaseResult& r : results) {
    const auto a = number_of(r.values.values[0]);
    const auto b = number_of(r.values.values[1]);
    const auto v = plotted(r, spec.plot);
    if (a && b && v) cases.points.push_back({*a, *b, *v});
  }
  if (cases.points.empty()) return std::nullopt;
  f.series.push_back(cases);
  return f;
}

// "wafers_per_hour runs from 180.2 (case 0006: …) to 199.7 (case 0049: …)": where the figure is least and
// most.
std::optional<std::string> plotted_range(const SweepSpec& spec, std::span<const CaseResult> results) {
  const CaseResult *least = nullptr, *most = nullptr;
  for (const CaseResult& r : results) {
    const auto v = plotted(r, spec.plot);
    if (!v) continue;
    if (least == nullptr || *v < *plotted(*least, spec.plot)) least = &r;
    if (most == nullptr || *v > *plotted(*most, spec.plot)) most = &r;
  }
  if (least == nullptr) return std::nullopt;
  const auto where = [&](const CaseResult& r) {
    std::string text = format_number(*plotted(r, spec.plot)) + " (case " + case_name(r.values.index);
    for (std::size_t a = 0; a < spec.vary.size(); ++a)
      text += (a == 0 ? ": " : ", ") + spec.vary[a].key.key + " = " + value_text(r.values.values[a]);
    return text + ")";
  };
  return spec.plot + " runs from " + where(*least) + " to " + where(*most) + ".";
}

bool numeric_axis(const SweepAxis& axis) {
  return std::all_of(axis.values.begin(), axis.values.end(),
                     [](const SweepValue& v) { return number_of(v).has_value(); }) ||
         axis.range.has_value();
}

Report sweep_report(const SweepSpec& spec, std::span<const CaseResult> results, const Json& summary) {
  Report report;
  report.title = "takt sweep: " + spec.command + " over " + spec.base.string();
  report.summary.id = "summary";
  report.summary.title = "Summary";
  report.summary.paragraphs.push_back(html_paragraph(std::to_string(summary["cases"].get<int>()) +
                                                     " cases: " + std::to_string(summary["ok"].get<int>()) +
                                                     " ok, " + std::to_string(summary["failed"].get<int>()) +
                                                     " failed. The table is results.csv, one row a case."));
  if (const auto range = plotted_range(spec, results))
    report.summary.paragraphs.push_back(html_paragraph(*range));
  ReportSection figures{"figures", label(spec.plot), {}, {}, {}};
  const auto add = [&](std::optional<ReportFigure> f) {
    if (f) figures.figures.push_back(std::move(*f));
  };
  for (std::size_t a = 0; a < spec.vary.size(); ++a) {
    if (numeric_axis(spec.vary[a])) add(figure_against(spec, results, a));
  }
  if (spec.vary.size() == 2 && numeric_axis(spec.vary[0]) && numeric_axis(spec.vary[1]))
    add(heat_map(spec, results));
  if (figures.figures.empty())
    figures.paragraphs.push_back(
        html_paragraph("No case has " + spec.plot + " as a number: nothing to plot."));
  report.sections.push_back(figures);
  return report;
}

}  // namespace

Json case_figures(const SweepSpec& spec, const std::filesystem::path& folder) {
  const SweepCommand& command = sweep_command(spec.command, "command");
  const std::filesystem::path file = folder / command.summary;
  Json figures;
  try {
    figures = Json::parse(read_text_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not the JSON its command writes (" + e.what() + ")");
  }
  drop_run_keys(figures);
  return figures;
}

std::string results_csv(const SweepSpec& spec, std::span<const CaseResult> results) {
  const auto rows = flattened(results);
  const std::vector<std::string> figures = figure_columns(rows);
  std::string csv = "case";
  for (const SweepAxis& a : spec.vary) csv += "," + csv_field(a.key.key);
  for (const std::string_view c : kStatusColumns) csv += "," + std::string(c);
  for (const std::string& c : figures) csv += "," + csv_field(c);
  csv += '\n';
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    csv += case_name(r.values.index);
    for (const SweepValue& v : r.values.values) csv.append(",").append(csv_field(value_text(v)));
    csv.append(",").append(status_of(r)).append(",").append(csv_field(r.outcome.message));
    std::map<std::string_view, const Json*> cells;
    for (const auto& [name, value] : rows[i]) cells.emplace(name, value);
    for (const std::string& c : figures) {
      const auto cell = cells.find(c);
      csv += ',';
      if (cell != cells.end()) csv += cell_text(*cell->second);
    }
    csv += '\n';
  }
  return csv;
}

Json results_records(const SweepSpec& spec, std::span<const CaseResult> results) {
  Json records = Json::array();
  for (const CaseResult& r : results) {
    Json record;
    record["case"] = case_name(r.values.index);
    for (std::size_t a = 0; a < spec.vary.size(); ++a)
      record[spec.vary[a].key.key] = value_json(r.values.values[a]);
    record["status"] = status_of(r);
    record["message"] = r.outcome.message;
    if (r.figures.is_object()) {
      for (const auto& [key, value] : r.figures.items()) record[key] = value;
    }
    records.push_back(record);
  }
  return records;
}

Json sweep_json(const SweepSpec& spec, std::span<const CaseResult> results, double wall_time) {
  Json sweep;
  sweep["base"] = spec.base.generic_string();
  sweep["command"] = spec.command;
  Json args = Json::object();
  for (const SweepArg& a : spec.args) args[a.name] = value_json(a.value);
  sweep["args"] = args;
  sweep["plot"] = spec.plot;
  sweep["timeout"] = spec.timeout ? Json(*spec.timeout) : Json(nullptr);
  sweep["vary"] = Json::array();
  for (const SweepAxis& a : spec.vary) {
    Json axis{{"key", a.key.key}};
    if (a.range) axis["range"] = {a.range->first, a.range->second};
    if (!a.values.empty()) {
      axis["values"] = Json::array();
      for (const SweepValue& v : a.values) axis["values"].push_back(value_json(v));
    }
    sweep["vary"].push_back(axis);
  }
  sweep["sampling"] = {{"kind", name_of(kSamplingKinds, spec.sampling.kind)}, {"seed", spec.sampling.seed}};
  if (spec.sampling.kind == SamplingKind::kLatinHypercube) sweep["sampling"]["count"] = spec.sampling.count;
  const auto ok =
      std::count_if(results.begin(), results.end(), [](const CaseResult& r) { return r.outcome.ok; });
  Json out;
  out["sweep"] = sweep;
  out["takt_version"] = version();
  out["cases"] = results.size();
  out["ok"] = ok;
  out["failed"] = std::ptrdiff_t(results.size()) - ok;
  out["wall_time"] = wall_time;
  return out;
}

void write_sweep_results(const SweepSpec& spec, std::span<const CaseResult> results, double wall_time,
                         const std::filesystem::path& dir, bool with_figures) {
  const Json summary = sweep_json(spec, results, wall_time);
  write_report(sweep_report(spec, results, summary), dir / "report", with_figures);
  write_file_atomically(dir / "sweep.json", summary.dump(2) + "\n", "--out");
  write_file_atomically(dir / "results.csv", results_csv(spec, results), "--out");
}

}  // namespace takt
