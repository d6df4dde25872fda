// The afsmc command line, a thin shell over library calls:
//   afsmc run SCENARIO.toml [--out DIR] [--set K=V]... [--no-figures]
//   afsmc check SCENARIO.toml [--set K=V]...
//   afsmc compare SCENARIO.toml --controllers afsmc,smc,... [--out DIR] [--set K=V]...
//                 [--realizations N [--seed S] [--threads T]]
//   afsmc schema [--format md|toml]
//   afsmc trim [SCENARIO.toml] [--set K=V]...
//   afsmc paper [--out DIR] [--no-figures]
//   afsmc campaign SCENARIO.toml --runs N [--threads T] [--vary K=DIST]... [--set K=V]...
//                  [--seed S] [--out DIR] [--keep-runs] [--no-figures]   (also under mpirun)
//   afsmc sweep SCENARIO.toml [--grid K=a:b:n]... [--controllers …] [--out DIR]
// Every command that writes a folder takes --force (docs/outputs.md, "Output folders").
// Exit status: kExitStatusHelp below, the one list (also in docs/outputs.md).
#include "afsmc_cli/cli.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/text/did_you_mean.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/compare.hpp"
#include "afsmc_io/comparison.hpp"
#include "afsmc_io/comparison_figures.hpp"
#include "afsmc_io/comparison_plan.hpp"
#include "afsmc_io/figures.hpp"
#include "afsmc_io/margins.hpp"
#include "afsmc_io/margins_figures.hpp"
#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"
#include "campaign_command.hpp"
#include "print_error.hpp"
#include "process_group.hpp"
#include "stop_signals.hpp"
#include "tune_command.hpp"

namespace afsmc::cli {

namespace {

namespace fs = std::filesystem;
using afsmc::app::print_error;
using afsmc::sim::RunStatus;

constexpr int kOk = 0, kFailure = 1, kBadInput = 2, kDiverged = 3, kAcceptanceFailed = 4,
              kInterrupted = 130;

// The exit statuses, as `afsmc --help` prints them (docs/outputs.md has the same list).
constexpr const char* kExitStatusHelp =
    "Exit status:\n"
    "  0    done: every run passed its acceptance (campaign, sweep, compare --realizations:\n"
    "       the runs were flown; their verdicts are data, counted in the summary)\n"
    "  1    an error that is not the input's (e.g. a folder not writable, a full disk), or\n"
    "       figures gnuplot could not draw (the data is published; the message names them)\n"
    "  2    bad input, nothing written: the message names the file, line, column and key; also\n"
    "       an --out that afsmc may not replace (not its own folder: --force) or that another\n"
    "       afsmc process is writing\n"
    "  3    a run diverged (run, compare, paper); its outputs up to the last finite row are kept\n"
    "  4    the runs finished but one failed its acceptance (run, compare, paper): a tolerance\n"
    "       not held over its judged window, an actuator beyond its limit; outputs published\n"
    "  130  interrupted by SIGINT or SIGTERM: run, compare and paper publish nothing; campaign\n"
    "       and sweep publish the runs completed, marked interrupted\n"
    "Docs: docs/outputs.md (every file, column and key), docs/scenarios.md (every key).";

// Each command's examples and docs, the end of its --help (afsmc help COMMAND); every example
// names a shipped scenario (tests/cli: cli.help_examples_fly runs the quick ones).
constexpr std::pair<std::string_view, std::string_view> kCommandExamples[] = {
    {"run",
     "Examples:\n"
     "  afsmc run paper-nominal                       # a shipped scenario by its name\n"
     "  afsmc run robust-disturbed --set depth.k1=0.2 --out out/k1\n"
     "  afsmc run robust-nominal --margins            # + each loop's margins in metrics.json\n"
     "Docs: docs/outputs.md (the folder), docs/scenarios.md (the keys), docs/figures.md.\n"},
    {"check",
     "Examples:\n"
     "  afsmc check paper-nominal --set depth.k1=0.2  # the scenario resolved, every key\n"
     "Docs: docs/scenarios.md.\n"},
    {"schema",
     "Examples:\n"
     "  afsmc schema depth.afsmc                      # the keys under [depth.afsmc]\n"
     "  afsmc schema --list-plants                    # the plants; then --plant NAME\n"
     "  afsmc schema --format toml                    # an annotated scenario file\n"
     "Docs: docs/scenarios.md (the key reference).\n"},
    {"scenarios",
     "Examples:\n"
     "  afsmc scenarios                               # then: afsmc run NAME\n"
     "Docs: docs/scenarios.md.\n"},
    {"trim",
     "Examples:\n"
     "  afsmc trim                                    # the canonical vehicle\n"
     "  afsmc trim --set vehicle.coefficients.B=308   # a heavier buoyancy\n"
     "Docs: docs/plant.md.\n"},
    {"margins",
     "Examples:\n"
     "  afsmc margins robust-nominal                  # the table\n"
     "  afsmc margins robust-nominal --out out/margins  # + margins.json, CSV, Bode figures\n"
     "Docs: docs/margins.md.\n"},
    {"compare",
     "Examples:\n"
     "  afsmc compare robust-disturbed --controllers afsmc,smc\n"
     "  afsmc compare robust-disturbed --controllers afsmc,smc --realizations 20\n"
     "Docs: docs/baselines.md, docs/outputs.md.\n"},
    {"paper",
     "Examples:\n"
     "  afsmc paper                                   # the four cases of Section 5, figures\n"
     "Docs: docs/results.md, docs/figures.md.\n"},
    {"campaign",
     "Examples:\n"
     "  afsmc campaign paper-disturbed --runs 100 --vary "
     "'vehicle.fin_coefficient_factor=uniform(1,2.5)'\n"
     "Docs: docs/campaigns.md.\n"},
    {"sweep",
     "Examples:\n"
     "  afsmc sweep robust-disturbed --controllers afsmc,smc --grid "
     "vehicle.fin_coefficient_factor=0.5:2:4\n"
     "Docs: docs/campaigns.md.\n"},
    {"tune",
     "Examples:\n"
     "  afsmc tune robust-disturbed --controller smc --tune heading.smc.delta=0.1:5 --budget 30\n"
     "Docs: docs/tuning.md.\n"},
    {"help",
     "Examples:\n"
     "  afsmc help run\n"},
};

// The command `name` of `app`; null when it has none.
CLI::App* subcommand(CLI::App& app, std::string_view name) {
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == name) return sub;
  return nullptr;
}

// The terminal's width in characters (COLUMNS, else the terminal's, else 100).
int terminal_width() {
  if (const char* c = std::getenv("COLUMNS")) {
    int w = 0;
    const std::string_view v(c);
    if (std::from_chars(v.data(), v.data() + v.size(), w).ec == std::errc() && w > 0) return w;
  }
  winsize ws{};
  if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 100;
}

// `afsmc schema PREFIX`: the keys under PREFIX, of `plant` (empty: the first plant that has
// any); exit 2 naming the tables when none has.
int print_schema_keys(const std::string& prefix, const std::string& plant) {
  std::vector<std::string> tables;
  for (const PlantId id : kPlantIds) {
    const std::string name(kPlants.name(id));
    if (!plant.empty() && name != plant) continue;
    const std::string text = io::schema_text(id, prefix, terminal_width());
    if (!text.empty()) {
      std::printf("plant = \"%s\"\n\n%s", name.c_str(), text.c_str());
      return kOk;
    }
    for (const std::string& t : io::schema_tables(id))
      if (!t.empty() && std::find(tables.begin(), tables.end(), t) == tables.end())
        tables.push_back(t);
  }
  const std::string hint = did_you_mean(prefix, tables);
  const std::string where = plant.empty() ? "" : " for plant = \"" + plant + "\"";
  std::vector<std::string> tops;  // the top-level tables, when there is no suggestion
  for (const std::string& t : tables) {
    const std::string top = t.substr(0, t.find('.'));
    if (std::find(tops.begin(), tops.end(), top) == tops.end()) tops.push_back(top);
  }
  std::fprintf(stderr, "error: afsmc schema %s: no key starts with '%s'%s%s\n", prefix.c_str(),
               prefix.c_str(), where.c_str(),
               hint.empty() ? fmt::format(" (the tables: {}; `afsmc schema` prints every key)",
                                          fmt::join(tops, ", "))
                                  .c_str()
                            : fmt::format("; did you mean '{}'?", hint).c_str());
  return kBadInput;
}

// Progress on stderr, only for runs that take longer than a second.
struct Progress {
  std::string label;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool shown = false;
  void operator()(double fraction) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed < 1.0) return;
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r%s: %3.0f %%, %.0f s left ", label.c_str(), 100.0 * fraction, eta);
    shown = true;
  }
  Progress() = default;
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() {
    if (shown) std::fputc('\n', stderr);
  }
};

