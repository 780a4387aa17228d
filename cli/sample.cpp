#include "sample.hpp"

#include "takt/io/profile_spec.hpp"
#include "takt/io/trajectory_csv.hpp"

namespace takt::cli {

CLI::App* add_sample(CLI::App& app, SampleOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "sample",
      "Write the trajectory as CSV (t,position,velocity,acceleration,jerk) at t = k/rate, with a last "
      "row at exactly the travel time where position = distance. The file appears whole or not at all.");
  cmd->add_option("spec", options.spec, "Profile spec (TOML), see docs/profile-spec.md")->required();
  cmd->add_option("--rate", options.rate, "Sampling rate [Hz], e.g. 10000 for a 10 kHz servo")->required();
  cmd->add_option("--out", options.out, "Output CSV file")->required();
  return cmd;
}

int run_sample(const SampleOptions& options) {
  const Profile profile = load_profile_spec(options.spec);
  write_trajectory_csv(profile, options.rate, options.out);
  return 0;
}

}  // namespace takt::cli
