#include "afsmc_io/figures.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "afsmc/make_run.hpp"
#include "afsmc_io/comparison_figures.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "gnuplot_script.hpp"

namespace {

namespace fs = std::filesystem;
using afsmc::io::figure_scripts;
using afsmc::io::FigureOptions;
using afsmc::io::FigureRenderer;
using afsmc::io::FigureReport;
using afsmc::io::FigureScript;
using afsmc::io::RenderOptions;
using afsmc::io::write_run_figures;

constexpr int kRules = 6;
constexpr double kPi = 3.14159265358979323846;
constexpr double kLimit = 13.6 * kPi / 180.0;

//! Every column the simulator writes, with kRules singletons per channel.
std::vector<std::string> all_columns() {
  std::vector<std::string> c{
      "t",         "x",           "y",           "z",       "phi",    "theta",       "psi",
      "u",         "v",           "w",           "p",       "q",      "r",           "delta_s",
      "delta_r",   "delta_s_cmd", "delta_r_cmd", "s_pitch", "s_yaw",  "kappa_pitch", "kappa_yaw",
      "current_n", "current_e",   "current_d",   "z_ref",   "psi_ref"};
  for (const char* ch : {"pitch", "yaw"})
    for (int k = 0; k < kRules; ++k)
      c.push_back(fmt::format("b_{}_{}", ch, k));
  return c;
}

std::vector<std::string> without(std::vector<std::string> columns,
                                 const std::vector<std::string>& drop) {
  // An entry ending in '*' drops every column with that prefix.
  std::erase_if(columns, [&](const std::string& c) {
    return std::any_of(drop.begin(), drop.end(), [&](const std::string& d) {
      return d.ends_with('*') ? c.starts_with(d.substr(0, d.size() - 1)) : c == d;
    });
  });
  return columns;
}

//! A plausible value of column `name` at time t: a dive to 10 m, a turn from 170° to 190° (the
//! heading wraps from +π to −π at t ≈ 10 s; the reference 190° is logged as −170°), stern planes
//! chattering at the limit between t = 60 and 65 s only, rudders equal to their command except
//! before t = 10 s.
double synthetic(const std::string& name, double t) {
  const double settle = 1.0 - std::exp(-t / 15.0);
  if (name == "t") return t;
  if (name == "x") return 1.5 * t;
  if (name == "y") return 30.0 * settle * settle;
  if (name == "z") return 10.0 * settle + 0.3 * std::exp(-t / 30.0) * std::sin(t / 3.0);
  if (name == "z_ref") return 10.0;
  if (name == "psi" || name == "psi_ref") {
    const double unwrapped = (name == "psi" ? 170.0 + 20.0 * settle : 190.0) * kPi / 180.0;
    return unwrapped > kPi ? unwrapped - 2 * kPi : unwrapped;  // wrapped into (−π, π]
  }
  if (name == "phi") return 0.02 * std::sin(t / 2.0);
  if (name == "theta") return -0.4 * std::exp(-t / 10.0) * std::sin(t / 5.0);
  if (name == "delta_s" || name == "delta_s_cmd") {
    const auto k = static_cast<long>(std::lround(t / 0.5));
    if (t >= 60.0 && t < 65.0) return (k % 2 == 0 ? 1 : -1) * kLimit;
    return -0.05 * std::exp(-t / 20.0) - (name == "delta_s_cmd" ? 0.01 : 0.0);
  }
  if (name == "delta_r" || name == "delta_r_cmd")
    return std::clamp(0.5 * std::exp(-t / 10.0), -kLimit, kLimit) +
           (name == "delta_r_cmd" && t < 10.0 ? 0.02 : 0.0);
  if (name == "s_pitch") return std::exp(-t / 10.0) * std::cos(t);
  if (name == "s_yaw") return 2.0 * std::exp(-t / 8.0);
  if (name == "kappa_pitch") return 0.5 * settle;
  if (name == "kappa_yaw") return 0.8 * settle;
  if (name == "current_n") return 0.3 + 0.05 * std::sin(t / 7.0);
  if (name == "current_e") return 0.2 + 0.05 * std::cos(t / 11.0);
  if (name == "current_d") return 0.01 * std::sin(t / 5.0);
  if (name.rfind("b_", 0) == 0) {
    const int k = std::stoi(name.substr(name.rfind('_') + 1));
    return (k - 2.5) * 0.1 * (1.0 + 0.5 * settle);
  }
  return 1.5;  // u, v, w, p, q, r
}

fs::path temp_dir(const std::string& test) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("afsmc_figures_{}_{}", test, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

//! A fresh run directory with a trajectory.csv of `rows` rows (every 0.5 s) over `csv_columns`.
fs::path make_run_dir(const std::string& test, const std::vector<std::string>& csv_columns,
                      int rows = 300) {
  const fs::path dir = temp_dir(test);
  std::ofstream out(dir / "trajectory.csv");
  out << fmt::format("{}\n", fmt::join(csv_columns, ","));
  for (int k = 0; k < rows; ++k) {
    std::vector<double> row;
    for (const auto& c : csv_columns)
      row.push_back(synthetic(c, 0.5 * k));
    out << fmt::format("{}\n", fmt::join(row, ","));
  }
  // The actuators' last 100 control periods (10 ms) to the log's last sample: the stern planes
  // chattering at the limit as their command held (δ_s(t_k+1) = its command at t_k), the
  // rudders lagging behind theirs.
  std::ofstream window(dir / "actuator_window.csv");
  window << "t_delta_s,delta_s,delta_s_cmd,t_delta_r,delta_r,delta_r_cmd\n";
  const double end = 0.5 * (rows - 1);
  const auto chatter = [](int i) { return (i % 3 == 0 ? 1 : -1) * kLimit; };
  for (int i = 0; i <= 100; ++i) {
    const double t = end - 0.01 * (100 - i);
    window << fmt::format("{},{},{},{},{},{}\n", t, chatter(i - 1), chatter(i), t,
                          0.1 * std::sin(t), 0.1 * std::sin(t + 0.3));
  }
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

//! The options of a REMUS run: its two channels, the fins' limit kLimit (none: +inf).
FigureOptions options(std::string title = "unit test", double limit = kLimit) {
  FigureOptions o;
  o.title = std::move(title);
  o.plant = afsmc::plant_id<afsmc::plants::remus100::Remus100Plant>;
  o.references = {"10 m", "190°"};
  for (const auto& [actuator, surface] : {std::pair{"delta_s", "pitch"}, {"delta_r", "yaw"}}) {
    FigureOptions::Channel c;
    c.spec.actuator = actuator;
    c.spec.actuator_unit = "rad";
    c.spec.actuator_limit = limit;
    // The AFSMC's columns by role (sim::Run::law), as the REMUS's autopilot names them.
    c.law.controller = "afsmc";
    c.law.sliding = fmt::format("s_{}", surface);
    c.law.lyapunov = fmt::format("v_{}", surface);
    c.law.switching_gain = fmt::format("kappa_{}", surface);
    for (int k = 0; k < kRules; ++k)
      c.law.singletons.push_back(fmt::format("b_{}_{}", surface, k));
    o.channels.push_back(c);
  }
  // The zooms a run of ideal stern planes and lagging rudders has (make_run_dir's window).
  o.zooms = {{"delta_s", 100, 0.01, true, true}, {"delta_r", 100, 0.01, false, true}};
  return o;
}

const std::vector<std::string> kAllFigures{
    "depth",          "heading",  "stern_planes", "rudders",        "plan_view",
    "trajectory_3d",  "current",  "sliding",      "adaptive_gains", "singletons_pitch",
    "singletons_yaw", "attitude", "summary"};

std::vector<std::string> figure_names(const std::vector<FigureScript>& scripts) {
  std::vector<std::string> n;
  for (const auto& s : scripts)
    if (s.figure) n.push_back(s.name);
  return n;
}

const std::string& text_of(const std::vector<FigureScript>& scripts, const std::string& name) {
  for (const auto& s : scripts)
    if (s.name == name) return s.text;
  throw std::out_of_range(name);
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

//! Every literal title of a script: `title '…'` (legend entries, figure and panel titles) and
//! `set label N '…'`.
std::vector<std::string> literal_titles(const std::string& script) {
  std::vector<std::string> out;
  static const std::regex re(R"((?:title|label \d+) '((?:[^']|'')*)')");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), re);
       it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

//! Sets an environment variable for the lifetime of the guard; restores it after.
class EnvGuard {
 public:
  EnvGuard(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~EnvGuard() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

//! A fake `gnuplot` in DIR/bin: logs each invocation (its working directory) to DIR/calls.log,
//! then does `body` (a shell fragment; $fake is the "make every figure" loop).
fs::path fake_gnuplot(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir / "bin");
  const fs::path exe = dir / "bin" / "gnuplot";
  std::ofstream(exe) << fmt::format(
      "#!/bin/sh\n"
      "echo \"$PWD\" >> '{}'\n"
      "make_all() {{\n"
      "  while IFS= read -r line; do\n"
      "    case \"$line\" in\n"
      "      \"load '\"*) name=${{line#load \\'}}; name=${{name%.gp\\'}}\n"
      "        printf 'PNG' > \"$name.png\"; printf '<svg/>' > \"$name.svg\"\n"
      "        echo \"afsmc: made $name\" >&2\n"
      "        if [ -n \"$ONE_THEN_HANG\" ]; then /bin/sleep 30; fi ;;\n"
      "    esac\n"
      "  done\n"
      "}}\n"
      "{}\n",
      (dir / "calls.log").string(), body);
  ::chmod(exe.c_str(), 0755);
  return dir / "bin";
}

int lines_of(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// ---------------------------------------------------------------------------------------------

TEST(FigureScripts, EveryFigureLoadsCommonAndWritesPngAndSvg) {
  const auto scripts = figure_scripts(all_columns(), options());
  ASSERT_FALSE(scripts.empty());
  EXPECT_EQ(scripts.front().name, "common");
  EXPECT_FALSE(scripts.front().figure);
  EXPECT_EQ(figure_names(scripts), kAllFigures);
  for (const auto& s : scripts) {
    if (!s.figure) continue;
    SCOPED_TRACE(s.name);
    EXPECT_TRUE(contains(s.text, "reset\nload 'common.gp'\n"));
    EXPECT_TRUE(contains(s.text, "set terminal pngcairo size"));
    EXPECT_TRUE(contains(s.text, "set terminal svg size"));
    EXPECT_TRUE(contains(s.text, fmt::format("set output '{}.png'", s.name)) ||
                contains(s.text, fmt::format("set output '{}.'.ext", s.name)));
    EXPECT_TRUE(contains(s.text, "unit test: ")) << "the title heads every figure";
    EXPECT_FALSE(contains(s.text, "trajectory.csv' using")) << "data come from common.gp";
  }
  // Single-panel figures share one canvas; the summary is a 2×3 multiplot.
  EXPECT_TRUE(contains(text_of(scripts, "depth"), "set terminal pngcairo size 1000,600"));
  {
    // Six panels, each placed at screen fractions (a `reset` inside the multiplot would undo
    // the places and draw every panel over the whole canvas).
    const std::string& summary = text_of(scripts, "summary");
    std::size_t panels = 0;
    for (std::size_t p = summary.find("set lmargin at screen"); p != std::string::npos;
         p = summary.find("set lmargin at screen", p + 1))
      ++panels;
    EXPECT_EQ(panels, 6U);
    EXPECT_FALSE(contains(summary.substr(summary.find("set multiplot")), "reset"));
  }
  EXPECT_TRUE(contains(text_of(scripts, "summary"), "size 1500,900"));
  EXPECT_TRUE(contains(text_of(scripts, "summary"), "κ̂"));
}

TEST(FigureScripts, CommonReadsTheCsvOnceByNameInDegreesAndUnwrapsTheHeading) {
  const auto scripts = figure_scripts(all_columns(), options());
  const std::string& common = text_of(scripts, "common");
  EXPECT_TRUE(contains(common, "plot '../trajectory.csv' using (column(\"t\"))"));
  EXPECT_TRUE(contains(common, "set datafile separator ','"));
  EXPECT_TRUE(contains(common, "unwrap(column(\"psi\"))"));
  EXPECT_TRUE(contains(common, "ssa(column(\"psi_ref\") - column(\"psi\"))"));
  EXPECT_TRUE(contains(common, "(deg(column(\"delta_s\")))"));
  EXPECT_TRUE(contains(common, "differs(column(\"delta_s_cmd\"), column(\"delta_s\"))"));
  EXPECT_TRUE(contains(common, "(column(\"z\"))"));
  EXPECT_FALSE(contains(common, "deg(column(\"z\"))")) << "depth is in metres";
  for (int k = 0; k < kRules; ++k)
    EXPECT_TRUE(contains(common, fmt::format("(column(\"b_yaw_{}\"))", k)));
  // Once per session: a guard on the folder the data were read in.
  EXPECT_TRUE(contains(common, "afsmc_series_of ne GPVAL_PWD"));
  // The series in each datablock fit gnuplot's 14 columns of `using`.
  std::istringstream lines(common);
  for (std::string line; std::getline(lines, line);) {
    if (contains(line, "with table")) {
      EXPECT_LE(std::count(line.begin(), line.end(), ':'), 13) << line;
    }
  }
}

TEST(FigureScripts, FinFiguresDrawTheLimitsAZoomAndTheCommandOnlyWhereItDiffers) {
  const auto scripts = figure_scripts(all_columns(), options());
  const std::string& common = text_of(scripts, "common");
  EXPECT_TRUE(contains(common, "afsmc_fin_limit = 13.6")) << "the limit in degrees";
  EXPECT_TRUE(contains(common, "differs(c, a) = abs(c - a) > pi/1800 ? deg(c) : NaN"));
  for (const char* fin : {"stern_planes", "rudders"}) {
    SCOPED_TRACE(fin);
    const std::string& s = text_of(scripts, fin);
    EXPECT_TRUE(contains(s, "afsmc_fin_limit with lines ls 4"));
    EXPECT_TRUE(contains(s, "-afsmc_fin_limit with lines ls 4"));
    EXPECT_TRUE(contains(s, "limit ±%.4g°"));
    EXPECT_TRUE(contains(s, "set multiplot"));
    // The zoom from the control-rate samples, the command as the steps it is.
    EXPECT_TRUE(contains(s, "zoom: the last 100 control periods of 10 ms"));
    EXPECT_TRUE(contains(s, "'../actuator_window.csv' using (column(\"t_"));
    EXPECT_TRUE(contains(s, "with steps"));
  }
  // Ideal stern planes are their command held: one curve, no command markers.
  const std::string& stern = text_of(scripts, "stern_planes");
  EXPECT_TRUE(contains(stern, "δ_s = its command, held over each period"));
  EXPECT_FALSE(contains(stern, "(where it differs)"));
  // Lagging rudders: the command where it differs, the actual at every control sample.
  const std::string& rudders = text_of(scripts, "rudders");
  EXPECT_TRUE(contains(rudders, "(where it differs)"));
  EXPECT_TRUE(contains(rudders, "actual δ_r, every 10 ms"));
  EXPECT_TRUE(contains(common, "afsmc_zoom_delta_s_from"));
  EXPECT_TRUE(contains(common, "afsmc_zoom_delta_r_hi"));
  EXPECT_TRUE(contains(text_of(scripts, "summary"), "afsmc_fin_limit with lines ls 4"));
  // Without a window (no actuator_window.csv): the whole run only, the command where it differs.
  FigureOptions unzoomed = options();
  unzoomed.zooms.clear();
  const auto plain = figure_scripts(all_columns(), unzoomed);
  EXPECT_FALSE(contains(text_of(plain, "stern_planes"), "zoom: "));
  EXPECT_FALSE(contains(text_of(plain, "common"), "actuator_window.csv"));
  EXPECT_TRUE(contains(text_of(plain, "stern_planes"), "(where it differs)"));
  // Without a limit: none drawn.
  const FigureOptions no_limit = options("unit test", std::numeric_limits<double>::infinity());
  EXPECT_TRUE(contains(text_of(figure_scripts(all_columns(), no_limit), "common"),
                       "afsmc_fin_limit = NaN"));
}

TEST(FigureScripts, LegendsAndTitlesAreWordsAndSymbolsNotColumnNames) {
  const auto scripts = figure_scripts(all_columns(), options());
  for (const auto& s : scripts) {
    if (!s.figure) continue;
    const auto titles = literal_titles(s.text);
    EXPECT_FALSE(titles.empty()) << s.name;
    for (const std::string& t : titles) {
      SCOPED_TRACE(s.name + ": " + t);
      for (const char* raw : {"kappa", "b_pitch", "b_yaw", "delta_", "_cmd", "psi", "z_ref",
                              "s_pitch", "s_yaw", "current_", "theta", "phi"})
        EXPECT_FALSE(contains(t, raw)) << raw;
    }
  }
  const auto all_titles = [&](const std::string& name) {
    return fmt::format("{}", fmt::join(literal_titles(text_of(scripts, name)), "|"));
  };
  EXPECT_TRUE(contains(all_titles("adaptive_gains"), "κ̂ pitch"));
  EXPECT_TRUE(contains(all_titles("singletons_pitch"), "b̂_{1}"));
  EXPECT_TRUE(contains(all_titles("singletons_pitch"), fmt::format("b̂_{{{}}}", kRules)));
  EXPECT_TRUE(contains(all_titles("singletons_pitch"), "B̂"));
  EXPECT_TRUE(contains(all_titles("stern_planes"), "δ_s"));
  EXPECT_TRUE(contains(all_titles("rudders"), "δ_r"));
  EXPECT_TRUE(contains(all_titles("heading"), "ψ"));
  EXPECT_TRUE(contains(text_of(scripts, "adaptive_gains"), "set ylabel 'switching gain κ̂ [rad]'"));
}

TEST(FigureScripts, TitlesCarryTheReferenceOfTheScenarioFlown) {
  const auto read = afsmc::io::read_scenario(
      "", "(test)", {"name=dive", "depth.reference_m=25", "heading.reference_deg=-45"});
  const FigureOptions o = afsmc::io::figure_options(read.scenario, *afsmc::make_run(read.scenario));
  EXPECT_EQ(o.title, "dive");
  EXPECT_EQ(o.references, (std::vector<std::string>{"25 m", "-45°"}));
  ASSERT_EQ(o.channels.size(), 2U);
  EXPECT_NEAR(
      o.channels[0].spec.actuator_limit,
      read.scenario.config_of<afsmc::plants::remus100::Remus100Plant>().vehicle.fin_limit_deg *
          kPi / 180,
      1e-12);
  const auto scripts = figure_scripts(all_columns(), o);
  EXPECT_TRUE(contains(text_of(scripts, "depth"), "set title 'dive: depth z, reference 25 m'"));
  EXPECT_TRUE(contains(text_of(scripts, "heading"), "reference -45°"));
  EXPECT_FALSE(contains(text_of(scripts, "depth"), "10 m"));
  EXPECT_TRUE(contains(text_of(scripts, "summary"), "reference 25 m"));

  using afsmc::ReferenceConfig;
  using afsmc::ReferenceKind;
  ReferenceConfig step;
  step.kind = ReferenceKind::step;
  step.initial = 10;
  step.final = 25;
  step.time_s = 20;
  EXPECT_EQ(afsmc::io::describe_reference(step, afsmc::plants::remus100::kDepthUnits),
            "step 10 → 25 m at t = 20 s");
  ReferenceConfig schedule;
  schedule.kind = ReferenceKind::schedule;
  schedule.points = {{20, 30}, {200, -45}};
  EXPECT_EQ(afsmc::io::describe_reference(schedule, afsmc::plants::remus100::kHeadingUnits),
            "schedule 0 → 30 → -45°");
}

TEST(FigureScripts, MissingColumnsDropTheirCurvesAndEmptyFigures) {
  const auto columns = without(all_columns(), {"s_pitch", "s_yaw", "z_ref", "b_yaw_*", "kappa_*"});
  const auto scripts = figure_scripts(columns, options());
  const auto n = figure_names(scripts);
  for (const char* gone : {"sliding", "singletons_yaw", "adaptive_gains"})
    EXPECT_EQ(std::count(n.begin(), n.end(), gone), 0) << gone;
  EXPECT_EQ(n.size(), kAllFigures.size() - 3);
  EXPECT_FALSE(contains(text_of(scripts, "common"), "z_ref"));
  EXPECT_FALSE(contains(text_of(scripts, "depth"), "reference z_d"));
  // Without κ̂ the summary's sixth panel is the attitude.
  EXPECT_TRUE(contains(text_of(scripts, "summary"), "attitude"));
  EXPECT_FALSE(contains(text_of(scripts, "summary"), "κ̂"));
  // Without the time column only the paths in space can be drawn.
  EXPECT_EQ(figure_names(figure_scripts(without(all_columns(), {"t"}), options())),
            (std::vector<std::string>{"plan_view", "trajectory_3d"}));
  EXPECT_TRUE(figure_scripts({"t", "u", "v"}, options()).empty());
}

// The figures take a law's columns by their role (sim::Run::law), not by their names: the
// singletons in the law's order, those the trajectory lacks left out, a look-alike ignored.
TEST(FigureScripts, TheLawsColumnsAreTakenByRoleInTheLawsOrder) {
  FigureOptions o = options();
  o.channels[0].law.singletons = {"b_pitch_0", "b_pitch_2", "b_pitch_10", "b_pitch_missing"};
  const std::vector<std::string> columns{"t",        "b_pitch_10", "b_pitch_2",
                                         "b_pitch_", "b_pitch_x1", "b_pitch_0"};
  const auto scripts = figure_scripts(columns, o);
  ASSERT_EQ(figure_names(scripts), std::vector<std::string>{"singletons_pitch"});
  const std::string& s = text_of(scripts, "common");
  const auto at = [&](const char* c) { return s.find(fmt::format("(column(\"{}\"))", c)); };
  EXPECT_LT(at("b_pitch_0"), at("b_pitch_2"));
  EXPECT_LT(at("b_pitch_2"), at("b_pitch_10"));
  EXPECT_NE(at("b_pitch_10"), std::string::npos);
  EXPECT_FALSE(contains(s, "b_pitch_x1"));
  EXPECT_FALSE(contains(s, "\"b_pitch_\""));
  EXPECT_FALSE(contains(s, "b_pitch_missing"));
  const std::string& f = text_of(scripts, "singletons_pitch");
  EXPECT_TRUE(contains(f, "b̂_{3}")) << "the law's third singleton";
  EXPECT_FALSE(contains(f, "b̂_{4}")) << "the one the trajectory lacks";
  // A law that adapts no gain has no κ̂ column: no κ̂ figure, whatever the columns.
  FigureOptions smc = options();
  for (auto& c : smc.channels) {
    c.law.switching_gain.clear();
    c.law.singletons.clear();
  }
  const auto plain = figure_names(figure_scripts(all_columns(), smc));
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "adaptive_gains"), 0);
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "singletons_pitch"), 0);
}

TEST(FigureScripts, TitleQuotesAndLineBreaksAreMadeHarmless) {
  const auto scripts = figure_scripts({"t", "z"}, options("O'Brien's\nrun"));
  EXPECT_TRUE(contains(text_of(scripts, "depth"), "set title 'O''Brien''s run: "));
  EXPECT_FALSE(contains(text_of(scripts, "depth"), "O'Brien"));
}

TEST(Overlays, OnePanelPerControllerEachWithTheReferenceAndTheSameAxes) {
  const fs::path dir = temp_dir("overlay_scripts");
  std::vector<afsmc::io::ComparisonEntry> entries;
  for (const char* c : {"afsmc", "smc", "pid"}) {
    afsmc::io::ComparisonEntry e;
    e.controller = c;
    e.run_dir = dir / c;
    e.status = "finished";
    entries.push_back(e);
  }
  FigureOptions o = options();
  o.references[0] = "25 m";
  const auto scripts = afsmc::io::overlay_scripts(dir / "figures", "cmp", entries, o);
  EXPECT_EQ(figure_names(scripts),
            (std::vector<std::string>{"depth", "heading", "stern_planes", "rudders"}));
  const std::string& common = text_of(scripts, "common");
  for (const char* c : {"afsmc", "smc", "pid"})
    EXPECT_TRUE(contains(common, fmt::format("'../{}/trajectory.csv'", c))) << c;
  const std::string& depth = text_of(scripts, "depth");
  // Each panel is named in its y label (no box over the data); a name's _ is shown as written.
  for (const char* c : {"afsmc", "smc", "pid"})
    EXPECT_TRUE(contains(depth, fmt::format("set ylabel \"{{/:Bold {}}}\\nz [m]\"", c))) << c;
  EXPECT_FALSE(contains(depth, "boxed"));
  EXPECT_EQ(afsmc::io::gp::enhanced_literal("integral_smc^{2}"), "integral\\_smc\\^\\{2\\}");
  EXPECT_EQ(afsmc::io::gp::double_quote("a\\_b\nc\"d"), "\"a\\\\_b\\nc\\\"d\"");
  const auto count = [](const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count(depth, "title 'reference'"), 3U) << "the reference in every panel";
  EXPECT_TRUE(contains(depth, "set yrange [afsmc_hi:afsmc_lo]")) << "one y range, depth down";
  EXPECT_TRUE(contains(depth, "reference 25 m"));
  EXPECT_EQ(count(text_of(scripts, "stern_planes"), "-afsmc_fin_limit with lines ls 4"), 3U);
  EXPECT_TRUE(contains(common, "afsmc_fin_limit = 13.6"));
  fs::remove_all(dir);
}

TEST(Overlays, AnUnderActuatedPlantsUntrackedAnglesHaveOverlaysOfTheirOwn) {
  // The cart–pole's channel tracks the cart; its pole angle θ is drawn too, in degrees.
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / "cart-pole.toml";
  const afsmc::io::ReadScenario read =
      afsmc::io::read_scenario_file(file, {"simulation.duration_s=1"});
  const auto run = afsmc::io::assemble(read);
  const FigureOptions o = afsmc::io::figure_options(read.scenario, *run);
  const fs::path dir = temp_dir("overlay_angles");
  std::vector<afsmc::io::ComparisonEntry> entries(2);
  entries[0].controller = "afsmc";
  entries[1].controller = "smc";
  for (auto& e : entries) {
    e.run_dir = dir / e.controller;
    e.status = "finished";
  }
  const auto scripts = afsmc::io::overlay_scripts(dir / "figures", "cmp", entries, o);
  EXPECT_EQ(figure_names(scripts), (std::vector<std::string>{"cart", "force", "theta"}));
  EXPECT_TRUE(contains(text_of(scripts, "common"), ":(deg(column(\"theta\")))"));
  EXPECT_TRUE(contains(text_of(scripts, "theta"), "pole angle"));
  EXPECT_TRUE(contains(text_of(scripts, "theta"), "[°]"));
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Rendering, with a fake gnuplot: processes, failures and the timeout.

TEST(FigureRendering, ARunsFiguresComeFromOneGnuplotProcess) {
  const fs::path dir = make_run_dir("one_process", all_columns(), 20);
  const EnvGuard path("PATH", fake_gnuplot(dir, "make_all").c_str());
  const FigureReport report = write_run_figures(dir, all_columns(), options());
  EXPECT_EQ(lines_of(dir / "calls.log"), 1) << "one gnuplot for every figure of the run";
  EXPECT_TRUE(report.failed.empty()) << report.message;
  EXPECT_EQ(report.made, kAllFigures);
  EXPECT_EQ(report.images.size(), 2 * kAllFigures.size());
  EXPECT_TRUE(fs::is_regular_file(dir / "figures" / "figures.gp"));
  const std::string driver = slurp(dir / "figures" / "figures.gp");
  for (const auto& name : kAllFigures)
    EXPECT_TRUE(contains(driver, fmt::format("load '{}.gp'", name))) << name;
  fs::remove_all(dir);
}

TEST(FigureRendering, SeveralFoldersRenderConcurrentlyOneProcessEach) {
  const fs::path dir = temp_dir("concurrent");
  const EnvGuard path("PATH", fake_gnuplot(dir, "/bin/sleep 0.5; make_all").c_str());
  FigureRenderer renderer({.timeout_s = 20, .processes = 2});
  for (int i = 0; i < 4; ++i)
    renderer.add({dir / fmt::format("f{}", i),
                  {{"a", "# a\n"}, {"b", "# b\n"}},
                  dir / fmt::format("shown{}", i)});
  const auto start = std::chrono::steady_clock::now();
  const auto reports = renderer.wait();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(reports.size(), 4U);
  EXPECT_EQ(lines_of(dir / "calls.log"), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(reports[i].made, (std::vector<std::string>{"a", "b"})) << reports[i].message;
    EXPECT_TRUE(contains(reports[i].message, (dir / fmt::format("shown{}", i)).string()))
        << "messages name the folder as shown";
  }
  EXPECT_LT(seconds, 1.9) << "two at a time: about 2 × 0.5 s, not 4 × 0.5 s";
  EXPECT_TRUE(contains(afsmc::io::figure_summary(reports, seconds), "8 of 8 figures"));
  fs::remove_all(dir);
}

TEST(FigureRendering, AHungGnuplotIsKilledAfterTheTimeoutAndLeavesNoImage) {
  const fs::path dir = make_run_dir("timeout", all_columns(), 20);
  const EnvGuard path("PATH", fake_gnuplot(dir, "ONE_THEN_HANG=1 make_all").c_str());
  fs::create_directories(dir / "figures");
  std::ofstream(dir / "figures" / "heading.png") << "stale image of an earlier run";
  const auto start = std::chrono::steady_clock::now();
  RenderOptions render;
  render.timeout_s = 1.0;
  const FigureReport report = write_run_figures(dir, all_columns(), options(), render);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);
  EXPECT_GE(seconds, 0.9);
  EXPECT_TRUE(report.timed_out);
  EXPECT_EQ(report.made, std::vector<std::string>{"depth"}) << "made before it hung";
  EXPECT_EQ(report.failed.size(), kAllFigures.size() - 1);
  EXPECT_TRUE(fs::exists(dir / "figures" / "depth.png"));
  for (std::size_t i = 1; i < kAllFigures.size(); ++i) {
    EXPECT_FALSE(fs::exists(dir / "figures" / (kAllFigures[i] + ".png"))) << kAllFigures[i];
    EXPECT_FALSE(fs::exists(dir / "figures" / (kAllFigures[i] + ".svg"))) << kAllFigures[i];
  }
  EXPECT_TRUE(contains(report.message, "timed out after 1 s")) << report.message;
  // The default timeout comes from the environment.
  {
    const EnvGuard timeout("AFSMC_GNUPLOT_TIMEOUT_S", "2.5");
    EXPECT_EQ(FigureRenderer().timeout_s(), 2.5);
  }
  {
    const EnvGuard timeout("AFSMC_GNUPLOT_TIMEOUT_S", "junk");
    EXPECT_EQ(FigureRenderer().timeout_s(), 60.0);
  }
  fs::remove_all(dir);
}

TEST(FigureRendering, AGnuplotThatDiesReportsEveryFigureFailed) {
  const fs::path dir = make_run_dir("dies", all_columns(), 20);
  const EnvGuard path("PATH", fake_gnuplot(dir, "echo 'segmentation fault' >&2; exit 139").c_str());
  const FigureReport report = write_run_figures(dir, all_columns(), options());
  EXPECT_TRUE(report.made.empty()) << report.message;
  EXPECT_EQ(report.failed, kAllFigures);
  EXPECT_TRUE(contains(report.message, "exit status 139")) << report.message;
  EXPECT_TRUE(contains(report.message, "segmentation fault")) << report.message;
  fs::remove_all(dir);
}

TEST(FigureRendering, WithoutGnuplotWritesScriptsAndSaysHowToGetFigures) {
  const fs::path dir = make_run_dir("nognuplot", all_columns(), 20);
  FigureReport report;
  {
    const EnvGuard path("PATH", "");
    report = write_run_figures(dir, all_columns(), options());
  }
  EXPECT_FALSE(report.gnuplot_found);
  EXPECT_EQ(report.scripts.size(), kAllFigures.size() + 2);  // + common.gp, figures.gp
  EXPECT_TRUE(report.images.empty());
  for (const auto& name : kAllFigures) {
    EXPECT_TRUE(fs::is_regular_file(dir / "figures" / (name + ".gp"))) << name;
    EXPECT_FALSE(fs::exists(dir / "figures" / (name + ".png"))) << name;
  }
  EXPECT_TRUE(contains(report.message, "apt-get install gnuplot-nox")) << report.message;
  EXPECT_TRUE(contains(report.message, "gnuplot figures.gp")) << report.message;
  EXPECT_TRUE(contains(report.message, "cd " + (dir / "figures").string())) << report.message;
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// With the real gnuplot.

TEST(WriteRunFigures, MakesEveryFigureAsPngAndSvg) {
  const fs::path dir = make_run_dir("all", all_columns());
  const FigureReport report = write_run_figures(dir, all_columns(), options("REMUS 'paper' run"));
  ASSERT_TRUE(report.gnuplot_found) << "gnuplot (gnuplot-nox) is a dependency, docs/design.md §6";
  EXPECT_TRUE(report.failed.empty()) << report.message;
  EXPECT_EQ(report.made, kAllFigures);
  EXPECT_EQ(report.images.size(), 2 * kAllFigures.size());
  EXPECT_TRUE(contains(report.message, fmt::format("made {0} of {0}", kAllFigures.size())))
      << report.message;
  for (const auto& name : kAllFigures) {
    SCOPED_TRACE(name);
    const fs::path figures = dir / "figures";
    EXPECT_TRUE(fs::is_regular_file(figures / (name + ".gp")));
    const std::string png = slurp(figures / (name + ".png"));
    ASSERT_GT(png.size(), 1000U);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string svg = slurp(figures / (name + ".svg"));
    EXPECT_TRUE(contains(svg, "<svg"));
    EXPECT_TRUE(contains(svg, "</svg>"));
  }
  // No temporaries of the atomic writes are left beside the scripts.
  for (const auto& e : fs::directory_iterator(dir / "figures"))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
  fs::remove_all(dir);
}

//! Runs gnuplot in `dir` on `commands`; its standard output.
std::string gnuplot_output(const fs::path& dir, const std::string& commands) {
  std::ofstream(dir / "probe.gp") << commands;
  const fs::path out = dir / "probe.out";
  const std::string cmd =
      fmt::format("cd '{}' && gnuplot probe.gp > '{}' 2>&1", dir.string(), out.string());
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(out);
  return slurp(out);
}

TEST(WriteRunFigures, SeriesAreUnwrappedMaskedAndZoomedOnTheLastControlPeriods) {
  const fs::path dir = make_run_dir("series", all_columns());
  const FigureReport report = write_run_figures(dir, all_columns(), options());
  ASSERT_TRUE(report.failed.empty()) << report.message;
  const std::string common = slurp(dir / "figures" / "common.gp");
  // Where common.gp put ψ, ψ_d, δ_r and its command (block and column).
  const auto where = [&](const std::string& what) {
    const std::size_t at = common.find(what);
    EXPECT_NE(at, std::string::npos) << what;
    const std::size_t line = common.rfind("# $series", at);
    const int block = std::stoi(common.substr(line + 9));
    const std::size_t semi = common.rfind("; ", at);
    const int column = std::stoi(common.substr(semi + 2));
    return std::pair{block, column};
  };
  const auto [psi_block, psi] = where("heading ψ, unwrapped");
  const auto [ref_block, psi_ref] = where("reference ψ_d");
  const auto [dr_block, dr_cmd] = where("delta_r_cmd where");
  const std::string out = gnuplot_output(
      dir / "figures",
      fmt::format("load 'common.gp'\nset print '-'\n"
                  "stats $series{0} using {1} nooutput\nprint 'psi ', STATS_min, ' ', STATS_max\n"
                  "array d[1]\nd[1] = 0\np = NaN\n"
                  "stats $series{0} using (d[1] = p == p && abs(${1} - p) > d[1] ? abs(${1} - p) "
                  ": d[1], p = ${1}, 0) nooutput\nprint 'jump ', d[1]\n"
                  "stats $series{2} using {3} nooutput\nprint 'ref ', STATS_min, ' ', STATS_max\n"
                  "stats $series{4} using {5} nooutput\nprint 'cmd ', STATS_records, ' ', "
                  "STATS_invalid\n"
                  "print 'zoom ', afsmc_zoom_delta_s_from, ' ', afsmc_zoom_delta_s_to\n"
                  "print 'range ', afsmc_zoom_delta_s_lo, ' ', afsmc_zoom_delta_s_hi, ' ', "
                  "afsmc_zoom_delta_r_lo, ' ', afsmc_zoom_delta_r_hi\n",
                  psi_block, psi, ref_block, psi_ref, dr_block, dr_cmd));
  std::istringstream in(out);
  std::map<std::string, std::vector<double>> got;
  for (std::string key; in >> key;) {
    std::string line;
    std::getline(in, line);
    std::istringstream values(line);
    for (double v; values >> v;)
      got[key].push_back(v);
  }
  ASSERT_EQ(got["psi"].size(), 2U) << out;
  EXPECT_NEAR(got["psi"][1], 170.0 + 20.0 * (1 - std::exp(-149.5 / 15.0)), 0.01)
      << "the heading continues past 180° instead of jumping to -180°";
  EXPECT_LT(got["jump"].at(0), 10.0) << "no jump of 360° left";
  EXPECT_NEAR(got["ref"].at(0), 190.0, 1e-3) << "ψ_d at its angle nearest ψ";
  EXPECT_NEAR(got["ref"].at(1), 190.0, 1e-3);
  // δ_r differs from its command before t = 10 s only (20 of 300 rows).
  EXPECT_EQ(got["cmd"].at(0), 20.0) << out;
  EXPECT_EQ(got["cmd"].at(1), 280.0) << out;
  // The zoom is actuator_window.csv's last 100 control periods, to the log's end (149.5 s); its
  // range the samples' (δ_s at ±13.6°; δ_r and its command) padded by 8 %.
  ASSERT_EQ(got["zoom"].size(), 2U) << out;
  EXPECT_NEAR(got["zoom"][0], 148.5, 1e-9);
  EXPECT_NEAR(got["zoom"][1], 149.5, 1e-9);
  ASSERT_EQ(got["range"].size(), 4U) << out;
  EXPECT_NEAR(got["range"][0], -13.6 - 0.08 * 27.2, 1e-9);
  EXPECT_NEAR(got["range"][1], 13.6 + 0.08 * 27.2, 1e-9);
  double lo = 1e9, hi = -1e9;  // δ_r and its command over the window [°]
  for (int i = 0; i <= 100; ++i)
    for (const double shift : {0.0, 0.3}) {
      const double v = 0.1 * std::sin(148.5 + 0.01 * i + shift) * 180.0 / kPi;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  EXPECT_NEAR(got["range"][2], lo - 0.08 * (hi - lo), 1e-4);
  EXPECT_NEAR(got["range"][3], hi + 0.08 * (hi - lo), 1e-4);
  fs::remove_all(dir);
}

TEST(WriteRunFigures, DepthFromTheSurfaceTheReferenceUnderTheVehicleAndTheBandsInTheLegend) {
  FigureOptions o = options();
  o.channels[0].band = 0.1346;
  o.channels[0].band_source = "boundary_layer";
  o.channels[1].band = 0.05;
  o.channels[1].band_source = "default";
  const fs::path dir = make_run_dir("depth_range", all_columns());
  const FigureReport report = write_run_figures(dir, all_columns(), o);
  ASSERT_TRUE(report.failed.empty()) << report.message;
  // The reference is drawn first, the vehicle's line over it.
  for (const char* name : {"depth", "heading", "summary"}) {
    const std::string s = slurp(dir / "figures" / (std::string(name) + ".gp"));
    const std::size_t ref = s.find(name == std::string("heading") ? "ψ_d'" : "z_d'");
    const std::size_t own = s.find(name == std::string("heading") ? "'heading ψ'" : "'depth z'");
    if (name != std::string("summary")) {
      ASSERT_NE(own, std::string::npos) << name;
      EXPECT_LT(ref, own) << name;
    }
  }
  // Depth grows downwards from the surface to below the deepest of z and z_d (10 m); the 3-D
  // path's floor too, with the reference depth drawn.
  const std::string out = gnuplot_output(dir / "figures",
                                         "load 'depth.gp'\nset print '-'\n"
                                         "print 'depth ', GPVAL_Y_MIN, ' ', GPVAL_Y_MAX\n"
                                         "load 'trajectory_3d.gp'\n"
                                         "print 'path ', GPVAL_Z_MIN, ' ', GPVAL_Z_MAX\n");
  std::istringstream in(out);
  std::map<std::string, std::pair<double, double>> got;
  for (std::string key; in >> key;)
    in >> got[key].first >> got[key].second;
  double deepest = 10.0;  // z_d
  for (int k = 0; k < 300; ++k)
    deepest = std::max(deepest, synthetic("z", 0.5 * k));
  EXPECT_NEAR(got["depth"].second, 0.0, 1e-9) << out << " (the surface at the top)";
  EXPECT_NEAR(got["depth"].first, deepest * 1.05, 1e-3) << out;  // the datablock's digits
  EXPECT_NEAR(got["path"].second, 0.0, 1e-9) << out;
  EXPECT_GE(got["path"].first, 1.05 * deepest) << out << " (the floor below the path and z_d)";
  EXPECT_TRUE(contains(slurp(dir / "figures" / "trajectory_3d.gp"), "reference depth z_d"));
  // A short run, whose depths lie outside its north range (a one-column stats honours the
  // xrange in force): the 3-D path is still drawn.
  const fs::path short_dir = make_run_dir("depth_range_short", all_columns(), 11);
  const FigureReport short_report = write_run_figures(short_dir, all_columns(), o);
  EXPECT_TRUE(short_report.failed.empty()) << short_report.message;
  fs::remove_all(short_dir);
  // The bands are in the legend, with what Φ is.
  std::vector<std::string> columns = all_columns();
  columns.insert(columns.end(), {"v_pitch", "v_yaw"});
  const std::string lyapunov = text_of(figure_scripts(columns, o), "lyapunov");
  EXPECT_TRUE(contains(lyapunov, "½Φ² pitch, Φ = 0.1346 of the boundary layer")) << lyapunov;
  EXPECT_TRUE(contains(lyapunov, "½Φ² yaw, Φ = 0.05 of the diagnostics'' band (the law has none)"));
  EXPECT_FALSE(contains(lyapunov, "set arrow")) << "no band outside the legend";
  fs::remove_all(dir);
}

TEST(WriteRunFigures, FigureWhoseColumnsAreMissingIsSkipped) {
  const auto columns = without(all_columns(), {"s_pitch", "s_yaw", "b_yaw_*"});
  const fs::path dir = make_run_dir("missing", columns);
  const FigureReport report = write_run_figures(dir, columns, options("missing columns"));
  EXPECT_TRUE(report.failed.empty()) << report.message;
  EXPECT_FALSE(fs::exists(dir / "figures" / "sliding.gp"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "sliding.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "singletons_yaw.gp"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "singletons_pitch.png"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "depth.svg"));
  EXPECT_EQ(report.made.size(), kAllFigures.size() - 2);
  fs::remove_all(dir);
}

TEST(RenderFigureScripts, AFailingFigureIsReportedLeavesNoImageAndTheNextIsStillMade) {
  const fs::path dir = temp_dir("failure");
  std::ofstream(dir / "b.png") << "stale image of an earlier run";
  const auto figure = [](const std::string& name, const std::string& plot) {
    return FigureScript{name, fmt::format("set terminal pngcairo\nset output '{0}.png'\n{1}\n"
                                          "set terminal svg\nset output '{0}.svg'\n{1}\n"
                                          "set output\n",
                                          name, plot)};
  };
  const FigureReport report = afsmc::io::render_figure_scripts(
      dir, {figure("a", "plot x"), figure("b", "plot no_such_function(x)"), figure("c", "plot x")});
  ASSERT_TRUE(report.gnuplot_found);
  EXPECT_EQ(report.made, (std::vector<std::string>{"a", "c"})) << report.message;
  EXPECT_EQ(report.failed, std::vector<std::string>{"b"});
  EXPECT_FALSE(fs::exists(dir / "b.png"));
  EXPECT_FALSE(fs::exists(dir / "b.svg"));
  EXPECT_TRUE(fs::exists(dir / "c.svg"));
  EXPECT_TRUE(contains(report.message, "made 2 of 3")) << report.message;
  EXPECT_TRUE(contains(report.message, "b.gp: ")) << report.message;
  EXPECT_TRUE(contains(report.message, "no_such_function")) << report.message;
  fs::remove_all(dir);
}

TEST(WriteRunFigures, ColumnsTheCsvLacksFailTheFiguresAndLeaveNoImage) {
  // The caller claims columns z and z_ref that trajectory.csv does not have.
  const fs::path dir = make_run_dir("bad_columns", {"t", "phi", "theta"}, 50);
  fs::create_directories(dir / "figures");
  std::ofstream(dir / "figures" / "depth.png") << "stale image of an earlier run";
  const FigureReport report =
      write_run_figures(dir, {"t", "z", "z_ref", "phi", "theta"}, options("bad"));
  ASSERT_TRUE(report.gnuplot_found);
  // The figures that need z fail and leave no image; the attitude, whose columns exist, is made.
  EXPECT_EQ(report.made, std::vector<std::string>{"attitude"}) << report.message;
  EXPECT_EQ(report.failed, (std::vector<std::string>{"depth", "summary"})) << report.message;
  EXPECT_FALSE(fs::exists(dir / "figures" / "depth.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "depth.svg"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "summary.png"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "attitude.png"));
  EXPECT_TRUE(contains(report.message, "depth.gp")) << report.message;
  EXPECT_TRUE(contains(report.message, "no column with header \"z\"")) << report.message;
  fs::remove_all(dir);
}

TEST(WriteRunFigures, MissingTrajectoryThrowsNamingIt) {
  const fs::path dir = temp_dir("none");
  try {
    (void)write_run_figures(dir, all_columns(), options());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), (dir / "trajectory.csv").string())) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "figures"));
  fs::remove_all(dir);
}

}  // namespace
