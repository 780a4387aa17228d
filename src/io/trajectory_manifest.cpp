#include "takt/io/trajectory_manifest.hpp"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/version.hpp"

namespace takt {
namespace {

using Json = nlohmann::ordered_json;

const Json& member(const Json& root, const char* key, Json::value_t type, std::string_view source) {
  const auto it = root.find(key);
  if (it == root.end()) throw InputError(std::string(source) + ": " + key + " is missing");
  const bool number = type == Json::value_t::number_float;
  const bool ok = number ? it->is_number()
                         : it->type() == type || (type == Json::value_t::number_unsigned &&
                                                  it->is_number_integer() && *it >= 0);
  if (!ok) throw InputError(std::string(source) + ": " + key + " has the wrong type");
  return *it;
}

double finite(const Json& root, const char* key, std::string_view source) {
  const double v = member(root, key, Json::value_t::number_float, source).get<double>();
  if (!std::isfinite(v)) throw InputError(std::string(source) + ": " + key + " must be finite");
  return v;
}

Json rates_json(const EndRates1D& r) {
  return Json{{"velocity", r.velocity}, {"acceleration", r.acceleration}};
}

// A `start` or `target` object, or none when the key is absent.
std::optional<EndRates1D> read_rates(const Json& root, const char* key, std::string_view source) {
  if (!root.contains(key)) return std::nullopt;
  const Json& table = member(root, key, Json::value_t::object, source);
  const std::string where = std::string(source) + ": " + key;
  return EndRates1D{finite(table, "velocity", where), finite(table, "acceleration", where)};
}

}  // namespace

std::string format_trajectory_manifest(const TrajectoryManifest& m) {
  Json j;
  j["format"] = TrajectoryManifest::kFormat;
  j["file"] = m.file;
  j["kind"] = m.kind;
  j["columns"] = {"t", "position", "velocity", "acceleration", "jerk"};
  j["rate"] = m.rate;
  j["samples"] = m.samples;
  j["travel_time"] = m.travel_time;
  j["distance"] = m.distance;
  j["final_position"] = m.final_position;
  j["sha256"] = m.sha256;
  j["spec_sha256"] = m.spec_sha256;
  j["peak_velocity"] = m.peak_velocity;
  j["peak_acceleration"] = m.peak_acceleration;
  j["peak_deceleration"] = m.peak_deceleration;
  j["peak_jerk"] = m.peak_jerk ? Json(*m.peak_jerk) : Json(nullptr);
  if (m.start) j["start"] = rates_json(*m.start);
  if (m.target) j["target"] = rates_json(*m.target);
  j["takt_version"] = version();
  return j.dump(2) + "\n";
}

TrajectoryManifest parse_trajectory_manifest(std::string_view text, std::string_view source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(std::string(source) + ": not JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception& e) {
    // A number too large for any C++ type (found by fuzzing: out_of_range, not parse_error).
    throw InputError(std::string(source) + ": not a sidecar: " + e.what());
  }
  if (!j.is_object()) throw InputError(std::string(source) + ": not a JSON object");
  const std::string format = member(j, "format", Json::value_t::string, source).get<std::string>();
  if (format != TrajectoryManifest::kFormat) {
    throw InputError(std::string(source) + ": format is \"" + format + "\", expected \"" +
                     std::string(TrajectoryManifest::kFormat) + "\"");
  }
  TrajectoryManifest m;
  m.file = member(j, "file", Json::value_t::string, source).get<std::string>();
  m.kind = member(j, "kind", Json::value_t::string, source).get<std::string>();
  m.rate = finite(j, "rate", source);
  const auto samples = member(j, "samples", Json::value_t::number_unsigned, source).get<std::uint64_t>();
  if (samples > std::uint64_t(kMaxSamples))
    throw InputError(std::string(source) + ": samples must be at most 1e8");
  m.samples = (long long)samples;
  m.travel_time = finite(j, "travel_time", source);
  m.distance = finite(j, "distance", source);
  m.final_position = finite(j, "final_position", source);
  m.sha256 = member(j, "sha256", Json::value_t::string, source).get<std::string>();
  m.spec_sha256 = member(j, "spec_sha256", Json::value_t::string, source).get<std::string>();
  m.peak_velocity = finite(j, "peak_velocity", source);
  m.peak_acceleration = finite(j, "peak_acceleration", source);
  m.peak_deceleration = finite(j, "peak_deceleration", source);
  if (!j.contains("peak_jerk")) throw InputError(std::string(source) + ": peak_jerk is missing");
  if (!j["peak_jerk"].is_null()) m.peak_jerk = finite(j, "peak_jerk", source);
  m.start = read_rates(j, "start", source);
  m.target = read_rates(j, "target", source);
  if (m.start.has_value() != m.target.has_value())
    throw InputError(std::string(source) +
                     ": start and target come together (a motion with boundary states)");
  if (!(m.rate > 0.0)) throw InputError(std::string(source) + ": rate must be > 0");
  if (m.sha256.size() != 64) throw InputError(std::string(source) + ": sha256 must be 64 hex digits");
  return m;
}

TrajectoryManifest load_trajectory_manifest(const std::filesystem::path& path) {
  return parse_trajectory_manifest(read_text_file(path), path.string());
}

std::filesystem::path manifest_path(const std::filesystem::path& csv) {
  std::filesystem::path p = csv;
  p += ".json";
  return p;
}

}  // namespace takt