struct RunSummary {
  std::string name;
  RunStatus status;
  io::Acceptance acceptance;
  std::vector<ChannelMetricsResult> metrics;  // per channel
  std::vector<double> final_kappa;            // per channel (NaN: not adaptive)
  fs::path dir;
  std::vector<sim::ChannelSpec> channels;
  std::string line;  // "FILE: finished at t = … s; acceptance …; outputs in DIR"
};

std::string display_name(const Scenario& s, const fs::path& file) {
  return s.name.empty() ? file.stem().string() : s.name;
}

// The default output folder of a scenario: under out/, whatever its name says.
fs::path default_out(std::string_view prefix, const Scenario& s, const fs::path& file) {
  return fs::path("out") /
         (std::string(prefix) + io::safe_folder_name(s.name, file.stem().string()));
}

// Waits for the figures `figures` draws in the background (one gnuplot per folder, started as
// each folder is written); one line on stderr about them. The figures gnuplot could not draw
// (an error, its timeout), by name: the command then exits 1 once its folder is published.
std::vector<std::string> wait_for_figures(io::FigureRenderer& figures, const char* what,
                                          std::chrono::steady_clock::time_point since) {
  std::fprintf(stderr, "figures: %s …", what);
  const std::vector<io::FigureReport> reports = figures.wait();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  std::fprintf(stderr, " done: %s\n", io::figure_summary(reports, s).c_str());
  std::vector<std::string> failed;
  for (const io::FigureReport& r : reports)
    failed.insert(failed.end(), r.failed.begin(), r.failed.end());
  return failed;
}

// The exit status of a command whose folder is published: a divergence first, then figures
// that were asked for and not drawn (named on stderr), then a failed acceptance.
int exit_status(const std::vector<RunSummary>& runs, const std::vector<std::string>& failed) {
  for (const auto& r : runs)
    if (r.status.code == RunStatus::Code::diverged) return kDiverged;
  if (failed.empty()) {
    for (const auto& r : runs)
      if (!r.acceptance.passed()) return kAcceptanceFailed;
    return kOk;
  }
  std::fprintf(stderr,
               "error: %zu figure%s not drawn (%s): the folder holds the data and every figure's "
               "script; draw them with `gnuplot figures.gp` in its figures/ folder, or raise "
               "AFSMC_GNUPLOT_TIMEOUT_S\n",
               failed.size(), failed.size() == 1 ? "" : "s",
               fmt::format("{}", fmt::join(failed, ", ")).c_str());
  return kFailure;
}

// Flies `run` (assembled from `read`) and writes its outputs into `out` (a staging folder);
// `shown` is where they will be once published (what the user is told, in the summary's line,
// printed once they are). With `figures`, its figures are drawn there. A stop request (SIGINT,
// SIGTERM) ends the flight with app::Interrupted.
RunSummary run_one(const io::ReadScenario& read, sim::Run& run, const fs::path& file,
                   const fs::path& out, const fs::path& shown, io::FigureRenderer* figures,
                   std::string_view margins = {}) {
  const Scenario& s = read.scenario;
  io::RunWriter writer(out, run);
  {
    Progress progress;
    progress.label = display_name(s, file);
    run.run([&](double f) {
      if (app::stop_requested().load(std::memory_order_relaxed)) throw app::Interrupted();
      progress(f);
    });
  }
  writer.finish(run, s, margins);
  if (figures) {
    const std::vector<std::string> columns(run.columns().begin(), run.columns().end());
    io::FigureSet set = io::run_figure_set(out, columns, io::figure_options(s, run));
    set.shown = shown / "figures";
    figures->add(std::move(set));
  }
  RunSummary r{s.name, run.status(), io::evaluate_acceptance(run), {}, {}, out, {}, {}};
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    r.channels.push_back(run.channel(c));
    r.metrics.push_back(run.metrics(c));
    r.final_kappa.push_back(run.law(c).final_switching_gain);
  }
  std::string verdict;
  for (const io::ChannelAcceptance& c : r.acceptance.channels)
    verdict += fmt::format("{}{} {} {:.1f} s", verdict.empty() ? "" : ", ", c.name,
                           c.passed ? "held from" : "NOT held from",
                           c.passed ? c.held_from_s : c.judged_from_s);
  r.line = fmt::format(
      "{}: {} at t = {:.2f} s{}{}; acceptance {} ({}); outputs in {}\n", file.string(),
      sim::to_string(r.status.code), r.status.t, r.status.reason.empty() ? "" : ": ",
      r.status.reason,
      r.acceptance.passed() && r.status.code == RunStatus::Code::finished ? "passed" : "FAILED",
      verdict, shown.string());
  return r;
}

