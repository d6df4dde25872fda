#include "afsmc_io/campaign.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

std::string key_of(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

//! Loads and assembles; the error message, or "" when the scenario can be flown.
std::string try_scenario(const std::string& text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  try {
    (void)assemble(read_scenario(text, source, overrides));
    return {};
  } catch (const ScenarioError& e) {
    return e.what();
  }
}

}  // namespace

Campaign::Campaign(CampaignOptions options) : options_(std::move(options)) {
  if (!options_.grid.empty()) {
    if (options_.runs != 0)
      throw CampaignError(
          "--runs: a grid's runs are its cells × --realizations; give one or the other");
    if (options_.realizations < 1)
      throw CampaignError(
          fmt::format("--realizations: must be ≥ 1, got {}", options_.realizations));
    // A sweep's grid.csv, heat maps and envelope tables are two-dimensional.
    if (options_.grid.size() > kMaxGridAxes)
      throw CampaignError(fmt::format("--grid {}: at most {} --grid axes, got {}",
                                      options_.grid[kMaxGridAxes], kMaxGridAxes,
                                      options_.grid.size()));
    std::int64_t runs = options_.realizations;
    for (const std::string& g : options_.grid) {
      try {
        vary_.push_back(parse_grid_axis(g));
      } catch (const DistributionError& e) {
        throw CampaignError(e.what());
      }
      runs *= static_cast<std::int64_t>(vary_.back().distribution.parameters.size());
      if (runs > kMaxCampaignRuns)
        throw CampaignError(fmt::format("--grid: more than {} runs", kMaxCampaignRuns));
    }
    grid_axes_ = vary_.size();
    options_.runs = runs;
  } else if (options_.realizations < 1 ||
             (options_.realizations != 1 && options_.realizations != options_.runs)) {
    // Without a grid (a sweep of one point, compare --realizations) the runs are the
    // realizations of the scenario as written.
    throw CampaignError(fmt::format(
        "--realizations: must be ≥ 1 and, without --grid, the number of runs; got {} for {} runs",
        options_.realizations, options_.runs));
  }
  if (options_.runs <= 0)
    throw CampaignError(fmt::format("--runs: must be ≥ 1, got {}", options_.runs));
  // Every run's results are kept until the end (≈ 130 bytes, CampaignResults): a bound that
  // fits in memory, checked before anything is allocated.
  if (options_.runs > kMaxCampaignRuns)
    throw CampaignError(fmt::format("--runs: at most {} runs per campaign, got {}",
                                    kMaxCampaignRuns, options_.runs));
  for (const std::string& v : options_.vary) {
    try {
      vary_.push_back(VaryKey::parse(v));
    } catch (const DistributionError& e) {
      throw CampaignError(e.what());
    }
  }
  for (std::size_t i = 0; i < vary_.size(); ++i) {
    const std::string& key = vary_[i].key;
    if (key == "simulation.seed")
      throw CampaignError(fmt::format(
          "{} simulation.seed: every run's seed is derived from the campaign seed (--seed); it "
          "cannot be varied",
          i < grid_axes_ ? "--grid" : "--vary"));
    for (std::size_t j = 0; j < i; ++j)
      if (vary_[j].key == key)
        throw CampaignError(fmt::format("{} {}: the key is varied twice",
                                        i < grid_axes_ ? "--grid" : "--vary", key));
    for (const std::string& s : options_.sets)
      if (key_of(s) == key)
        throw CampaignError(fmt::format("{} {}: the key is also given by --set {}",
                                        i < grid_axes_ ? "--grid" : "--vary", key, s));
  }

  text_ = read_text_file(options_.scenario_file.string());
  const std::string source = options_.scenario_file.string();
  const ReadScenario base = read_scenario(text_, source, options_.sets);  // ScenarioError: exit 2
  base_ = base.scenario;
  {
    const std::unique_ptr<sim::Run> run = assemble(base);
    metrics_ = campaign_metrics(*run);
    for (std::size_t c = 0; c < run->channel_count(); ++c)
      channels_.push_back(run->channel(c));
    columns_.assign(run->column_info().begin(), run->column_info().end());
  }
  name_ = base_.name.empty() ? options_.scenario_file.stem().string() : base_.name;
  seed_ = options_.seed ? *options_.seed : static_cast<std::uint64_t>(base_.simulation.seed);
  grid_ = EnvelopeGrid::of_run(base_.simulation.duration_s, base_.simulation.log_period_s);

  // Each --vary key alone, at its representatives until one loads: a key that does not exist or
  // is not a number fails every one of them (and a distribution with no valid value at all).
  for (const VaryKey& v : vary_) {
    std::string first_error;
    bool ok = false;
    for (const double value : v.distribution.representatives()) {
      std::vector<std::string> overrides = options_.sets;
      overrides.push_back(v.assignment(value));
      const std::string error = try_scenario(text_, source, overrides);
      if (error.empty()) {
        ok = true;
        break;
      }
      if (first_error.empty()) first_error = error;
    }
    if (!ok)
      throw CampaignError(fmt::format(
          "{} {}={}: {}",
          &v - vary_.data() < static_cast<std::ptrdiff_t>(grid_axes_) ? "--grid" : "--vary", v.key,
          v.distribution.to_string(), first_error));
  }
}

