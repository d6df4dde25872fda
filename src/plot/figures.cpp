#include "afsmc_io/figures.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill, sigaction
#include <sys/wait.h>
#include <time.h>  // NOLINT(modernize-deprecated-headers): POSIX clock_gettime
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "figure_kit.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {
namespace {

// The unit of an actuator's power spectral density as drawn: °²/Hz for an angle, N²/Hz for a
// force, 1/Hz for a dimensionless one (unit "nd").
std::string density_unit(const sim::ChannelSpec& ch) {
  const std::string u = actuator_unit(ch);
  if (u.empty() || u == "nd") return "1/Hz";
  return printed_unit(squared_unit(u)) + "/Hz";
}

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// The figures of a plant's channels (a plant without a figure hook of its own).

//! The actuators of the figures: one per channel.
std::vector<Fin> fins_of(const FigureOptions& o) {
  std::vector<Fin> fins;
  for (const FigureOptions::Channel& c : o.channels) {
    const sim::ColumnInfo a = column_words(o, c.spec.actuator);
    const bool degrees = c.spec.actuator_unit == "rad";
    fins.push_back({c.spec.actuator, c.spec.actuator + "_cmd", a.symbol, a.symbol + "_c", a.words,
                    c.spec.actuator, fmt::format("{}, actual and commanded", a.words),
                    "afsmc_limit_" + c.spec.actuator, degrees ? "°" : c.spec.actuator_unit,
                    degrees});
  }
  return fins;
}

//! A series of column `name` in the unit the figures show it: degrees for an angle.
Series shown(const sim::ColumnInfo& i) {
  const bool degrees = i.unit == "rad" || i.unit == "rad/s";
  const std::string unit = i.unit == "rad" ? "°" : i.unit == "rad/s" ? "°/s" : i.unit;
  return {i.name, degrees ? deg_of(i.name) : fmt::format("({})", col(i.name)),
          fmt::format("{} {} [{}]", i.words, i.symbol, unit)};
}

//! The series of the channels' figures: each actuator (actual, and the command where it
//! differs); per channel its output and reference, the other angles of the state with the value
//! the surface asks of them (COLUMN_d), the law's columns.
SeriesPlan plan_series(const std::vector<std::string>& columns, const FigureOptions& options) {
  const auto has = [&](const std::string& name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  SeriesPlan plan;
  if (!has("t")) return plan;
  plan.add_group(actuator_series(columns, fins_of(options)));
  for (const FigureOptions::Channel& c : options.channels) {
    std::vector<Series> group;
    sim::ColumnInfo out = column_words(options, c.spec.output);
    if (has(out.name)) group.push_back(shown(out));
    out.name = c.spec.reference;
    if (has(out.name)) group.push_back(shown(out));
    for (const sim::ColumnInfo& i : options.columns) {
      if (i.unit != "rad" || i.name == c.spec.output || i.name == c.spec.actuator) continue;
      if (has(i.name)) group.push_back(shown(i));
      sim::ColumnInfo asked = i;
      asked.name += "_d";
      if (has(asked.name)) group.push_back(shown(asked));
    }
    plan.add_group(std::move(group));
    std::vector<Series> law;
    for (const std::string* name : {&c.law.sliding, &c.law.lyapunov, &c.law.switching_gain})
      if (!name->empty() && has(*name))
        law.push_back({*name, fmt::format("({})", col(*name)), *name});
    plan.add_group(std::move(law));
    std::vector<Series> group_b;
    for (const std::string& name : c.law.singletons) {
      if (!has(name)) continue;
      group_b.push_back({name, fmt::format("({})", col(name)), name});
      if (group_b.size() == SeriesPlan::kPerBlock) plan.add_group(std::exchange(group_b, {}));
    }
    plan.add_group(std::move(group_b));
  }
  return plan;
}

//! The gnuplot variables of the channels' actuator limits, for common.gp.
std::string channel_limits(const FigureOptions& options) {
  std::string s;
  for (const FigureOptions::Channel& c : options.channels) {
    const bool degrees = c.spec.actuator_unit == "rad";
    s += fmt::format("afsmc_limit_{} = {}  # its amplitude limit [{}]; NaN: none drawn\n",
                     c.spec.actuator, limit_value(c.spec.actuator_limit, degrees),
                     degrees ? "°" : c.spec.actuator_unit);
  }
  return s;
}

//! The figures of the channels, per channel: its
//! output and reference, each angle of its state with the value the surface asks of it, its
//! actuator (as the fins: whole run, zoomed window, limits), s, Vₛ = ½s² with its band, κ̂, B̂;
//! then the actuator spectra.
std::vector<std::optional<FigureScript>> channel_figures(const SeriesPlan& plan,
                                                         const FigureOptions& o) {
  std::vector<std::optional<FigureScript>> figures;
  const std::vector<Fin> fins = fins_of(o);
  for (std::size_t c = 0; c < o.channels.size(); ++c) {
    const FigureOptions::Channel& ch = o.channels[c];
    const Series out = shown(column_words(o, ch.spec.output));
    const sim::ColumnInfo words = column_words(o, ch.spec.output);
    figures.push_back(time_figure(
        plan, ch.spec.name, fmt::format("{} and its reference", words.words),
        heading_text(
            o, fmt::format("{} {}{}", words.words, words.symbol, reference_suffix(ch.reference))),
        out.what, "",
        {{ch.spec.output, kMeasured, fmt::format("{} {}", words.words, words.symbol)},
         {ch.spec.reference, kReference, "reference"}}));
    for (const sim::ColumnInfo& i : o.columns) {
      if (i.unit != "rad" || i.name == ch.spec.output) continue;
      figures.push_back(time_figure(
          plan, i.name, fmt::format("{}, and the value the surface's φ₁ asks of it", i.words),
          heading_text(o, fmt::format("{} {}", i.words, i.symbol)), shown(i).what,
          "set xzeroaxis lt -1 lw 0.5\n",
          {{i.name, kMeasured, fmt::format("{} {}", i.words, i.symbol)},
           {i.name + "_d", kReference, fmt::format("asked by φ₁ (Eq. (21)), {}_d", i.symbol)}}));
    }
    if (c < fins.size()) figures.push_back(fin_figure(plan, fins[c], o));
    figures.push_back(time_figure(plan, "sliding", "the sliding variable s of Eq. (31)",
                                  heading_text(o, "sliding variable s, Eq. (31)"),
                                  fmt::format("sliding variable s [{}]", ch.s_unit),
                                  "set xzeroaxis lt -1 lw 0.5\n", {{ch.law.sliding, kLine, "s"}}));
    std::vector<std::string> bands;
    if (std::isfinite(ch.band) && ch.band > 0.0)
      bands.push_back(band_curve(ch.band, ch.band_source, "#333333", ""));
    figures.push_back(time_figure(plan, "lyapunov",
                                  "Vₛ = ½s², the measurable part of the Lyapunov function Eq. (57)",
                                  heading_text(o, "Lyapunov Vₛ = ½s²"),
                                  fmt::format("Vₛ = ½s² [({})²] (log scale)", ch.s_unit),
                                  io::kLyapunovAxis, {{ch.law.lyapunov, kLine, "Vₛ"}}, bands));
    const std::string u_unit = c < fins.size() ? fins[c].unit : "";
    figures.push_back(time_figure(plan, "adaptive_gains", "the adapted switching gain κ̂, Eq. (56)",
                                  heading_text(o, "adapted switching gain κ̂"),
                                  fmt::format("switching gain κ̂ [{}]", u_unit), "",
                                  {{ch.law.switching_gain, kLine, "κ̂"}}));
    std::vector<TimeCurve> curves;
    for (std::size_t k = 0; k < ch.law.singletons.size(); ++k)
      curves.push_back({ch.law.singletons[k], kLine, fmt::format("b̂_{{{}}}", k + 1)});
    figures.push_back(time_figure(plan, "singletons", "the adapted fuzzy singletons B̂, Eq. (54)",
                                  heading_text(o, "fuzzy singletons B̂"),
                                  fmt::format("singletons b̂_k [{}]", u_unit),
                                  "set xzeroaxis lt -1 lw 0.5\n", curves));
  }
  figures.push_back(spectrum_figure(o, fins, "actuator_spectrum"));
  return figures;
}

}  // namespace

std::string describe_reference(const ReferenceConfig& r, const ReferenceUnits& units) {
  const bool degrees = units.value == "deg";
  std::string unit(units.value);  // as printed: the key's "rad_s" is rad/s
  std::replace(unit.begin(), unit.end(), '_', '/');
  const auto v = [&](double x) {
    return degrees ? fmt::format("{}°", x) : fmt::format("{} {}", x, unit);
  };
  const auto bare = [](double x) { return fmt::format("{}", x); };
  const std::string rate_unit = degrees ? "°/s" : fmt::format("{}/s", unit);
  switch (r.kind) {
    case ReferenceKind::constant:
      return v(r.value);
    case ReferenceKind::step:
      return fmt::format("step {} → {} at t = {} s", bare(r.initial), v(r.final), r.time_s);
    case ReferenceKind::shaped_step:
      return fmt::format("shaped step {} → {} at t = {} s", bare(r.initial), v(r.final), r.time_s);
    case ReferenceKind::ramp: {
      std::string s = fmt::format("ramp from {} at {} {} from t = {} s", v(r.initial), r.rate,
                                  rate_unit, r.start_s);
      if (std::isfinite(r.ramp_final)) s += fmt::format(", to {}", v(r.ramp_final));
      return s;
    }
    case ReferenceKind::schedule:
    case ReferenceKind::profile: {
      std::vector<double> values;
      if (r.kind == ReferenceKind::schedule) values.push_back(r.initial);
      for (const auto& p : r.points)
        values.push_back(p.second);
      std::string s = r.kind == ReferenceKind::schedule ? "schedule " : "profile ";
      constexpr std::size_t kShown = 6;
      for (std::size_t i = 0; i < values.size() && i < kShown; ++i)
        s += (i ? " → " : "") + bare(values[i]);
      if (values.size() > kShown) s += " → …";
      return s + (degrees ? "°" : " " + std::string(units.value));
    }
  }
  return {};
}

ChannelReferences scenario_references(const Scenario& scenario) {
  return Plants::visit(scenario.config.index(), [&](auto plant) {
    using P = decltype(plant);
    return P::references(std::get<typename P::Config>(scenario.config));
  });
}

FigureOptions figure_options(const Scenario& scenario) {
  FigureOptions o;
  o.title = scenario.name;
  o.plant = scenario.plant;
  for (const auto& [reference, units] : scenario_references(scenario))
    o.references.push_back(describe_reference(reference, units));
  return o;
}

FigureOptions figure_options(const Scenario& scenario, const sim::Run& run) {
  FigureOptions o = figure_options(scenario);
  o.columns.assign(run.column_info().begin(), run.column_info().end());
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    FigureOptions::Channel ch;
    ch.spec = run.channel(c);
    if (c < o.references.size()) ch.reference = o.references[c];
    ch.law = run.law(c);
    if (run.sliding(c)) {
      ch.band = run.sliding_spec(c).band;
      ch.band_source = run.sliding_spec(c).band_source;
      ch.s_unit = run.sliding_spec(c).unit;
    }
    o.channels.push_back(std::move(ch));
    const sim::ActuatorWindowResult w = run.actuator_window(c);
    if (w.size() >= 2)
      o.zooms.push_back({run.channel(c).actuator, w.size() - 1,
                         scenario.simulation.control_period_s, w.follows_command(),
                         w.variation() > 0.0});
  }
  const std::vector<sim::SpectrumResult> spectra = writable_spectra(run);
  if (spectra.empty()) return o;
  const sim::SpectrumResult& first = spectra.front();
  o.spectrum_note =
      fmt::format("Welch: {} Hann segments of {:g} s, Δf = {:.2g} Hz", first.segments,
                  static_cast<double>(first.segment) * first.sample_period, first.resolution());
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    const sim::ChannelSpec& ch = run.channel(c);
    o.spectrum.push_back({spectrum_column(ch), ch.actuator,
                          fmt::format("{} ({})", ch.actuator, ch.name), density_unit(ch)});
  }
  return o;
}