// Prints the runs' lines (once their folder is published: "outputs in" names what exists).
void print_lines(const std::vector<RunSummary>& runs) {
  for (const RunSummary& r : runs)
    std::fputs(r.line.c_str(), stdout);
}

std::string fmt_or_dash(double v, const char* spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : std::string("—");
}

// What moves a run's channels, in words: "fin" when every actuator is an angle.
std::string actuator_word(const std::vector<sim::ChannelSpec>& channels) {
  const bool fins =
      !channels.empty() && std::all_of(channels.begin(), channels.end(),
                                       [](const auto& c) { return c.actuator_unit == "rad"; });
  return fins ? "fin" : "actuator";
}

// A value of channel `c` as printed: degrees for an angle.
double shown(const sim::ChannelSpec& c, double v, bool actuator) {
  return (actuator ? c.actuator_unit == "rad" : c.angle) ? rad2deg(v) : v;
}
std::string shown_unit(const sim::ChannelSpec& c, bool actuator) {
  if (actuator ? c.actuator_unit == "rad" : c.angle) return "°";
  return actuator ? c.actuator_unit : c.unit;
}

// summary.md of `afsmc paper`: per case its status, per channel when it was held and its final
// error, the largest actuator, each actuator's variation, each channel's final κ̂, the verdict.
std::string summary_markdown(const std::vector<RunSummary>& runs) {
  std::string md = "# afsmc paper: Section 5 of the paper, reproduced\n\n";
  if (runs.empty()) return md;
  const std::vector<sim::ChannelSpec>& channels = runs.front().channels;
  const std::string fin = actuator_word(channels);
  std::vector<std::string> within;
  for (const io::ChannelAcceptance& a : runs.front().acceptance.channels)
    within.push_back(fmt::format("{} within ±{:g}{} of its reference", a.name, a.tolerance,
                                 a.unit == "deg" ? "°" : " " + a.unit));
  md += fmt::format("Acceptance: {}, held {}; no NaN; {}s within their limit.\n\n",
                    fmt::join(within, " and "), io::judged_window_words(runs.front().acceptance),
                    fin);
  md += "| case | status |";
  for (const auto& c : channels)
    md += fmt::format(" {0} held from [s] | final {0} error [{1}] |", c.name, shown_unit(c, false));
  md += fmt::format(" max \\|{}\\| [{}] |", fin,
                    channels.empty() ? "" : shown_unit(channels[0], true));
  for (const auto& c : channels)
    md += fmt::format(" {} {} variation [{}/s] |", c.name, fin, shown_unit(c, true));
  std::vector<std::string_view> names;
  names.reserve(channels.size());
  for (const auto& c : channels)
    names.push_back(c.name);
  md += fmt::format(" final κ̂ {} | passed |\n|---|---|", fmt::join(names, " / "));
  for (std::size_t k = 0; k < 3 * channels.size() + 3; ++k)
    md += "---|";
  md += "\n";
  for (const auto& r : runs) {
    md += fmt::format("| {} | {} |", r.name, sim::to_string(r.status.code));
    double max_actuator = 0;
    for (std::size_t c = 0; c < r.channels.size(); ++c) {
      const io::ChannelAcceptance& a = r.acceptance.channels[c];
      md += fmt::format(" {} | {:+.3f} |", fmt_or_dash(a.held_from_s, "{:.1f}"), a.final_error);
      max_actuator = std::max(max_actuator, shown(r.channels[c], a.max_abs_actuator, true));
    }
    md += fmt::format(" {:.2f} |", max_actuator);
    for (std::size_t c = 0; c < r.channels.size(); ++c)
      md += fmt::format(" {:.3f} |", shown(r.channels[c], r.metrics[c].total_variation_rate, true));
    std::vector<std::string> kappa;
    kappa.reserve(r.final_kappa.size());
    for (const double k : r.final_kappa)
      kappa.push_back(fmt_or_dash(k, "{:.3f}"));
    md += fmt::format(
        " {} | {} |\n", fmt::join(kappa, " / "),
        r.acceptance.passed() && r.status.code == RunStatus::Code::finished ? "yes" : "**no**");
  }
  md +=
      "\nEach case's folder holds trajectory.csv, metrics.json, scenario.resolved.toml and "
      "figures/.\n";
  return md;
}

//! The trim of the scenario's plant (its optional hook `trim`), or a message at `plant`.
void print_trim(const io::ReadScenario& read) {
  std::vector<std::string_view> with_trim;
  for (const PlantId id : kPlantIds)
    Plants::visit(static_cast<std::size_t>(id), [&](auto plant) {
      if constexpr (requires { decltype(plant)::trim; }) with_trim.push_back(kPlants.name(id));
    });
  const std::optional<std::string> report =
      Plants::visit(read.scenario.config.index(), [&](auto plant) -> std::optional<std::string> {
        using P = decltype(plant);
        if constexpr (requires { P::trim; }) {
          try {
            return P::trim(std::get<typename P::Config>(read.scenario.config));
          } catch (const ParameterError& e) {
            throw read.sources.error(e.parameter(), e.message());
          }
        } else {
          return std::nullopt;
        }
      });
  if (!report)
    throw read.sources.error(
        "plant", fmt::format("is \"{}\": it has no trim to solve (its equilibrium is its "
                             "reference; afsmc trim solves that of {}): fly it with afsmc run",
                             kPlants.name(read.scenario.plant), fmt::join(with_trim, ", ")));
  std::fputs(report->c_str(), stdout);
}

// Reads the scenario file with more overrides (what io::plan_comparison and the sweep read).
io::ScenarioReader file_reader(const fs::path& file) {
  return [file](const std::vector<std::string>& o) { return io::read_scenario_file(file, o); };
}

