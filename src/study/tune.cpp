#include "afsmc_io/tune.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <nlopt.hpp>
#include <utility>

#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

constexpr const char* kAlgorithm = "NLopt GN_DIRECT_L";

// A bound of --tune: a finite number, all of the text.
double bound(std::string_view text, std::string_view argument) {
  double v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(v))
    throw TuneError(
        fmt::format("--tune {}: '{}' is not a finite number (expected KEY=LO:HI or "
                    "KEY=LO:HI:log)",
                    argument, text));
  return v;
}

// The key's table and name: "depth.smc.delta" → ("depth.smc", "delta").
std::pair<std::string, std::string> table_and_name(const std::string& key) {
  const auto dot = key.rfind('.');
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

// Indices in campaign.metrics() of each channel's IAE and actuator variation.
struct CostColumns {
  std::vector<std::size_t> iae, variation;
};

CostColumns cost_columns(const Campaign& campaign) {
  CostColumns c;
  for (std::size_t ch = 0; ch < campaign.channels().size(); ++ch) {
    for (std::size_t m = 0; m < campaign.metrics().size(); ++m) {
      const CampaignMetric& metric = campaign.metrics()[m];
      if (metric.channel != static_cast<int>(ch)) continue;
      if (metric.base == "iae") c.iae.push_back(m);
      if (metric.base == "actuator_variation") c.variation.push_back(m);
    }
  }
  return c;
}

class Tuner {
 public:
  Tuner(TuneOptions options, const RunControl& control)
      : options_(std::move(options)), control_(control) {}

  // The mean cost of `values` over runs `range` of the conditions.
  [[nodiscard]] TuneCandidate evaluate(const std::vector<double>& values, RunRange range) const {
    TuneCandidate c{values, 0.0, range.size(), 0};
    CampaignOptions o = options_.conditions;
    const std::vector<std::string> set = tuned_assignments(options_.keys, values);
    o.sets.insert(o.sets.end(), set.begin(), set.end());
    std::unique_ptr<Campaign> campaign;
    try {
      campaign = std::make_unique<Campaign>(std::move(o));
    } catch (const CampaignError&) {  // values the scenario rejects: every run bad input
      c.cost = 10.0 * options_.cost.penalty;
      return c;
    } catch (const ScenarioError&) {
      c.cost = 10.0 * options_.cost.penalty;
      return c;
    }
    const CampaignResults results = run_campaign(*campaign, range, control_);
    double sum = 0;
    std::int64_t flown = 0;
    results.for_each([&](const RunRecord& r) {  // in index order: the same sum on any thread count
      sum += options_.cost.of(*campaign, r);
      ++flown;
      if (r.outcome == RunOutcome::finished && r.acceptance_passed) ++c.passed;
    });
    c.runs = flown;
    c.cost =
        flown > 0 ? sum / static_cast<double>(flown) : std::numeric_limits<double>::quiet_NaN();
    return c;
  }

  [[nodiscard]] bool stopped() const noexcept {
    return control_.stop != nullptr && control_.stop->load();
  }

 private:
  TuneOptions options_;
  RunControl control_;
};

}  // namespace

TunedKey TunedKey::parse(std::string_view argument) {
  const auto eq = argument.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw TuneError(
        fmt::format("--tune {}: expected KEY=LO:HI or KEY=LO:HI:log, e.g. "
                    "depth.smc.delta=0.1:4:log",
                    argument));
  TunedKey k;
  k.key = std::string(argument.substr(0, eq));
  const std::vector<std::string> fields = split(argument.substr(eq + 1), ':');
  if (fields.size() < 2 || fields.size() > 3)
    throw TuneError(fmt::format("--tune {}: expected KEY=LO:HI or KEY=LO:HI:log", argument));
  k.lo = bound(fields[0], argument);
  k.hi = bound(fields[1], argument);
  if (fields.size() == 3) {
    if (fields[2] != "log")
      throw TuneError(fmt::format("--tune {}: the third field may only be 'log', got '{}'",
                                  argument, fields[2]));
    k.log = true;
  }
  if (!(k.lo < k.hi))
    throw TuneError(
        fmt::format("--tune {}: LO must be < HI, got {} and {}", argument, fields[0], fields[1]));
  if (k.log && !(k.lo > 0))
    throw TuneError(
        fmt::format("--tune {}: a log interval needs LO > 0, got {}", argument, fields[0]));
  return k;
}

