#include "spectrum.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "takt/error.hpp"
#include "takt/io/atomic_file.hpp"
#include "takt/io/csv_table.hpp"
#include "takt/profile/sampling.hpp"
#include "takt/sim/spectrum.hpp"
#include "takt/spec/profile_file.hpp"

namespace takt::cli {
namespace {

std::pair<double, double> parse_band(const std::string& text) {
  const auto colon = text.find(':');
  try {
    if (colon != std::string::npos) {
      size_t used1 = 0, used2 = 0;
      const double f1 = std::stod(text.substr(0, colon), &used1);
      const double f2 = std::stod(text.substr(colon + 1), &used2);
      if (used1 == colon && used2 == text.size() - colon - 1 && std::isfinite(f1) && std::isfinite(f2))
        return {f1, f2};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--band must be F1:F2 in Hz, e.g. 11.5:12.5 (got '" + text + "')");
}

}  // namespace

CLI::App* add_spectrum(CLI::App& app, SpectrumOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "spectrum",
      "Energy spectrum of a profile's velocity or acceleration (FFT, |X|^2) and its energy in a band");
  cmd->add_option("spec", options.spec, "Profile spec (TOML)")->required();
  cmd->add_option("--signal", options.signal, "velocity (default) or acceleration")
      ->check(CLI::IsMember({"velocity", "acceleration"}));
  cmd->add_option("--band", options.band, "Band F1:F2 [Hz], e.g. 11.5:12.5")->required();
  cmd->add_option("--rate", options.rate, "Sampling rate [Hz]")->capture_default_str();
  cmd->add_option("--resolution", options.resolution, "Zero-pad to this bin width [Hz]")
      ->capture_default_str();
  cmd->add_flag("--hann", options.hann, "Apply a Hann window (a rest-to-rest profile needs none)");
  cmd->add_option("--out", options.out, "Folder for spectrum.csv (frequency,energy)");
  return cmd;
}

int run_spectrum(const SpectrumOptions& options) {
  const auto [f1, f2] = parse_band(options.band);
  const Profile profile = rest_to_rest(load_profile_spec(options.spec), options.spec, "takt spectrum");
  std::vector<double> signal;
  const bool velocity = options.signal == "velocity";
  for (const Sample& s : sample(profile, options.rate))
    signal.push_back(velocity ? s.state.velocity : s.state.acceleration);
  const Spectrum spectrum =
      energy_spectrum({signal}, options.rate, {.hann = options.hann, .resolution = options.resolution});
  nlohmann::ordered_json out;
  out["signal"] = options.signal;
  out["band"] = {f1, f2};
  out["band_energy"] = band_energy(spectrum, f1, f2);
  out["resolution"] = spectrum.resolution;
  out["rate"] = options.rate;
  out["hann"] = options.hann;
  if (!options.out.empty()) {
    std::string csv = "frequency,energy\n";
    for (size_t k = 0; k < spectrum.frequency.size(); ++k)
      append_csv_row(csv, {spectrum.frequency[k], spectrum.energy[k]});
    create_output_folder(options.out, "--out");
    write_file_atomically(std::filesystem::path(options.out) / "spectrum.csv", csv, "--out");
  }
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace takt::cli
