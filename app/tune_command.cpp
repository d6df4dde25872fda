#include "tune_command.hpp"

#include <fmt/format.h>
#include <tbb/info.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>

#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/figures.hpp"
#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"
#include "afsmc_io/tune_figures.hpp"
#include "print_error.hpp"
#include "stop_signals.hpp"

namespace afsmc::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kOk = 0, kFailure = 1, kBadInput = 2, kInterrupted = 130;

}  // namespace

int run_tune_command(const TuneCommand& command) {
  std::atomic<bool>& interrupted = stop_requested();
  const fs::path out =
      command.out.empty() ? fs::path("out") / ("tune-" + command.folder_name) : command.out;
  const StopSignalGuard stop_signals;  // before the staging folder exists, as in the campaign
  std::unique_ptr<io::OutputFolder> folder;
  try {
    folder =
        std::make_unique<io::OutputFolder>(out, io::OutputFolder::Options{"tune", command.force});
  } catch (const io::OutputFolderRefused& e) {
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  const int threads =
      command.threads > 0 ? command.threads : std::max(1, tbb::info::default_concurrency());
  const Clock::time_point start = Clock::now();
  bool shown = false;
  Clock::time_point last = start;
  const auto progress = [&](const io::TuneResult& r) {
    const Clock::time_point now = Clock::now();
    if (now - start < std::chrono::seconds(1) || now - last < std::chrono::milliseconds(100))
      return;
    last = now;
    shown = true;
    std::fprintf(stderr, "\rtune %s: %zu/%d evaluations, lowest cost %s, %.0f s   ",
                 command.name.c_str(), r.history.size(), command.options.budget,
                 io::md_number(r.history[r.best].cost).c_str(),
                 std::chrono::duration<double>(now - start).count());
    std::fflush(stderr);
  };
  io::TuneResult result;
  try {
    result = io::tune(command.options, {threads, &interrupted, nullptr}, progress);
  } catch (const io::TuneError& e) {
    return print_error(e, kBadInput);
  } catch (const io::CampaignError& e) {
    return print_error(e, kBadInput);
  } catch (const io::ScenarioError& e) {
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  if (shown) std::fputc('\n', stderr);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  bool figures_failed = false;
  try {
    const fs::path staging = io::OutputFolder::staging_for(out);
    io::write_file_atomically(staging / "tuned.toml", io::tuned_toml(command.options, result));
    io::write_file_atomically(staging / "history.csv",
                              io::tune_history_csv(command.options, result));
    const std::string md = io::tune_summary_markdown(command.name, command.options, result) +
                           fmt::format("\nWall time: {:.1f} s on {} thread{}.\n", seconds, threads,
                                       threads == 1 ? "" : "s");
    io::write_file_atomically(staging / "summary.md", md);
    if (command.figures) {
      const io::FigureReport f = io::render_figure_scripts(
          staging / "figures", io::tune_figure_scripts(command.name, command.options, result));
      print_figure_message(f.message, staging, out);
      figures_failed = !f.failed.empty();
    }
    folder->publish();
    std::fputs(md.c_str(), stdout);
    std::printf("tune %s: %zu evaluations in %.1f s on %d thread%s%s; outputs in %s\n",
                command.name.c_str(), result.history.size(), seconds, threads,
                threads == 1 ? "" : "s", result.interrupted ? " (interrupted)" : "",
                out.string().c_str());
  } catch (const io::OutputFolderRefused& e) {
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  return result.interrupted ? kInterrupted : figures_failed ? kFailure : kOk;
}

}  // namespace afsmc::app