double TunedKey::at(double u) const noexcept {
  u = std::clamp(u, 0.0, 1.0);
  if (log) return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
  return lo + u * (hi - lo);
}

double TunedKey::unit(double value) const noexcept {
  const double u = log ? (std::log(value) - std::log(lo)) / (std::log(hi) - std::log(lo))
                       : (value - lo) / (hi - lo);
  return std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.0;
}

double TuneCost::of(const Campaign& campaign, const RunRecord& record) const {
  if (record.outcome != RunOutcome::finished) return 10.0 * penalty;
  static_cast<void>(campaign);
  const CostColumns columns = cost_columns(campaign);
  double j = 0;
  for (const std::size_t m : columns.iae)
    j += record.metrics[m];
  for (const std::size_t m : columns.variation)
    j += variation_weight_s * record.metrics[m];
  if (!std::isfinite(j)) return 10.0 * penalty;
  return record.acceptance_passed ? j : j + penalty;
}

std::vector<std::string> tuned_assignments(const std::vector<TunedKey>& keys,
                                           const std::vector<double>& values) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) {
    std::string v;
    append_number(v, values[i]);
    out.push_back(keys[i].key + "=" + v);
  }
  return out;
}

TuneResult tune(TuneOptions options, const RunControl& control,
                const std::function<void(const TuneResult&)>& progress) {
  if (options.keys.empty()) throw TuneError("--tune: give at least one KEY=LO:HI");
  if (options.budget < 1)
    throw TuneError(fmt::format("--budget: must be ≥ 1, got {}", options.budget));
  if (options.train < 1)
    throw TuneError(fmt::format("--train: must be ≥ 1, got {}", options.train));
  if (options.test < 0) throw TuneError(fmt::format("--test: must be ≥ 0, got {}", options.test));
  if (!(options.cost.variation_weight_s >= 0) || !std::isfinite(options.cost.variation_weight_s))
    throw TuneError("--weight: must be a finite number ≥ 0");
  if (!(options.cost.penalty >= 0) || !std::isfinite(options.cost.penalty))
    throw TuneError("--penalty: must be a finite number ≥ 0");
  for (std::size_t i = 0; i < options.keys.size(); ++i) {
    const std::string& key = options.keys[i].key;
    for (std::size_t j = 0; j < i; ++j)
      if (options.keys[j].key == key) throw TuneError(fmt::format("--tune {}: named twice", key));
    for (const std::string& s : options.conditions.sets)
      if (s.substr(0, s.find('=')) == key)
        throw TuneError(fmt::format("--tune {}: also given by --set {}", key, s));
    for (const std::string& v : options.conditions.vary)
      if (v.substr(0, v.find('=')) == key)
        throw TuneError(fmt::format("--tune {}: also drawn by --vary {}", key, v));
  }
  options.conditions.runs = options.train + options.test;
  const Campaign conditions(options.conditions);  // validates the scenario, --set and --vary
  TuneResult result;
  result.algorithm = kAlgorithm;
  std::vector<double> start;
  for (const TunedKey& k : options.keys) {
    const std::optional<double> v = number_at(conditions.base(), k.key);
    if (!v)
      throw TuneError(fmt::format(
          "--tune {}: not a number key of this scenario (`afsmc schema` lists the keys; a key of "
          "another law's table is not flown)",
          k.key));
    start.push_back(*v);
  }
  const Tuner tuner(options, control);
  const RunRange train{0, options.train};
  const RunRange test{options.train, options.train + options.test};
  result.start = tuner.evaluate(start, train);

  const auto n = static_cast<unsigned>(options.keys.size());
  nlopt::opt optimizer(nlopt::GN_DIRECT_L, n);
  optimizer.set_lower_bounds(std::vector<double>(n, 0.0));
  optimizer.set_upper_bounds(std::vector<double>(n, 1.0));
  optimizer.set_maxeval(options.budget);
  struct Context {
    const Tuner* tuner = nullptr;
    const TuneOptions* options = nullptr;
    TuneResult* result = nullptr;
    const std::function<void(const TuneResult&)>* progress = nullptr;
    RunRange train;
  } context{&tuner, &options, &result, &progress, train};
  optimizer.set_min_objective(
      [](unsigned dims, const double* u, double* /*grad*/, void* data) -> double {
        auto& c = *static_cast<Context*>(data);
        if (c.tuner->stopped() ||
            c.result->history.size() >= static_cast<std::size_t>(c.options->budget))
          throw nlopt::forced_stop();
        std::vector<double> values(dims);
        for (unsigned i = 0; i < dims; ++i)
          values[i] = c.options->keys[i].at(u[i]);
        TuneCandidate candidate = c.tuner->evaluate(values, c.train);
        // An evaluation cut short by a stop is not a cost: it is dropped, the search ends.
        if (candidate.runs < c.train.size() && c.tuner->stopped()) throw nlopt::forced_stop();
        c.result->history.push_back(std::move(candidate));
        const TuneCandidate& last = c.result->history.back();
        const TuneCandidate& best = c.result->history[c.result->best];
        if (last.cost < best.cost || std::isnan(best.cost))
          c.result->best = c.result->history.size() - 1;
        if (*c.progress) (*c.progress)(*c.result);
        return std::isfinite(last.cost) ? last.cost : 1e300;
      },
      &context);
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i)
    u[i] = options.keys[i].unit(start[i]);
  double minimum = 0;
  try {
    optimizer.optimize(u, minimum);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {  // the best so far stands
  }
  result.interrupted = tuner.stopped();
  if (!result.history.empty() && !result.interrupted && options.test > 0) {
    result.best_test = tuner.evaluate(result.history[result.best].values, test);
    result.start_test = tuner.evaluate(start, test);
  }
  return result;
}

