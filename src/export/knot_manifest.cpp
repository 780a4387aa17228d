#include "takt/export/knot_manifest.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/version.hpp"

namespace takt {
namespace {

using Json = nlohmann::ordered_json;

// A lane figure: a number for a profile's one lane, an object keyed by axis for a move.
template <class Get>
Json per_lane(const KnotManifest& m, Get get) {
  if (m.lanes.size() == 1 && m.lanes[0].name == "position") return get(m.lanes[0]);
  Json out = Json::object();
  for (const KnotLaneFigures& l : m.lanes) out[l.name] = get(l);
  return out;
}

Json optional_number(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

const Json& member(const Json& root, const std::string& key, std::string_view source) {
  if (!root.contains(key)) throw InputError(std::string(source) + ": " + key + " is missing");
  return root.at(key);
}

double number_of(const Json& j, const std::string& key, std::string_view source) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw InputError(std::string(source) + ": " + key + " must be a finite number");
  return j.get<double>();
}

std::string string_of(const Json& root, const std::string& key, std::string_view source) {
  const Json& j = member(root, key, source);
  if (!j.is_string()) throw InputError(std::string(source) + ": " + key + " must be a string");
  return j.get<std::string>();
}

// The lane's value of a per-lane key: the number itself for a profile, its axis' entry for a move.
const Json& lane_value(const Json& root, const std::string& key, const std::string& lane, bool single,
                       std::string_view source) {
  const Json& j = member(root, key, source);
  if (single) return j;
  if (!j.is_object() || !j.contains(lane))
    throw InputError(std::string(source) + ": " + key + " must be an object with a key per axis (\"" + lane +
                     "\" is missing)");
  return j.at(lane);
}

std::vector<std::string> lane_names(const Json& root, std::string_view source) {
  const Json& peaks = member(root, "peak_velocity", source);
  if (peaks.is_number()) return {"position"};
  if (!peaks.is_object() || peaks.empty())
    throw InputError(std::string(source) + ": peak_velocity must be a number or an object keyed by axis");
  std::vector<std::string> out;
  for (const auto& [name, value] : peaks.items()) out.push_back(name);
  return out;
}

KnotLaneFigures read_lane(const Json& root, const std::string& name, bool single, std::string_view source) {
  KnotLaneFigures l{.name = name};
  auto number = [&](const char* key) {
    return number_of(lane_value(root, key, name, single, source), key, source);
  };
  auto optional = [&](const char* key) -> std::optional<double> {
    const Json& j = lane_value(root, key, name, single, source);
    if (j.is_null()) return std::nullopt;
    return number_of(j, key, source);
  };
  l.counts_per_unit = optional("counts_per_unit");
  l.final_position = number("final_position");
  l.max_velocity_error = number("max_velocity_error");
  l.max_acceleration_error = number("max_acceleration_error");
  l.peak_velocity = number("peak_velocity");
  l.peak_acceleration = number("peak_acceleration");
  l.peak_deceleration = number("peak_deceleration");
  l.peak_jerk = optional("peak_jerk");
  return l;
}

}  // namespace

std::string format_knot_manifest(const KnotManifest& m) {
  Json j;
  j["format"] = KnotManifest::kFormat;
  j["file"] = m.file;
  j["export"] = m.export_format;
  j["kind"] = m.kind;
  j["interpolation"] = std::string(name_of(kKnotInterpolations, m.interpolation));
  j["unit"] = m.unit;
  j["counts_per_unit"] =
      per_lane(m, [](const KnotLaneFigures& l) { return optional_number(l.counts_per_unit); });
  j["time_base"] = m.time_base;
  j["period"] = optional_number(m.period);
  j["knots"] = m.knots;
  j["travel_time"] = m.travel_time;
  j["tolerance"] = m.tolerance;
  j["final_position"] = per_lane(m, [](const KnotLaneFigures& l) { return Json(l.final_position); });
  j["max_position_error"] = m.max_position_error;
  if (m.lanes.size() > 1 || m.lanes[0].name != "position")
    j["axis_position_error"] =
        per_lane(m, [](const KnotLaneFigures& l) { return Json(l.max_position_error); });
  j["max_velocity_error"] = per_lane(m, [](const KnotLaneFigures& l) { return Json(l.max_velocity_error); });
  j["max_acceleration_error"] =
      per_lane(m, [](const KnotLaneFigures& l) { return Json(l.max_acceleration_error); });
  j["peak_velocity"] = per_lane(m, [](const KnotLaneFigures& l) { return Json(l.peak_velocity); });
  j["peak_acceleration"] = per_lane(m, [](const KnotLaneFigures& l) { return Json(l.peak_acceleration); });
  j["peak_deceleration"] = per_lane(m, [](const KnotLaneFigures& l) { return Json(l.peak_deceleration); });
  j["peak_jerk"] = per_lane(m, [](const KnotLaneFigures& l) { return optional_number(l.peak_jerk); });
  j["sha256"] = m.sha256;
  j["spec_sha256"] = m.spec_sha256;
  j["takt_version"] = version();
  return j.dump(2) + "\n";
}

KnotManifest parse_knot_manifest(std::string_view text, std::string_view source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string(source) + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(std::string(source) + ": not a JSON object");
  if (string_of(j, "format", source) != KnotManifest::kFormat)
    throw InputError(std::string(source) + ": format must be \"" + std::string(KnotManifest::kFormat) + "\"");
  KnotManifest m;
  m.file = string_of(j, "file", source);
  m.export_format = string_of(j, "export", source);
  m.kind = string_of(j, "kind", source);
  const std::string interpolation = string_of(j, "interpolation", source);
  const auto found = value_of(kKnotInterpolations, interpolation);
  if (!found) throw InputError(std::string(source) + ": interpolation \"" + interpolation + "\" is unknown");
  m.interpolation = *found;
  m.unit = string_of(j, "unit", source);
  m.time_base = number_of(member(j, "time_base", source), "time_base", source);
  const Json& knots = member(j, "knots", source);
  if (!knots.is_number_integer() || knots.get<long long>() < 2)
    throw InputError(std::string(source) + ": knots must be an integer >= 2");
  m.knots = knots.get<long long>();
  m.travel_time = number_of(member(j, "travel_time", source), "travel_time", source);
  m.tolerance = number_of(member(j, "tolerance", source), "tolerance", source);
  m.max_position_error = number_of(member(j, "max_position_error", source), "max_position_error", source);
  if (const Json& p = member(j, "period", source); !p.is_null()) m.period = number_of(p, "period", source);
  const std::vector<std::string> names = lane_names(j, source);
  const bool single = names.size() == 1 && names[0] == "position";
  for (const std::string& name : names) m.lanes.push_back(read_lane(j, name, single, source));
  m.sha256 = string_of(j, "sha256", source);
  m.spec_sha256 = string_of(j, "spec_sha256", source);
  return m;
}

}  // namespace takt
