#include "afsmc_io/figures.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using afsmc::io::figure_scripts;
using afsmc::io::FigureReport;
using afsmc::io::write_run_figures;

constexpr int kRules = 6;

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

//! A plausible value of column `name` at time t (a dive to 10 m and a turn to 170°).
double synthetic(const std::string& name, double t) {
  const double settle = 1.0 - std::exp(-t / 15.0);
  const double pi = 3.14159265358979323846;
  if (name == "t") return t;
  if (name == "x") return 1.5 * t;
  if (name == "y") return 30.0 * settle * settle;
  if (name == "z") return 10.0 * settle + 0.3 * std::exp(-t / 30.0) * std::sin(t / 3.0);
  if (name == "z_ref") return 10.0;
  if (name == "psi") return 170.0 * pi / 180.0 * settle;
  if (name == "psi_ref") return 170.0 * pi / 180.0;
  if (name == "phi") return 0.02 * std::sin(t / 2.0);
  if (name == "theta") return -0.4 * std::exp(-t / 10.0) * std::sin(t / 5.0);
  if (name == "delta_s" || name == "delta_s_cmd")
    return std::clamp(-0.3 * std::exp(-t / 20.0) * std::cos(t / 4.0), -0.26, 0.26) -
           (name == "delta_s_cmd" ? 0.01 : 0.0);
  if (name == "delta_r" || name == "delta_r_cmd")
    return std::clamp(0.5 * std::exp(-t / 10.0), -0.26, 0.26) +
           (name == "delta_r_cmd" ? 0.01 : 0.0);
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

//! A fresh run directory with a trajectory.csv of `rows` rows over `csv_columns`.
fs::path make_run_dir(const std::string& test, const std::vector<std::string>& csv_columns,
                      int rows = 300) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("afsmc_figures_{}_{}", test, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream out(dir / "trajectory.csv");
  out << fmt::format("{}\n", fmt::join(csv_columns, ","));
  for (int k = 0; k < rows; ++k) {
    std::vector<double> row;
    for (const auto& c : csv_columns)
      row.push_back(synthetic(c, 0.5 * k));
    out << fmt::format("{}\n", fmt::join(row, ","));
  }
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::vector<std::string> kAllFigures{
    "depth",   "heading",        "stern_planes",     "rudders",        "trajectory_3d", "current",
    "sliding", "adaptive_gains", "singletons_pitch", "singletons_yaw", "attitude"};

std::vector<std::string> names(const std::vector<afsmc::io::FigureScript>& scripts) {
  std::vector<std::string> n;
  for (const auto& s : scripts)
    n.push_back(s.name);
  return n;
}

const std::string& text_of(const std::vector<afsmc::io::FigureScript>& scripts,
                           const std::string& name) {
  for (const auto& s : scripts)
    if (s.name == name) return s.text;
  throw std::out_of_range(name);
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

//! Sets PATH for the lifetime of the guard; restores it after.
class PathGuard {
 public:
  explicit PathGuard(const char* value) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    ::setenv("PATH", value, 1);
  }
  ~PathGuard() {
    if (old_)
      ::setenv("PATH", old_->c_str(), 1);
    else
      ::unsetenv("PATH");
  }
  PathGuard(const PathGuard&) = delete;
  PathGuard& operator=(const PathGuard&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(FigureScripts, ReadTheCsvByNameShowDegreesAndWriteBothFormats) {
  const auto scripts = figure_scripts(all_columns(), "unit test");
  EXPECT_EQ(names(scripts), kAllFigures);
  for (const auto& s : scripts) {
    SCOPED_TRACE(s.name);
    EXPECT_TRUE(contains(s.text, "set datafile separator ','"));
    EXPECT_TRUE(contains(s.text, "'../trajectory.csv'"));
    EXPECT_TRUE(contains(s.text, "set terminal pngcairo size 1000,600"));
    EXPECT_TRUE(contains(s.text, "set terminal svg size 1000,600"));
    EXPECT_TRUE(contains(s.text, fmt::format("set output '{}.'.ext", s.name)));
    EXPECT_TRUE(contains(s.text, "do for [ext in 'png svg']"));
    EXPECT_TRUE(contains(s.text, "unit test: "));
  }
  const std::string& heading = text_of(scripts, "heading");
  EXPECT_TRUE(contains(heading, "(column(\"psi\")*180/pi)"));
  EXPECT_TRUE(contains(heading, "(column(\"psi_ref\")*180/pi)"));
  EXPECT_TRUE(contains(heading, "[deg]"));
  const std::string& depth = text_of(scripts, "depth");
  EXPECT_TRUE(contains(depth, "set yrange [*:*] reverse"));
  EXPECT_TRUE(contains(depth, "(column(\"z\"))"));
  EXPECT_TRUE(contains(depth, "depth z [m]"));
  EXPECT_FALSE(contains(depth, "180/pi")) << "depth is in metres";
  const std::string& path3d = text_of(scripts, "trajectory_3d");
  EXPECT_TRUE(contains(path3d, "splot"));
  EXPECT_TRUE(contains(path3d, "set zrange [*:*] reverse"));
  EXPECT_TRUE(contains(text_of(scripts, "stern_planes"), "(column(\"delta_s_cmd\")*180/pi)"));
  EXPECT_TRUE(contains(text_of(scripts, "rudders"), "(column(\"delta_r\")*180/pi)"));
  EXPECT_TRUE(contains(text_of(scripts, "attitude"), "(column(\"theta\")*180/pi)"));
  EXPECT_TRUE(contains(text_of(scripts, "current"), "sqrt(column(\"current_n\")**2"));
  EXPECT_TRUE(contains(text_of(scripts, "current"), "[m/s]"));
  const std::string& singletons = text_of(scripts, "singletons_yaw");
  for (int k = 0; k < kRules; ++k)
    EXPECT_TRUE(contains(singletons, fmt::format("(column(\"b_yaw_{}\"))", k)));
  EXPECT_FALSE(contains(singletons, "b_pitch_"));
}

TEST(FigureScripts, SingletonsAreOrderedByIndexAndOddNamesIgnored) {
  std::vector<std::string> columns{"t",        "b_pitch_10", "b_pitch_2",
                                   "b_pitch_", "b_pitch_x1", "b_pitch_0"};
  const auto scripts = figure_scripts(columns, "");
  ASSERT_EQ(names(scripts), std::vector<std::string>{"singletons_pitch"});
  const std::string& s = scripts[0].text;
  const auto at = [&](const char* c) { return s.find(fmt::format("(column(\"{}\"))", c)); };
  EXPECT_LT(at("b_pitch_0"), at("b_pitch_2"));
  EXPECT_LT(at("b_pitch_2"), at("b_pitch_10"));
  EXPECT_NE(at("b_pitch_10"), std::string::npos);
  EXPECT_FALSE(contains(s, "b_pitch_x1"));
  EXPECT_FALSE(contains(s, "\"b_pitch_\""));
}

TEST(FigureScripts, MissingColumnsDropTheirCurvesAndEmptyFigures) {
  const auto columns = without(all_columns(), {"s_pitch", "s_yaw", "z_ref", "b_yaw_*"});
  const auto scripts = figure_scripts(columns, "t");
  const auto n = names(scripts);
  EXPECT_EQ(std::count(n.begin(), n.end(), "sliding"), 0);
  EXPECT_EQ(std::count(n.begin(), n.end(), "singletons_yaw"), 0);
  EXPECT_EQ(n.size(), kAllFigures.size() - 2);
  const std::string& depth = text_of(scripts, "depth");
  EXPECT_TRUE(contains(depth, "column(\"z\")"));
  EXPECT_FALSE(contains(depth, "z_ref"));
  // Without the time column only the path in space can be drawn.
  EXPECT_EQ(names(figure_scripts(without(all_columns(), {"t"}), "")),
            std::vector<std::string>{"trajectory_3d"});
  EXPECT_TRUE(figure_scripts({"t", "u", "v"}, "").empty());
}

TEST(FigureScripts, TitleQuotesAndLineBreaksAreMadeHarmless) {
  const auto scripts = figure_scripts({"t", "z"}, "O'Brien's\nrun");
  ASSERT_EQ(scripts.size(), 1U);
  EXPECT_TRUE(contains(scripts[0].text, "set title 'O''Brien''s run: "));
  EXPECT_FALSE(contains(scripts[0].text, "O'Brien"));
}

TEST(WriteRunFigures, MakesEveryFigureAsPngAndSvg) {
  const fs::path dir = make_run_dir("all", all_columns());
  const FigureReport report = write_run_figures(dir, all_columns(), "REMUS 100 'paper' run");
  ASSERT_TRUE(report.gnuplot_found) << "gnuplot (gnuplot-nox) is a dependency, docs/design.md §6";
  EXPECT_TRUE(report.failed.empty()) << report.message;
  EXPECT_EQ(report.scripts.size(), kAllFigures.size());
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
    EXPECT_TRUE(std::find(report.images.begin(), report.images.end(), figures / (name + ".png")) !=
                report.images.end());
  }
  // No temporaries of the atomic writes are left beside the scripts.
  for (const auto& e : fs::directory_iterator(dir / "figures"))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
  fs::remove_all(dir);
}

TEST(WriteRunFigures, FigureWhoseColumnsAreMissingIsSkipped) {
  const auto columns = without(all_columns(), {"s_pitch", "s_yaw", "b_yaw_*"});
  const fs::path dir = make_run_dir("missing", columns);
  const FigureReport report = write_run_figures(dir, columns, "missing columns");
  EXPECT_TRUE(report.failed.empty()) << report.message;
  EXPECT_FALSE(fs::exists(dir / "figures" / "sliding.gp"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "sliding.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "singletons_yaw.gp"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "singletons_pitch.png"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "depth.svg"));
  EXPECT_EQ(report.scripts.size(), kAllFigures.size() - 2);
  fs::remove_all(dir);
}

TEST(WriteRunFigures, WithoutGnuplotWritesScriptsAndSaysHowToGetFigures) {
  const fs::path dir = make_run_dir("nognuplot", all_columns(), 20);
  FigureReport report;
  {
    const PathGuard guard("");
    report = write_run_figures(dir, all_columns(), "no gnuplot");
  }
  EXPECT_FALSE(report.gnuplot_found);
  EXPECT_EQ(report.scripts.size(), kAllFigures.size());
  EXPECT_TRUE(report.images.empty());
  for (const auto& name : kAllFigures) {
    EXPECT_TRUE(fs::is_regular_file(dir / "figures" / (name + ".gp"))) << name;
    EXPECT_FALSE(fs::exists(dir / "figures" / (name + ".png"))) << name;
  }
  EXPECT_TRUE(contains(report.message, "apt-get install gnuplot-nox")) << report.message;
  EXPECT_TRUE(contains(report.message, "gnuplot *.gp")) << report.message;
  EXPECT_TRUE(contains(report.message, "cd " + (dir / "figures").string())) << report.message;
  fs::remove_all(dir);
}

TEST(WriteRunFigures, GnuplotFailureIsReportedAndLeavesNoImage) {
  // The caller claims columns z and z_ref that trajectory.csv does not have.
  const fs::path dir = make_run_dir("failure", {"t", "phi", "theta"}, 50);
  fs::create_directories(dir / "figures");
  std::ofstream(dir / "figures" / "depth.png") << "stale image of an earlier run";
  const FigureReport report = write_run_figures(dir, {"t", "z", "z_ref", "phi", "theta"}, "bad");
  ASSERT_TRUE(report.gnuplot_found);
  EXPECT_EQ(report.failed, std::vector<std::string>{"depth"});
  EXPECT_FALSE(fs::exists(dir / "figures" / "depth.png"));
  EXPECT_FALSE(fs::exists(dir / "figures" / "depth.svg"));
  EXPECT_TRUE(fs::exists(dir / "figures" / "attitude.png"));
  EXPECT_TRUE(contains(report.message, "depth.gp")) << report.message;
  EXPECT_TRUE(contains(report.message, "made 1 of 2")) << report.message;
  EXPECT_TRUE(contains(report.message, "no column with header \"z\"")) << report.message;
  fs::remove_all(dir);
}

TEST(WriteRunFigures, MissingTrajectoryThrowsNamingIt) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("afsmc_figures_none_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  try {
    (void)write_run_figures(dir, all_columns(), "");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), (dir / "trajectory.csv").string())) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "figures"));
  fs::remove_all(dir);
}

}  // namespace