std::string tuned_toml(const TuneOptions& options, const TuneResult& result) {
  const CampaignOptions& c = options.conditions;
  std::string out = fmt::format(
      "# afsmc tune of {}: the best of {} evaluations ({}) of {} (budget {}), each the mean cost\n"
      "# over {} training conditions",
      c.scenario_file.filename().string(), result.history.size(), result.algorithm,
      options.keys.size() == 1 ? "one key" : fmt::format("{} keys", options.keys.size()),
      options.budget, options.train);
  for (const std::string& v : c.vary)
    out += " --vary " + v;
  if (c.seed) out += fmt::format(" --seed {}", *c.seed);
  out += ".\n# Searched:";
  for (const TunedKey& k : options.keys) {
    std::string lo, hi;
    append_number(lo, k.lo);
    append_number(hi, k.hi);
    out += fmt::format(" {}={}:{}{}", k.key, lo, hi, k.log ? ":log" : "");
  }
  out += "\n";
  if (result.history.empty()) return out + "# nothing evaluated\n";
  const TuneCandidate& best = result.history[result.best];
  out += fmt::format(
      "# Cost: {} at the start, {} tuned (training); on {} held-out test runs {} → {}.\n",
      md_number(result.start.cost), md_number(best.cost), result.best_test.runs,
      md_number(result.start_test.cost), md_number(result.best_test.cost));
  out += "# Use: afsmc run SCENARIO --set-file THIS_FILE (also compare, campaign, sweep, tune).\n";
  std::vector<std::pair<std::string, std::vector<std::string>>> tables;
  for (std::size_t i = 0; i < options.keys.size(); ++i) {
    const std::pair<std::string, std::string> key = table_and_name(options.keys[i].key);
    auto it = std::find_if(tables.begin(), tables.end(),
                           [&](const auto& t) { return t.first == key.first; });
    if (it == tables.end()) it = tables.insert(tables.end(), {key.first, {}});
    std::string line = key.second + " = ";
    append_number(line, best.values[i]);
    it->second.push_back(line);
  }
  for (const auto& [table, lines] : tables) {
    out += table.empty() ? "\n" : fmt::format("\n[{}]\n", table);
    for (const std::string& l : lines)
      out += l + "\n";
  }
  return out;
}