// Flies a planned comparison (io::fly_comparison) into `out` (a staging folder; `shown` once
// published): each controller's run folder, comparison.{csv,json,md} and the overlays. Returns
// the runs and the table (printed once published).
std::pair<std::vector<RunSummary>, std::string> compare(io::Comparison c, const fs::path& file,
                                                        const fs::path& out, const fs::path& shown,
                                                        io::FigureRenderer* figures) {
  std::vector<RunSummary> runs;
  std::vector<io::ComparisonEntry> entries;
  // What the overlays say (the plant's channels, actuator limits and references), from the
  // first controller's run before it flies: every controller's run has the same.
  const io::FigureOptions overlay =
      c.runs.empty() ? io::FigureOptions{}
                     : io::figure_options(c.runs.front().scenario.scenario, *c.runs.front().run);
  io::fly_comparison(c, [&](io::ComparedRun& r) {
    const std::string folder = io::safe_folder_name(r.spec, "controller");
    runs.push_back(run_one(r.scenario, *r.run, file, out / folder, shown / folder, figures));
    entries.push_back(io::comparison_entry(r, out / folder));
  });
  io::write_file_atomically(out / "comparison.csv", io::comparison_csv(entries));
  io::write_file_atomically(out / "comparison.json", io::comparison_json(c.scenario_name, entries));
  std::string md = io::comparison_markdown(c.scenario_name, entries);
  io::write_file_atomically(out / "comparison.md", md);
  if (figures) {
    const fs::path dir = out / "figures";
    figures->add(
        {dir, io::overlay_scripts(dir, c.scenario_name, entries, overlay), shown / "figures"});
  }
  return {std::move(runs), std::move(md)};
}

// A scenario given by a bare name that is no file here (`afsmc run paper-nominal`): the shipped
// scenario of that name, dir/NAME.toml, when there is one; otherwise what was given (the reader
// then says it cannot open it).
fs::path shipped_or_given(const fs::path& given, const fs::path& dir) {
  std::error_code ec;
  if (given.empty() || given.has_parent_path() || fs::exists(given, ec)) return given;
  fs::path name = given;
  if (name.extension() != ".toml") name += ".toml";
  const fs::path shipped = dir / name;
  return fs::is_regular_file(shipped, ec) ? shipped : given;
}

// `afsmc scenarios`: the shipped scenarios in `dir`, one per line: the name to give `run`, the
// plant and the description.
int list_scenarios(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  if (ec) {
    std::fprintf(stderr, "error: %s: cannot list the shipped scenarios (%s)\n",
                 dir.string().c_str(), ec.message().c_str());
    return kFailure;
  }
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.stem() < b.stem(); });
  std::size_t width = 0;
  for (const fs::path& f : files)
    width = std::max(width, f.stem().string().size());
  for (const fs::path& f : files) {
    const io::ReadScenario s = io::read_scenario_file(f);
    std::printf("%-*s  %-14s  %s\n", static_cast<int>(width), f.stem().string().c_str(),
                std::string(kPlants.name(s.scenario.plant)).c_str(),
                s.scenario.description.c_str());
  }
  std::printf("\n%zu scenarios in %s; `afsmc run NAME` flies one by its name.\n", files.size(),
              dir.string().c_str());
  return kOk;
}

// The cases of `afsmc paper`: those of the registry's plant with a paper hook (paper_cases).
std::span<const std::string_view> paper_cases() {
  std::span<const std::string_view> cases;
  for (const PlantId id : kPlantIds)
    Plants::visit(static_cast<std::size_t>(id), [&](auto plant) {
      if constexpr (requires { decltype(plant)::paper_cases; })
        if (cases.empty()) cases = decltype(plant)::paper_cases;
    });
  return cases;
}

// Under mpirun with several ranks, a command that does not split its work would run it once per
// rank, all on one folder: refused (rank 0 says why), exit 2.
int refuse_under_launcher(const char* command) {
  const int rank = app::rank_among_several();
  if (rank < 0) return 0;
  if (rank == 0)
    std::fprintf(stderr,
                 "error: afsmc %s runs in one process; under mpirun every rank would run all of "
                 "it into the same folder. Run it without mpirun (only afsmc campaign splits its "
                 "runs over ranks)\n",
                 command);
  return kBadInput;
}

// --seed S: a whole number in [0, 2^64 − 1], checked before CLI11 converts it (which would wrap
// "-1" modulo 2^64 and saturate beyond).
const CLI::Validator kSeedValidator(
    [](const std::string& v) -> std::string {
      std::uint64_t seed = 0;
      const char* end = v.data() + v.size();
      const auto [ptr, ec] = std::from_chars(v.data(), end, seed);
      if (!v.empty() && v.find_first_not_of("0123456789") == std::string::npos &&
          ec == std::errc() && ptr == end)
        return {};
      return fmt::format(
          "must be a whole number from 0 to 18446744073709551615 (2^64 − 1), got '{}'", v);
    },
    "SEED", "seed");

}  // namespace

