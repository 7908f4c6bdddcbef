// routegraph degrade IN.log --seed S -o OUT.log [--csv]
// Realistic odometry for a ground-truth drive: the motion between its poses with odometry error,
// its side ranges and times kept (simulation::degrade, docs/evaluation.md).
#include <filesystem>
#include <optional>
#include <sstream>

#include "commands/commands.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/simulation/degrade.hpp"

namespace routegraph::cli {
namespace {

struct DegradeOptions {
  std::string input, output;
  std::uint64_t seed = 1;
  bool csv = false;
  double error_scale = 1.0;
  std::optional<double> turn_noise;  // deg per sqrt(deg), before --error-scale
  int beams = 37;  // 5 degree steps: side beams at -90/+90, small files
};

int run_degrade(const DegradeOptions& options, const Context& context) {
  const drives::Drive truth = drives::read_drive(options.input);
  simulation::OdometryError error = simulation::paper_sized_error();
  if (options.turn_noise) error.turn_noise_sd_deg_per_sqrt_deg = *options.turn_noise;
  for (double* sd : {&error.distance_scale_sd, &error.distance_noise_sd, &error.heading_drift_sd_deg_per_m,
                     &error.heading_noise_sd_deg, &error.turn_scale_sd, &error.turn_noise_sd_deg_per_sqrt_deg})
    *sd *= options.error_scale;
  drives::Drive degraded = simulation::degrade(truth, error, options.seed);
  degraded.source = options.input;

  std::ostringstream out;
  const bool csv = options.csv || std::filesystem::path(options.output).extension() == ".csv";
  if (csv) drives::write_csv(degraded, out);
  else drives::write_carmen(degraded, out, options.beams);
  io::write_file_atomic(options.output, out.str());
  const double driven = truth.driven_distance();
  const double end_error = simulation::end_error_m(truth, degraded);
  note(context, "degraded " + std::to_string(truth.samples.size()) + " samples over " + format_fixed(driven, 1) +
                    " m (seed " + std::to_string(options.seed) + "): odometry ends " + format_fixed(end_error, 1) +
                    " m from the truth (" + format_fixed(driven > 0.0 ? 100.0 * end_error / driven : 0.0, 1) +
                    " % of the distance); wrote " + options.output);
  return kExitOk;
}

}  // namespace

Registration register_degrade(CLI::App& app, const Context& context) {
  return register_command<DegradeOptions>(
      app, context, "degrade",
      "Give a ground-truth drive realistic odometry error, keeping its side ranges and times",
      [](CLI::App& sub, DegradeOptions& o) {
        sub.add_option("DRIVE", o.input, "ground-truth drive: CARMEN log (.log, .clf, gzip) or CSV")
            ->required();
        sub.add_option("--seed", o.seed, "random seed: same seed, same bytes (default 1)");
        sub.add_option("-o,--output", o.output, "drive to write: CARMEN log, or CSV with --csv or a .csv name")
            ->required();
        sub.add_flag("--csv", o.csv, "write the drive in the CSV drive format");
        sub.add_option("--error-scale", o.error_scale,
                       "multiply every standard deviation of the error model (default 1; 0 = exact odometry)")
            ->check(CLI::NonNegativeNumber);
        sub.add_option("--turn-noise", o.turn_noise,
                       "turn noise, deg per sqrt(deg turned) (default " +
                           format_fixed(simulation::paper_sized_error().turn_noise_sd_deg_per_sqrt_deg, 1) +
                           ", the b21's: ~14 deg on a 90 deg turn; 0.5: ~5 deg)")
            ->check(CLI::NonNegativeNumber);
        sub.add_option("--beams", o.beams, "laser beams per CARMEN FLASER line, odd, -90..+90 deg (default 37)")
            ->check(CLI::Range(3, 1441))
            ->check(CLI::Validator([](std::string& v) { return std::stoi(v) % 2 == 1 ? "" : "must be odd"; }, "ODD"));
      },
      run_degrade);
}

}  // namespace routegraph::cli