std::string tune_history_csv(const TuneOptions& options, const TuneResult& result) {
  std::string out = "evaluation";
  for (const TunedKey& k : options.keys)
    out += "," + k.key;
  out += ",cost,runs,passed,best_cost\n";
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < result.history.size(); ++e) {
    const TuneCandidate& c = result.history[e];
    best = std::min(best, c.cost);
    out += fmt::format("{}", e + 1);
    for (const double v : c.values) {
      out += ",";
      append_number(out, v);
    }
    out += ",";
    append_number(out, c.cost);
    out += fmt::format(",{},{},", c.runs, c.passed);
    append_number(out, best);
    out += "\n";
  }
  return out;
}

std::string tune_summary_markdown(const std::string& name, const TuneOptions& options,
                                  const TuneResult& result) {
  std::string md =
      fmt::format("# afsmc tune: `{}`{}\n\n", name, result.interrupted ? " (interrupted)" : "");
  md += fmt::format(
      "{} evaluations of {} ({}), each the mean cost over training runs 0–{} of the conditions; "
      "the best and the starting values then flown on held-out runs {}–{}. Cost per run: Σ over "
      "the channels of IAE + {} s × the actuator's variation (display units), + {} if the run "
      "fails its acceptance, {} if it diverges.\n\n",
      result.history.size(), options.budget, result.algorithm, options.train - 1, options.train,
      options.train + options.test - 1, md_number(options.cost.variation_weight_s),
      md_number(options.cost.penalty), md_number(10.0 * options.cost.penalty));
  md += "| | ";
  for (const TunedKey& k : options.keys)
    md += fmt::format("`{}` | ", k.key);
  md += "training cost | training passed | test cost | test passed |\n|---|";
  for (std::size_t i = 0; i < options.keys.size(); ++i)
    md += "---|";
  md += "---|---|---|---|\n";
  const auto row = [&](const char* label, const TuneCandidate& train, const TuneCandidate& test) {
    md += fmt::format("| {} | ", label);
    for (const double v : train.values)
      md += md_number(v) + " | ";
    md += fmt::format("{} | {} of {} | {} | {} of {} |\n", md_number(train.cost), train.passed,
                      train.runs, md_number(test.cost), test.passed, test.runs);
  };
  row("start (the scenario's values)", result.start, result.start_test);
  if (!result.history.empty()) row("tuned", result.history[result.best], result.best_test);
  std::vector<double> passing;
  for (const TuneCandidate& c : result.history)
    if (c.runs > 0 && c.passed == c.runs) passing.push_back(c.cost);
  std::sort(passing.begin(), passing.end());
  const auto quantile = [&](double p) {
    if (passing.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double x = p * static_cast<double>(passing.size() - 1);
    const auto i = static_cast<std::size_t>(x);
    const double f = x - static_cast<double>(i);
    return i + 1 < passing.size() ? passing[i] * (1 - f) + passing[i + 1] * f : passing[i];
  };
  md += fmt::format(
      "\nHow hard it is to tune: {} of {} candidates ({} %) pass every training run; their cost: "
      "min {}, quartiles {} / {} / {}, max {}. The start's training cost is {} above the tuned "
      "one's ({} %).\n",
      passing.size(), result.history.size(),
      result.history.empty() ? std::string("—")
                             : md_number(100.0 * static_cast<double>(passing.size()) /
                                         static_cast<double>(result.history.size())),
      md_number(quantile(0)), md_number(quantile(0.25)), md_number(quantile(0.5)),
      md_number(quantile(0.75)), md_number(quantile(1)),
      result.history.empty() ? std::string("—")
                             : md_number(result.start.cost - result.history[result.best].cost),
      result.history.empty()
          ? std::string("—")
          : md_number(100.0 * (result.start.cost - result.history[result.best].cost) /
                      result.history[result.best].cost));
  return md;
}

}  // namespace afsmc::io