int run_command_line(int argc, char** argv) {
  // Over a file-size limit a write fails (and is reported) instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"afsmc — adaptive fuzzy sliding mode control of under-actuated systems"};
  app.require_subcommand(1);
  app.footer(kExitStatusHelp);
  app.set_version_flag("--version", std::string("afsmc ") + AFSMC_VERSION + "\n");

  fs::path scenario_file, out_dir;
  std::vector<std::string> sets;
  bool no_figures = false;
  fs::path scenario_dir = AFSMC_SCENARIO_DIR;

  auto* run = app.add_subcommand("run", "simulate one scenario and write its outputs");
  run->add_option("scenario", scenario_file, "scenario file (TOML)")->required();
  run->add_option("--out", out_dir, "output directory (default: out/<scenario name>)");
  run->add_option("--set", sets, "override a key: --set depth.k1=0.2 (repeatable)");
  // --set-file FILE: a TOML overlay (e.g. a tuned.toml of `afsmc tune`), its values applied as
  // --set arguments before the command line's own.
  std::vector<fs::path> set_files;
  const std::string set_file_doc =
      "apply a TOML overlay's values (e.g. tuned.toml of afsmc tune) as --set arguments, before "
      "the --set ones (repeatable)";
  run->add_option("--set-file", set_files, set_file_doc);
  run->add_flag("--no-figures", no_figures, "write the data only");
  bool run_margins = false;
  run->add_flag("--margins", run_margins,
                "also measure each loop's margins (afsmc margins, its defaults) into metrics.json");
  bool force = false;
  const std::string force_doc =
      "replace --out even when it is not an afsmc output folder (a folder afsmc replaces holds "
      "only what its afsmc-manifest.json lists, or nothing); never the working folder or its "
      "parents";
  run->add_flag("--force", force, force_doc);

  auto* check = app.add_subcommand("check", "validate a scenario and print it resolved");
  check->add_option("scenario", scenario_file, "scenario file (TOML)")->required();
  check->add_option("--set", sets, "override a key (repeatable)");

  std::string schema_format = "md";
  auto* schema = app.add_subcommand("schema",
                                    "print every scenario key: type, unit, default, "
                                    "accepted values, meaning");
  std::string schema_prefix;
  schema->add_option("prefix", schema_prefix,
                     "only the keys whose dotted path starts with it (depth.afsmc, vehicle.fin), "
                     "as text for the terminal; the plant is the first that has them unless "
                     "--plant says");
  schema->add_option("--format", schema_format, "md (Markdown tables) or toml (annotated file)")
      ->check(CLI::IsMember({"md", "toml"}))
      ->capture_default_str();
  std::string schema_plant(Plants::choices.front().name);
  bool list_plants = false;
  {
    std::vector<std::string> plants(Plants::choices.size());
    std::transform(Plants::choices.begin(), Plants::choices.end(), plants.begin(),
                   [](const schema::Choice& c) { return std::string(c.name); });
    schema->add_option("--plant", schema_plant, "the plant whose scenario keys are printed")
        ->check(CLI::IsMember(plants))
        ->capture_default_str();
    schema->add_flag("--list-plants", list_plants,
                     "print the plants a scenario can fly (`plant = \"NAME\"`), one name per line, "
                     "then exit");
  }

  auto* scenarios = app.add_subcommand(
      "scenarios", "list the shipped scenarios (a command takes one by its name: run NAME)");
  scenarios->add_option("--scenarios", scenario_dir, "where the shipped scenarios are");

  auto* trim = app.add_subcommand("trim", "straight-and-level trim of the scenario's vehicle");
  trim->add_option("scenario", scenario_file,
                   "scenario file (TOML); default: the canonical vehicle");
  trim->add_option("--set", sets, "override a key (repeatable)");

  io::MarginsOptions margins_options;
  auto* margins = app.add_subcommand(
      "margins", "gain, phase and delay margins of each channel's loop, broken at its command");
  margins->add_option("scenario", scenario_file, "scenario file (TOML)")->required();
  margins->add_option("--set", sets, "override a key (repeatable)");
  margins->add_option("--set-file", set_files, set_file_doc);
  margins->add_option("--record-s", margins_options.record_s,
                      "the record T [s]: frequencies are multiples of 2π/T (default 100)");
  margins->add_option("--frequencies", margins_options.frequencies,
                      "at most this many log-spaced frequencies, 2 to 200 (default 40)");
  margins->add_option("--amplitude", margins_options.amplitude,
                      "the injection's RMS as a fraction of the actuator's limit (default 0.01)");
  margins->add_option("--out", out_dir,
                      "also write margins.md, margins.json and loop_response.csv there");
  margins->add_flag("--no-figures", no_figures, "with --out: write the data only");
  margins->add_flag("--force", force, force_doc);

  std::string controllers = "afsmc,smc";
  auto* cmp = app.add_subcommand("compare", "fly several controllers on the same runs");
  cmp->add_option("scenario", scenario_file, "scenario file (TOML)")->required();
  cmp->add_option("--controllers", controllers,
                  "comma-separated controllers; NAME for every channel or one per channel, e.g. "
                  "afsmc,smc,pid,smc/integral_smc")
      ->capture_default_str();
  cmp->add_option("--out", out_dir, "output directory (default: out/compare-<scenario name>)");
  cmp->add_option("--set", sets, "override a key for every run (repeatable)");
  cmp->add_option("--set-file", set_files, set_file_doc);
  cmp->add_flag("--no-figures", no_figures, "write the data only");
  cmp->add_flag("--force", force, force_doc);
  // --realizations N ≥ 2: the statistics of a sweep without a grid instead of one flight.
  io::CampaignOptions compare_realizations;
  int compare_threads = 0;
  cmp->add_option("--realizations", compare_realizations.realizations,
                  "N ≥ 1: with N ≥ 2, fly every controller on the same N realizations (runs "
                  "0…N−1 of the campaign of the scenario, as for sweep; no trajectories) and "
                  "write means with 95 % intervals and the paired differences (paired.md)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  cmp->add_option("--seed", compare_realizations.seed,
                  "with --realizations: the campaign seed S, as for campaign")
      ->check(kSeedValidator);
  cmp->add_option("--threads", compare_threads,
                  "with --realizations: worker threads ≥ 1 (default: the cores)")
      ->check(CLI::Range(1, 4096));

  auto* paper =
      app.add_subcommand("paper", "reproduce the paper's Section 5 (figures and summary)");
  paper->add_option("--out", out_dir, "output directory (default: out/paper)");
  paper->add_option("--scenarios", scenario_dir, "where the shipped scenarios are");
  paper->add_flag("--no-figures", no_figures, "write the data only");
  paper->add_flag("--force", force, force_doc);
  std::vector<std::string> paper_sets;  // refused: the paper's cases fly as written
  paper->add_option("--set", paper_sets, "not taken: the paper's cases fly as written");

  app::CampaignCommand campaign_args;
  auto* campaign = app.add_subcommand(
      "campaign", "Monte Carlo campaign: N runs of a scenario, values drawn, in parallel");
  campaign->add_option("scenario", campaign_args.options.scenario_file, "scenario file (TOML)")
      ->required();
  campaign->add_option("--runs", campaign_args.options.runs, "number of runs N ≥ 1")->required();
  campaign
      ->add_option("--threads", campaign_args.threads,
                   "worker threads ≥ 1 (default: the cores available, shared by MPI ranks)")
      ->check(CLI::Range(1, 4096));
  campaign->add_option("--vary", campaign_args.options.vary,
                       "draw a numeric key per run: KEY=uniform(a,b) | normal(mu,sigma) | "
                       "choice(v1,v2,...) (repeatable)");
  campaign->add_option("--set", campaign_args.options.sets,
                       "override a key for every run (repeatable)");
  campaign->add_option("--set-file", set_files, set_file_doc);
  campaign
      ->add_option("--seed", campaign_args.options.seed,
                   "campaign seed S (default: the scenario's simulation.seed); run i flies "
                   "with simulation.seed = SplitMix64 output i+1 of S, >> 1")
      ->check(kSeedValidator);
  campaign->add_option("--out", campaign_args.out,
                       "output directory (default: out/campaign-<scenario name>)");
  campaign->add_flag("--keep-runs", campaign_args.keep_runs,
                     "also write each run's outputs (no figures) into OUT/runs/NNNN/");
  bool campaign_no_figures = false;
  campaign->add_flag("--no-figures", campaign_no_figures, "write the data only");
  campaign->add_flag("--force", campaign_args.force, force_doc);

  app::SweepCommand sweep_args;
  io::CampaignOptions sweep_options;
  std::string sweep_controllers = "afsmc,smc";
  bool sweep_no_figures = false;
  auto* sweep = app.add_subcommand(
      "sweep", "robustness map: every controller on the same grid of values, in parallel");
  sweep->add_option("scenario", sweep_options.scenario_file, "scenario file (TOML)")->required();
  sweep->add_option("--grid", sweep_options.grid,
                    "a grid axis KEY=a:b:n: n values from a to b (repeatable; the first varies "
                    "slowest); none: one point, the scenario as written");
  sweep
      ->add_option("--controllers", sweep_controllers,
                   "comma-separated controllers, as for compare")
      ->capture_default_str();
  sweep
      ->add_option("--realizations", sweep_options.realizations,
                   "runs per grid point R ≥ 1: realization r flies seed r of the campaign in "
                   "every point and for every controller")
      ->capture_default_str();
  sweep->add_option("--threads", sweep_args.threads, "worker threads ≥ 1 (default: the cores)")
      ->check(CLI::Range(1, 4096));
  sweep->add_option("--set", sweep_options.sets, "override a key for every run (repeatable)");
  sweep->add_option("--vary", sweep_options.vary,
                    "also draw a key per realization, as for campaign: realization r draws the "
                    "same values in every point and for every controller (repeatable)");
  sweep->add_option("--set-file", set_files, set_file_doc);
  sweep->add_option("--seed", sweep_options.seed, "campaign seed S, as for campaign")
      ->check(kSeedValidator);
  sweep->add_option("--metric", sweep_args.metric,
                    "the heat maps' second quantity: a channel's IAE or actuator variation as "
                    "runs.csv names it (default: the first channel's IAE; e.g. "
                    "depth_iae_m_s, heading_iae_deg_s, depth_actuator_variation_deg_per_s, "
                    "heading_actuator_variation_deg_per_s)");
  sweep->add_option("--out", sweep_args.out,
                    "output directory (default: out/sweep-<scenario name>)");
  sweep->add_flag("--no-figures", sweep_no_figures, "write the data only");
  sweep->add_flag("--force", force, force_doc);

  app::TuneCommand tune_args;
  std::string tune_controller;
  std::vector<std::string> tune_keys;
  bool tune_no_figures = false;
  auto* tune = app.add_subcommand(
      "tune", "equal-care tuning: minimize a stated cost over training runs, score on others");
  tune->add_option("scenario", tune_args.options.conditions.scenario_file, "scenario file (TOML)")
      ->required();
  tune->add_option("--controller", tune_controller,
                   "the controller tuned, as for compare (NAME, or one per channel: smc/pid)")
      ->required();
  tune->add_option("--tune", tune_keys,
                   "a key searched and its interval: KEY=LO:HI, or KEY=LO:HI:log to search it in "
                   "log scale (repeatable)")
      ->required();
  tune->add_option("--budget", tune_args.options.budget,
                   "evaluations of the optimizer, each over the training runs")
      ->capture_default_str();
  tune->add_option("--train", tune_args.options.train,
                   "training conditions: runs 0…N−1 of the campaign of the scenario, --vary and "
                   "--seed")
      ->capture_default_str();
  tune->add_option("--test", tune_args.options.test,
                   "held-out conditions: the next runs of that campaign, flown by the start and "
                   "the best values")
      ->capture_default_str();
  tune->add_option("--vary", tune_args.options.conditions.vary,
                   "a model error drawn per condition, as for campaign (repeatable)");
  tune->add_option("--set", tune_args.options.conditions.sets,
                   "override a key for every run (repeatable)");
  tune->add_option("--set-file", set_files, set_file_doc);
  tune->add_option("--seed", tune_args.options.conditions.seed,
                   "the conditions' campaign seed S, as for campaign")
      ->check(kSeedValidator);
  tune->add_option("--weight", tune_args.options.cost.variation_weight_s,
                   "w [s] of the cost Σ(IAE + w·actuator variation) per channel")
      ->capture_default_str();
  tune->add_option("--penalty", tune_args.options.cost.penalty,
                   "added to a run's cost when it fails its acceptance (×10 when it diverges)")
      ->capture_default_str();
  tune->add_option("--threads", tune_args.threads, "worker threads ≥ 1 (default: the cores)")
      ->check(CLI::Range(1, 4096));
  tune->add_option("--out", tune_args.out,
                   "output directory (default: out/tune-<scenario name>-<controller>)");
  tune->add_flag("--no-figures", tune_no_figures, "write the data only");
  tune->add_flag("--force", tune_args.force, force_doc);

  std::string help_command;
  auto* help = app.add_subcommand("help", "print a command's help, with examples: afsmc help run");
  help->add_option("command", help_command, "the command (none: the list of commands)");

  // Every command's help ends with examples, its docs and the exit statuses.
  for (const auto& [name, examples] : kCommandExamples)
    if (CLI::App* sub = subcommand(app, name))
      sub->footer(std::string(examples) + "\n" + kExitStatusHelp);

  // An unknown command gets a suggestion (CLI11 would only say it was not expected).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({}))
      names.push_back(sub->get_name());
    const std::string given = argv[1];
    if (std::find(names.begin(), names.end(), given) == names.end()) {
      const std::string hint = did_you_mean(given, names);
      std::string list;
      for (const std::string& n : names)
        list += (list.empty() ? "" : ", ") + n;
      std::fprintf(
          stderr, "error: '%s' is not a command%s (the commands: %s; see --help)\n", given.c_str(),
          hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint).c_str(), list.c_str());
      return kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (help->parsed()) {
    if (help_command.empty()) {
      std::fputs(app.help().c_str(), stdout);
      return kOk;
    }
    const CLI::App* sub = subcommand(app, help_command);
    if (sub == nullptr || sub == help) {
      std::vector<std::string> names;
      for (const CLI::App* s : app.get_subcommands({}))
        if (s != help) names.push_back(s->get_name());
      const std::string hint = did_you_mean(help_command, names);
      std::fprintf(stderr, "error: afsmc help %s: '%s' is not a command%s (the commands: %s)\n",
                   help_command.c_str(), help_command.c_str(),
                   hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint).c_str(),
                   fmt::format("{}", fmt::join(names, ", ")).c_str());
      return kBadInput;
    }
    std::fputs(sub->help().c_str(), stdout);
    return kOk;
  }
  if (paper->parsed() && !paper_sets.empty()) {
    std::fprintf(stderr,
                 "error: afsmc paper --set %s: the paper's cases fly as written and take no "
                 "--set; run or compare a case with it instead (afsmc run paper-disturbed --set "
                 "%s)\n",
                 paper_sets.front().c_str(), paper_sets.front().c_str());
    return kBadInput;
  }

  // The overlays' values go before the command line's own --set arguments.
  try {
    std::vector<std::string> overlay;
    for (const fs::path& f : set_files)
      for (std::string& a : io::overlay_assignments(f))
        overlay.push_back(std::move(a));
    for (std::vector<std::string>* v : {&sets, &campaign_args.options.sets, &sweep_options.sets,
                                        &tune_args.options.conditions.sets})
      v->insert(v->begin(), overlay.begin(), overlay.end());
  } catch (const io::ScenarioError& e) {
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kBadInput);
  }

  // A bare name is a shipped scenario's (afsmc scenarios lists them).
  for (fs::path* f : {&scenario_file, &campaign_args.options.scenario_file,
                      &sweep_options.scenario_file, &tune_args.options.conditions.scenario_file}) {
    *f = shipped_or_given(*f, scenario_dir);
    std::error_code ec;
    if (!f->empty() && !f->has_parent_path() && !fs::exists(*f, ec)) {
      std::fprintf(stderr,
                   "error: %s: no such scenario file here, and no shipped scenario of that name "
                   "(`afsmc scenarios` lists them)\n",
                   f->string().c_str());
      return kBadInput;
    }
  }

  if (campaign->parsed()) {
    campaign_args.figures = !campaign_no_figures;
    return app::run_campaign_command(campaign_args);
  }
  // A sweep's campaigns, one per controller (the same grid, realizations, --set and seed; each
  // with its channels' controller overrides); without a grid, R runs of the scenario as written.
  const auto sweep_campaigns = [&](const io::CampaignOptions& options,
                                   const std::string& controller_list, app::SweepCommand& into) {
    const io::ReadScenario base = io::read_scenario_file(options.scenario_file, options.sets);
    into.scenario_name = display_name(base.scenario, options.scenario_file);
    std::vector<std::string> channels;
    {
      const auto r = io::assemble(base);
      for (std::size_t c = 0; c < r->channel_count(); ++c)
        channels.push_back(r->channel(c).name);
    }
    for (const std::string& spec : io::controller_specs(controller_list)) {
      io::CampaignOptions o = options;
      if (o.grid.empty()) o.runs = o.realizations;
      for (std::string& override_ : io::controller_overrides(file_reader(options.scenario_file),
                                                             options.sets, spec, channels))
        o.sets.push_back(std::move(override_));
      into.controllers.emplace_back(spec, std::move(o));
    }
  };
  if (sweep->parsed()) {
    if (const int refused = refuse_under_launcher("sweep")) return refused;
    try {
      sweep_args.figures = !sweep_no_figures;
      sweep_args.force = force;
      sweep_campaigns(sweep_options, sweep_controllers, sweep_args);
    } catch (const io::ScenarioError& e) {
      return print_error(e, kBadInput);
    }
    return app::run_sweep_command(sweep_args);
  }
  if (cmp->parsed() && compare_realizations.realizations <= 1)
    for (const char* option : {"--seed", "--threads"})
      if (cmp->count(option) > 0) {
        std::fprintf(stderr,
                     "error: %s: only with --realizations N ≥ 2 (one flight flies the "
                     "scenario's own seed, on one thread per controller)\n",
                     option);
        return kBadInput;
      }
  if (cmp->parsed() && compare_realizations.realizations > 1) {
    if (const int refused = refuse_under_launcher("compare")) return refused;
    app::SweepCommand realizations;
    try {
      compare_realizations.scenario_file = scenario_file;
      compare_realizations.sets = sets;
      realizations.figures = !no_figures;
      realizations.force = force;
      realizations.threads = compare_threads;
      realizations.out =
          out_dir.empty()
              ? fs::path("out") /
                    ("compare-" + io::safe_folder_name(scenario_file.stem().string(), "scenario"))
              : out_dir;
      sweep_campaigns(compare_realizations, controllers, realizations);
    } catch (const io::ScenarioError& e) {
      return print_error(e, kBadInput);
    }
    return app::run_sweep_command(realizations);
  }

  if (tune->parsed()) {
    if (const int refused = refuse_under_launcher("tune")) return refused;
    try {
      tune_args.figures = !tune_no_figures;
      io::CampaignOptions& c = tune_args.options.conditions;
      const io::ReadScenario base = io::read_scenario_file(c.scenario_file, c.sets);
      const std::string scenario = display_name(base.scenario, c.scenario_file);
      std::vector<std::string> channels;
      {
        const auto r = io::assemble(base);
        for (std::size_t ch = 0; ch < r->channel_count(); ++ch)
          channels.push_back(r->channel(ch).name);
      }
      const std::vector<std::string> specs = io::controller_specs(tune_controller);
      if (specs.size() != 1)
        throw io::TuneError(fmt::format(
            "--controller {}: give one controller (compare flies several)", tune_controller));
      for (std::string& o :
           io::controller_overrides(file_reader(c.scenario_file), c.sets, specs.front(), channels))
        c.sets.push_back(std::move(o));
      for (const std::string& k : tune_keys)
        tune_args.options.keys.push_back(io::TunedKey::parse(k));
      tune_args.name = scenario + ", " + specs.front();
      tune_args.folder_name = io::safe_folder_name(scenario, "scenario") + "-" +
                              io::safe_folder_name(specs.front(), "controller");
    } catch (const io::ScenarioError& e) {
      return print_error(e, kBadInput);
    } catch (const io::TuneError& e) {
      return print_error(e, kBadInput);
    }
    return app::run_tune_command(tune_args);
  }

  try {
    if (scenarios->parsed()) return list_scenarios(scenario_dir);
    if (check->parsed()) {
      const io::ReadScenario s = io::read_scenario_file(scenario_file, sets);
      (void)io::assemble(s);
      std::fputs(io::to_toml(s.scenario).c_str(), stdout);
      return kOk;
    }
    if (schema->parsed()) {
      if (!schema_prefix.empty())
        return print_schema_keys(schema_prefix, schema->count("--plant") > 0 ? schema_plant : "");
      if (list_plants) {
        for (const schema::Choice& c : Plants::choices)
          std::printf("%.*s\n", static_cast<int>(c.name.size()), c.name.data());
        return kOk;
      }
      PlantId plant{};
      for (const PlantId id : kPlantIds)
        if (kPlants.name(id) == schema_plant) plant = id;
      std::fputs(
          (schema_format == "toml" ? io::schema_toml(plant) : io::schema_markdown(plant)).c_str(),
          stdout);
      return kOk;
    }
    if (trim->parsed()) {
      const io::ReadScenario s = scenario_file.empty()
                                     ? io::read_scenario("", "(defaults)", sets)
                                     : io::read_scenario_file(scenario_file, sets);
      print_trim(s);
      return kOk;
    }
    if (margins->parsed()) {
      margins_options.scenario_file = scenario_file;
      margins_options.sets = sets;
      const io::MarginsResult m = io::measure_margins(margins_options);
      const std::string md = io::margins_markdown(m);
      bool figures_failed = false;
      if (!out_dir.empty()) {
        const app::StopSignalGuard stop_signals;
        io::OutputFolder folder(out_dir, {"margins", force});
        io::write_file_atomically(folder.path() / "margins.md", md);
        io::write_file_atomically(folder.path() / "margins.json", io::margins_json(m));
        io::write_file_atomically(folder.path() / "loop_response.csv", io::loop_response_csv(m));
        if (!no_figures) {
          const io::FigureReport f =
              io::render_figure_scripts(folder.path() / "figures", io::margins_figure_scripts(m));
          app::print_figure_message(f.message, folder.path(), out_dir);
          figures_failed = !f.failed.empty();
        }
        folder.publish();
      }
      std::fputs(md.c_str(), stdout);
      for (const io::ChannelLoop& c : m.channels)
        if (!c.linear())
          std::fprintf(stderr, "warning: the %s loop does not answer linearly (distortion %s %%)\n",
                       c.channel.c_str(), io::md_number(100.0 * c.distortion).c_str());
      if (!out_dir.empty()) std::printf("\noutputs in %s\n", out_dir.string().c_str());
      return figures_failed ? kFailure : kOk;
    }
    // The commands that write a folder: everything is read and assembled first (a bad input
    // writes nothing), then the folder is taken, with SIGINT/SIGTERM caught from before its
    // staging folder exists; what they print names the folder once it is published.
    if (run->parsed()) {
      if (const int refused = refuse_under_launcher("run")) return refused;
      const io::ReadScenario s = io::read_scenario_file(scenario_file, sets);
      std::unique_ptr<sim::Run> assembled = io::assemble(s);
      std::string margins_section;  // measured before anything is written: a failure writes nothing
      if (run_margins)
        margins_section = io::margins_json_member(io::measure_margins({scenario_file, sets}));
      if (out_dir.empty()) out_dir = default_out("", s.scenario, scenario_file);
      const app::StopSignalGuard stop_signals;
      io::OutputFolder folder(out_dir, {"run", force});
      const auto start = std::chrono::steady_clock::now();
      std::optional<io::FigureRenderer> figures;
      if (!no_figures) figures.emplace();
      const RunSummary r = run_one(s, *assembled, scenario_file, folder.path(), out_dir,
                                   figures ? &*figures : nullptr, margins_section);
      std::vector<std::string> failed;
      if (figures) failed = wait_for_figures(*figures, "1 run", start);
      folder.publish();
      print_lines({r});
      return exit_status({r}, failed);
    }
    if (cmp->parsed()) {
      if (const int refused = refuse_under_launcher("compare")) return refused;
      io::Comparison planned =
          io::plan_comparison(file_reader(scenario_file), sets, io::controller_specs(controllers),
                              scenario_file.stem().string());
      if (out_dir.empty())
        out_dir = fs::path("out") /
                  ("compare-" + io::safe_folder_name(scenario_file.stem().string(), "scenario"));
      const app::StopSignalGuard stop_signals;
      io::OutputFolder folder(out_dir, {"compare", force});
      const auto start = std::chrono::steady_clock::now();
      std::optional<io::FigureRenderer> figures;
      if (!no_figures) figures.emplace();
      const auto [runs, table] = compare(std::move(planned), scenario_file, folder.path(), out_dir,
                                         figures ? &*figures : nullptr);
      std::vector<std::string> failed;
      if (figures) failed = wait_for_figures(*figures, "the runs and the overlays", start);
      folder.publish();
      print_lines(runs);
      std::fputs(table.c_str(), stdout);
      return exit_status(runs, failed);
    }
    if (paper->parsed()) {
      if (const int refused = refuse_under_launcher("paper")) return refused;
      std::vector<std::pair<fs::path, io::ReadScenario>> cases;
      std::vector<std::unique_ptr<sim::Run>> assembled;
      for (const std::string_view name : paper_cases()) {
        const fs::path file = scenario_dir / (std::string(name) + ".toml");
        cases.emplace_back(file, io::read_scenario_file(file));
        assembled.push_back(io::assemble(cases.back().second));
      }
      if (out_dir.empty()) out_dir = fs::path("out") / "paper";
      const app::StopSignalGuard stop_signals;
      io::OutputFolder folder(out_dir, {"paper", force});
      const auto start = std::chrono::steady_clock::now();
      std::optional<io::FigureRenderer> figures;
      if (!no_figures) figures.emplace();
      std::vector<RunSummary> runs;
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& [file, read] = cases[i];
        const std::string name = file.stem().string();
        runs.push_back(run_one(read, *assembled[i], file, folder.path() / name, out_dir / name,
                               figures ? &*figures : nullptr));
      }
      std::vector<std::string> failed;
      if (figures) failed = wait_for_figures(*figures, "4 runs", start);
      const std::string md = summary_markdown(runs);
      io::write_file_atomically(folder.path() / "summary.md", md);
      folder.publish();
      print_lines(runs);
      std::fputs(md.c_str(), stdout);
      return exit_status(runs, failed);
    }
  } catch (const io::ScenarioError& e) {
    return print_error(e, kBadInput);
  } catch (const io::OutputFolderRefused& e) {
    return print_error(e, kBadInput);
  } catch (const io::MarginsDiverged& e) {
    return print_error(e, kDiverged);
  } catch (const io::MarginsError& e) {
    return print_error(e, kBadInput);
  } catch (const app::Interrupted& e) {
    return print_error(e, kInterrupted);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  return kFailure;
}

}  // namespace afsmc::cli