std::vector<std::string> Campaign::overrides(std::int64_t index, std::vector<double>* drawn) const {
  std::vector<std::string> o = options_.sets;
  if (drawn != nullptr) drawn->clear();
  const std::int64_t r = realization(index);
  // The cell's point on each axis, the last axis fastest.
  std::int64_t cell = grid_axes_ == 0 ? 0 : index / options_.realizations;
  std::vector<double> point(grid_axes_);
  for (std::size_t g = grid_axes_; g-- > 0;) {
    const auto& values = vary_[g].distribution.parameters;
    const auto n = static_cast<std::int64_t>(values.size());
    point[g] = values[static_cast<std::size_t>(cell % n)];
    cell /= n;
  }
  for (std::size_t v = 0; v < vary_.size(); ++v) {
    // A --vary key's stream is numbered among the --vary keys alone, as without a grid.
    const double value = v < grid_axes_ ? point[v]
                                        : vary_[v].distribution.draw(vary_seed(
                                              seed_, r, static_cast<std::int64_t>(v - grid_axes_)));
    if (drawn != nullptr) drawn->push_back(value);
    o.push_back(vary_[v].assignment(value));
  }
  o.push_back(fmt::format("simulation.seed={}", run_seed(seed_, r)));
  return o;
}

std::string Campaign::run_folder(std::int64_t index) const {
  const int width = std::max(4, static_cast<int>(fmt::format("{}", runs() - 1).size()));
  return fmt::format("{:0{}}", index, width);
}

RunRecord Campaign::run(std::int64_t index) const {
  RunRecord r;
  r.index = index;
  r.seed = run_seed(seed_, realization(index));
  r.metrics.assign(metrics_.size(), std::numeric_limits<double>::quiet_NaN());
  const std::vector<std::string> o = overrides(index, &r.drawn);
  const std::string source = options_.scenario_file.string();
  ReadScenario scenario;
  std::unique_ptr<sim::Run> simulation;
  try {
    scenario = read_scenario(text_, source, o);
    simulation = assemble(scenario);
  } catch (const ScenarioError& e) {
    r.outcome = RunOutcome::bad_input;
    r.reason = e.what();
    // The reader names an override "--set KEY=VALUE"; say which ones were drawn.
    for (std::size_t v = 0; v < vary_.size(); ++v)
      if (e.file() == "--set " + vary_[v].assignment(r.drawn[v]))
        r.reason = "--vary (drawn) " + r.reason.substr(6);
    return r;
  }
  sim::Run& s = *simulation;
  std::vector<std::string> outputs;
  for (std::size_t c = 0; c < s.channel_count(); ++c)
    outputs.push_back(s.channel(c).output);
  GridSampler envelope(grid_, outputs);
  s.attach(envelope);
  std::optional<RunWriter> writer;
  if (!options_.keep_runs_dir.empty())
    writer.emplace(options_.keep_runs_dir / run_folder(index), s, false);
  else
    s.keep_spectra(false);  // no run folder: nothing reports them
  s.run();
  const sim::RunStatus& status = s.status();
  r.outcome =
      status.code == sim::RunStatus::Code::finished ? RunOutcome::finished : RunOutcome::diverged;
  if (r.outcome == RunOutcome::diverged)
    r.reason = fmt::format("diverged at t = {:.2f} s: {}", status.t, status.reason);

  const Acceptance a = evaluate_acceptance(s);
  r.acceptance_passed = r.outcome == RunOutcome::finished && a.passed();
  // The metrics in campaign_metrics() order: the channels' reported ones, their final errors,
  // the final states.
  std::vector<std::vector<MetricField>> fields;
  for (std::size_t c = 0; c < s.channel_count(); ++c)
    fields.push_back(metric_fields(s.channel(c), s.metrics(c)));
  std::size_t final_state = 0;
  for (std::size_t m = 0; m < metrics_.size(); ++m) {
    const CampaignMetric& metric = metrics_[m];
    if (metric.base == "final_state") {
      r.metrics[m] = a.finals.at(final_state++).final_value;
    } else if (metric.base == "final_error") {
      r.metrics[m] = a.channels.at(static_cast<std::size_t>(metric.channel)).final_error;
    } else {
      for (const MetricField& f : fields.at(static_cast<std::size_t>(metric.channel)))
        if (f.base == metric.base) r.metrics[m] = f.value;
    }
  }

  if (r.outcome == RunOutcome::finished)
    for (std::size_t c = 0; c < s.channel_count(); ++c)
      r.envelope.push_back(envelope.samples(c));
  if (writer) writer->finish(s, scenario.scenario);
  return r;
}

}  // namespace afsmc::io
