#include "afsmc_io/compare.hpp"

#include <utility>

#include "afsmc/make_run.hpp"
#include "afsmc_io/acceptance.hpp"

namespace afsmc::io {

Comparison plan_comparison(const ScenarioReader& read, const std::vector<std::string>& overrides,
                           const std::vector<std::string>& specs, const std::string& fallback_name,
                           const RunAssembler& inspect) {
  Comparison c;
  const ReadScenario base = read(overrides);
  {
    const std::unique_ptr<sim::Run> run = inspect(base);
    for (std::size_t k = 0; k < run->channel_count(); ++k)
      c.channels.push_back(run->channel(k).name);
  }
  for (const std::string& spec : specs) {
    ComparedRun r;
    r.spec = spec;
    r.overrides = overrides;
    for (std::string& o : controller_overrides(read, overrides, spec, c.channels))
      r.overrides.push_back(std::move(o));
    r.scenario = read(r.overrides);
    r.run = assemble(r.scenario);
    c.runs.push_back(std::move(r));
  }
  c.scenario_name = base.scenario.name.empty() ? fallback_name : base.scenario.name;
  return c;
}

void fly_comparison(Comparison& comparison, const std::function<void(ComparedRun&)>& fly) {
  std::vector<DisturbanceRecord> met;
  for (ComparedRun& r : comparison.runs) {
    const std::span<const std::string> columns = r.run->disturbance_columns();
    r.digest =
        std::make_unique<ColumnDigest>(std::vector<std::string>(columns.begin(), columns.end()));
    r.run->attach(*r.digest);
    fly(r);
    r.disturbance = {r.spec, r.digest->rows(), r.digest->hash()};
    met.push_back(r.disturbance);
    check_same_disturbance(met);
  }
}

ComparisonEntry comparison_entry(const ComparedRun& r, const std::filesystem::path& run_dir) {
  ComparisonEntry e{
      r.spec, run_dir, sim::to_string(r.run->status().code), {}, evaluate_acceptance(*r.run), {}};
  for (std::size_t c = 0; c < r.run->channel_count(); ++c) {
    e.channels.push_back(r.run->channel(c));
    e.metrics.push_back(r.run->metrics(c));
  }
  return e;
}

}  // namespace afsmc::io