std::vector<FigureScript> figure_scripts(const std::vector<std::string>& columns,
                                         const FigureOptions& options) {
  return Plants::visit(static_cast<std::size_t>(options.plant), [&](auto plant) {
    using P = decltype(plant);
    if constexpr (requires { P::run_figures(columns, options); }) {
      return P::run_figures(columns, options);
    } else {
      const SeriesPlan plan = plan_series(columns, options);
      std::vector<FigureScript> scripts;
      if (plan.blocks().empty()) return scripts;
      scripts.push_back({"common",
                         common_script(plan, options, fins_of(options), channel_limits(options)),
                         false});
      for (auto& f : channel_figures(plan, options))
        if (f) scripts.push_back(std::move(*f));
      if (scripts.size() == 1) scripts.clear();
      return scripts;
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Rendering: one gnuplot process per folder, several at once, each with a timeout.

namespace {

//! The executable `program` in the first non-empty PATH entry that has it.
std::optional<fs::path> find_on_path(std::string_view program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const fs::path candidate = fs::path(dir) / program;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
        return candidate;
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

bool non_empty_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0 && !ec;
}

//! `s` quoted for a POSIX shell when it needs it.
std::string shell_quote(const std::string& s) {
  const bool safe = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
           c == '.' || c == '_' || c == '-' || c == '+' || c == ',' || c == ':';
  });
  if (safe) return s;
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

//! The last lines of gnuplot's output, trimmed for a message.
std::string tail(std::string s, std::size_t max_chars = 600) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && (s[start] == '\n' || s[start] == ' '))
    ++start;
  s.erase(0, start);
  if (s.size() > max_chars) s = "…" + s.substr(s.size() - max_chars);
  return s;
}

constexpr std::string_view kMade = "afsmc: made ";
constexpr std::string_view kFailed = "afsmc: failed ";

//! figures.gp: every figure of the folder in one session, each reporting how it went.
std::string driver_script(const std::vector<FigureScript>& scripts) {
  std::string s =
      "# afsmc: draws every figure of this folder in one gnuplot session (the data are read\n"
      "# once): gnuplot figures.gp  (stops at the first error; gnuplot < figures.gp goes on\n"
      "# past one, as afsmc runs it). Each figure is also its own script: gnuplot NAME.gp\n";
  for (const FigureScript& f : scripts) {
    if (!f.figure) continue;
    s += fmt::format(
        "reset errors\nload '{0}.gp'\n"
        "if (GPVAL_ERRNO == 0) {{ print '{1}{0}' }} else {{ print '{2}{0}: ', GPVAL_ERRMSG }}\n",
        f.name, kMade, kFailed);
  }
  return s;
}

double timeout_from_environment() {
  if (const char* v = std::getenv("AFSMC_GNUPLOT_TIMEOUT_S")) {
    char* end = nullptr;
    const double t = std::strtod(v, &end);
    if (end != v && *end == '\0' && std::isfinite(t) && t > 0) return t;
  }
  return 60.0;
}

}  // namespace

struct FigureRenderer::Job {
  FigureSet set;
  std::vector<std::string> figures;  // names, in order
  FigureReport report;
  pid_t pid = -1;
  int output_fd = -1;  // an unlinked temporary file: gnuplot's stdout and stderr
  Clock::time_point started;
  bool done = false;

  [[nodiscard]] fs::path shown() const { return set.shown.empty() ? set.dir : set.shown; }
};

FigureRenderer::FigureRenderer(RenderOptions options)
    : timeout_s_(options.timeout_s && *options.timeout_s > 0 ? *options.timeout_s
                                                             : timeout_from_environment()),
      processes_(options.processes > 0 ? options.processes
                                       : std::max(1U, std::thread::hardware_concurrency())),
      gnuplot_(find_on_path("gnuplot")) {}

FigureRenderer::~FigureRenderer() {
  for (Job* job : jobs_) {
    if (job->pid > 0) {
      ::kill(-job->pid, SIGKILL);
      int status = 0;
      while (::waitpid(job->pid, &status, 0) < 0 && errno == EINTR) {
      }
      std::error_code ec;
      for (const auto& name : job->figures) {
        if (std::find(job->report.made.begin(), job->report.made.end(), name) !=
            job->report.made.end())
          continue;
        fs::remove(job->set.dir / (name + ".png"), ec);
        fs::remove(job->set.dir / (name + ".svg"), ec);
      }
    }
    if (job->output_fd >= 0) ::close(job->output_fd);
    delete job;
  }
}

std::size_t FigureRenderer::add(FigureSet set) {
  std::error_code ec;
  fs::create_directories(set.dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create {}: {}", set.dir.string(), ec.message()));
  auto job = std::make_unique<Job>();
  for (const FigureScript& s : set.scripts) {
    const fs::path path = set.dir / (s.name + ".gp");
    write_file_atomically(path, s.text);
    job->report.scripts.push_back(path);
    if (s.figure) job->figures.push_back(s.name);
  }
  if (!job->figures.empty()) {
    const fs::path driver = set.dir / "figures.gp";
    write_file_atomically(driver, driver_script(set.scripts));
    job->report.scripts.push_back(driver);
  }
  // A stale image must not pass for this run's.
  for (const auto& name : job->figures) {
    fs::remove(set.dir / (name + ".png"), ec);
    fs::remove(set.dir / (name + ".svg"), ec);
  }
  job->set = std::move(set);
  job->report.gnuplot_found = gnuplot_.has_value();
  if (!gnuplot_ || job->figures.empty()) {
    const std::string dir = job->shown().string();
    job->report.message =
        job->figures.empty()
            ? std::string("no figure applies")
            : fmt::format(
                  "gnuplot was not found on PATH: wrote {} figure scripts to {} but no images. To "
                  "make the figures: apt-get install gnuplot-nox, then cd {} && gnuplot "
                  "figures.gp (or gnuplot NAME.gp for one)",
                  job->figures.size(), dir, shell_quote(dir));
    job->done = true;
  }
  jobs_.push_back(job.release());
  start_ready();
  return jobs_.size() - 1;
}

void FigureRenderer::start_ready() {
  (void)reap(false);
  unsigned running = 0;
  for (const Job* j : jobs_)
    if (j->pid > 0) ++running;
  for (Job* job : jobs_) {
    if (running >= processes_) return;
    if (job->done || job->pid > 0) continue;
    // Everything the child touches is prepared before fork: it calls only async-signal-safe
    // functions.
    const std::string dir = job->set.dir.string();
    const std::string exe = gnuplot_->string();
    char* const argv[] = {const_cast<char*>(exe.c_str()), nullptr};
    const int input = ::open((job->set.dir / "figures.gp").c_str(), O_RDONLY | O_CLOEXEC);
    std::FILE* tmp = std::tmpfile();
    const auto fail = [&](const std::string& why) {
      if (input >= 0) ::close(input);
      if (tmp) std::fclose(tmp);
      job->report.failed = job->figures;
      job->report.message =
          fmt::format("gnuplot could not be started for {}: {}", job->shown().string(), why);
      job->done = true;
    };
    if (input < 0 || tmp == nullptr) {
      fail(std::strerror(errno));
      continue;
    }
    const int output = ::dup(::fileno(tmp));
    std::fclose(tmp);  // the duplicate keeps the unlinked file
    if (output < 0) {
      fail(std::strerror(errno));
      continue;
    }
    ::fcntl(output, F_SETFD, FD_CLOEXEC);
    job->started = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) {
      const int err = errno;
      ::close(output);
      fail(fmt::format("fork: {}", std::strerror(err)));
      ::close(input);
      continue;
    }
    if (pid == 0) {
      ::setpgid(0, 0);  // its own group: a timeout kills gnuplot and anything it started
      ::dup2(input, STDIN_FILENO);
      ::dup2(output, STDOUT_FILENO);
      ::dup2(output, STDERR_FILENO);
      if (::chdir(dir.c_str()) != 0) {
        constexpr char kMsg[] = "cannot enter the figures directory\n";
        [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
        ::_exit(126);
      }
      ::execv(exe.c_str(), argv);
      constexpr char kMsg[] = "cannot execute gnuplot\n";
      [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here, so that a kill cannot race the child's own call
    ::close(input);
    job->pid = pid;
    job->output_fd = output;
    ++running;
  }
}

bool FigureRenderer::reap(bool block) {
  bool any = false;
  while (true) {
    bool running = false;
    const auto now = Clock::now();
    for (Job* job : jobs_) {
      if (job->pid <= 0) continue;
      int status = 0;
      const pid_t r = ::waitpid(job->pid, &status, WNOHANG);
      if (r == job->pid) {
        finish(*job, status, false);
        any = true;
        continue;
      }
      if (r < 0 && errno != EINTR) {
        finish(*job, 0, false);
        job->report.message += fmt::format(" (waitpid: {})", std::strerror(errno));
        any = true;
        continue;
      }
      if (std::chrono::duration<double>(now - job->started).count() > timeout_s_) {
        ::kill(-job->pid, SIGKILL);
        while (::waitpid(job->pid, &status, 0) < 0 && errno == EINTR) {
        }
        finish(*job, status, true);
        any = true;
        continue;
      }
      running = true;
    }
    if (!block || !running || any) return any;
    const timespec pause{0, 2'000'000};  // 2 ms
    ::nanosleep(&pause, nullptr);
  }
}

void FigureRenderer::finish(Job& job, int status, bool timed_out) {
  FigureReport& report = job.report;
  report.seconds = std::chrono::duration<double>(Clock::now() - job.started).count();
  report.timed_out = timed_out;
  job.pid = -1;
  job.done = true;
  std::string output;
  if (job.output_fd >= 0) {
    ::lseek(job.output_fd, 0, SEEK_SET);
    char buffer[8192];
    while (true) {
      const ssize_t n = ::read(job.output_fd, buffer, sizeof buffer);
      if (n > 0)
        output.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        break;
    }
    ::close(job.output_fd);
    job.output_fd = -1;
  }
  // What gnuplot said of each figure: its "afsmc: made/failed NAME" line, and the output
  // before it (its errors).
  std::map<std::string, std::pair<bool, std::string>> said;
  std::size_t segment = 0;
  for (std::size_t pos = 0; pos < output.size();) {
    std::size_t end = output.find('\n', pos);
    if (end == std::string::npos) end = output.size();
    const std::string_view line(output.data() + pos, end - pos);
    for (const auto& [marker, ok] : {std::pair{kMade, true}, std::pair{kFailed, false}}) {
      if (!line.starts_with(marker)) continue;
      std::string rest(line.substr(marker.size()));
      const std::string name = ok ? rest : rest.substr(0, rest.find(':'));
      said[name] = {ok, output.substr(segment, pos - segment)};
      segment = end + 1;
    }
    pos = end + 1;
  }
  const std::string trailing = segment < output.size() ? output.substr(segment) : std::string();
  const bool exited = WIFEXITED(status) && !timed_out;
  std::string failures;
  std::error_code ec;
  for (const auto& name : job.figures) {
    const fs::path png = job.set.dir / (name + ".png");
    const fs::path svg = job.set.dir / (name + ".svg");
    const auto it = said.find(name);
    std::string why;
    if (it != said.end() && it->second.first) {
      if (non_empty_file(png) && non_empty_file(svg)) {
        report.images.push_back(png);
        report.images.push_back(svg);
        report.made.push_back(name);
        continue;
      }
      why = "gnuplot drew it but did not write both images";
    } else if (it != said.end()) {
      why = tail(it->second.second);
      if (why.empty()) why = "gnuplot failed";
    } else if (timed_out) {
      why = fmt::format("gnuplot was killed after the timeout of {} s", timeout_s_);
    } else if (!exited && WIFSIGNALED(status)) {
      why = fmt::format("gnuplot was killed by signal {}: {}", WTERMSIG(status), tail(trailing));
    } else {
      why = fmt::format("gnuplot stopped before drawing it (exit status {}): {}",
                        WIFEXITED(status) ? WEXITSTATUS(status) : -1, tail(trailing));
    }
    fs::remove(png, ec);
    fs::remove(svg, ec);
    report.failed.push_back(name);
    failures += fmt::format("\n  {}.gp: {}", name, why);
  }
  report.message = fmt::format("made {} of {} figures (PNG and SVG) in {}", report.made.size(),
                               job.figures.size(), job.shown().string());
  if (!report.made.empty()) report.message += fmt::format(": {}", fmt::join(report.made, ", "));
  if (timed_out)
    report.message += fmt::format(
        "; gnuplot timed out after {} s and was killed (AFSMC_GNUPLOT_TIMEOUT_S)", timeout_s_);
  if (!failures.empty())
    report.message +=
        fmt::format("; gnuplot failed for {}:{}", fmt::join(report.failed, ", "), failures);
}

std::vector<FigureReport> FigureRenderer::wait() {
  while (true) {
    start_ready();
    const bool pending =
        std::any_of(jobs_.begin(), jobs_.end(), [](const Job* j) { return !j->done; });
    if (!pending) break;
    (void)reap(true);
  }
  std::vector<FigureReport> reports;
  for (Job* job : jobs_) {
    reports.push_back(std::move(job->report));
    delete job;
  }
  jobs_.clear();
  return reports;
}

std::string figure_summary(const std::vector<FigureReport>& reports, double seconds) {
  std::size_t made = 0, total = 0;
  bool found = true;
  for (const FigureReport& r : reports) {
    made += r.made.size();
    total += r.made.size() + r.failed.size();
    found = found && r.gnuplot_found;
  }
  std::string s;
  if (!found && made == 0) {
    for (const FigureReport& r : reports)
      if (!r.message.empty())
        return r.message + (reports.size() > 1 ? " (and the same for the other folders)" : "");
  }
  s = fmt::format("{} of {} figures (PNG and SVG) in {} folder{}, {:.1f} s", made, total,
                  reports.size(), reports.size() == 1 ? "" : "s", seconds);
  for (const FigureReport& r : reports)
    if (!r.failed.empty() || !r.gnuplot_found) s += "\n" + r.message;
  return s;
}

FigureSet run_figure_set(const fs::path& run_dir, const std::vector<std::string>& columns,
                         const FigureOptions& options) {
  const fs::path data = run_dir / "trajectory.csv";
  std::error_code ec;
  if (!fs::is_regular_file(data, ec))
    throw std::runtime_error(fmt::format("cannot make figures: {} does not exist", data.string()));
  return {run_dir / "figures", figure_scripts(columns, options), {}};
}

FigureReport write_run_figures(const fs::path& run_dir, const std::vector<std::string>& columns,
                               const FigureOptions& options, RenderOptions render) {
  FigureSet set = run_figure_set(run_dir, columns, options);
  if (set.scripts.empty()) {
    FigureReport report;
    report.gnuplot_found = find_on_path("gnuplot").has_value();
    report.message = "no figure applies to the trajectory's columns";
    return report;
  }
  FigureRenderer renderer(render);
  renderer.add(std::move(set));
  return std::move(renderer.wait().front());
}

FigureReport render_figure_scripts(const fs::path& dir, const std::vector<FigureScript>& scripts,
                                   RenderOptions render) {
  FigureRenderer renderer(render);
  renderer.add({dir, scripts, {}});
  return std::move(renderer.wait().front());
}

}  // namespace afsmc::io
