#include "campaign_command.hpp"

#include <fmt/format.h>
#include <tbb/info.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/campaign_figures.hpp"
#include "afsmc_io/campaign_outputs.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/campaign_summary.hpp"
#include "afsmc_io/figures.hpp"
#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/sweep_figures.hpp"
#include "afsmc_io/sweep_outputs.hpp"
#include "print_error.hpp"
#include "process_group.hpp"
#include "stop_signals.hpp"

namespace afsmc::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kOk = 0, kFailure = 1, kBadInput = 2, kInterrupted = 130;

std::atomic<bool>& g_interrupted = stop_requested();

//! The progress bar: a thread that wakes every 100 ms and, once the campaign has taken 1 s,
//! redraws "label: [####......] k/N runs, elapsed, ETA" on stderr (≤ 10 updates per second).
class ProgressBar {
 public:
  ProgressBar(std::string label, std::int64_t total, const std::atomic<std::int64_t>& done)
      : label_(std::move(label)), total_(total), done_(done), thread_([this] { loop(); }) {}
  ~ProgressBar() {
    {
      const std::lock_guard lock(mutex_);
      finished_ = true;
    }
    wake_.notify_one();
    thread_.join();
    if (shown_) {
      draw();
      std::fputc('\n', stderr);
    }
    if (g_interrupted.load() && !told_interrupt_)
      std::fputs("interrupted: the runs in flight finished, no new one started\n", stderr);
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return finished_; })) {
      if (g_interrupted.load() && !told_interrupt_) {
        std::fprintf(stderr,
                     "%sinterrupted: finishing the runs in flight, starting no new one "
                     "(Ctrl-C again to abort)\n",
                     shown_ ? "\n" : "");
        told_interrupt_ = true;
      }
      if (std::chrono::duration<double>(Clock::now() - start_).count() >= 1.0) {
        draw();
        shown_ = true;
      }
    }
  }

  void draw() const {
    const std::int64_t done = done_.load();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double fraction =
        total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    const std::string eta = done > 0
                                ? fmt::format("{:.0f} s", elapsed * (1.0 - fraction) / fraction)
                                : std::string("?");
    std::fprintf(stderr, "\r%s: [%s] %lld/%lld runs, %.0f s elapsed, ETA %s   ", label_.c_str(),
                 bar.c_str(), static_cast<long long>(done), static_cast<long long>(total_), elapsed,
                 eta.c_str());
    std::fflush(stderr);
  }

  std::string label_;
  std::int64_t total_;
  const std::atomic<std::int64_t>& done_;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool finished_ = false;
  bool shown_ = false;
  bool told_interrupt_ = false;
  std::thread thread_;  // last: starts once everything above is initialized
};

int default_threads(const ProcessGroup& group) {
  // The cores this process may use (its affinity mask, as TBB sees it), shared by the ranks
  // on this machine.
  return std::max(1, tbb::info::default_concurrency() / group.local_size());
}

}  // namespace

int run_campaign_command(const CampaignCommand& command) {
  std::optional<ProcessGroup> joined;
  try {
    joined.emplace();
  } catch (const std::exception& e) {  // no MPI plugin under a launcher, MPI_Init failed
    std::fprintf(stderr, "error: %s\n", e.what());
    return kFailure;
  }
  ProcessGroup& group = *joined;
  const bool root = group.rank() == 0;
  const auto report_error = [&](const char* what) {
    if (root) std::fprintf(stderr, "error: %s\n", what);
  };

  std::unique_ptr<io::Campaign> campaign;
  try {
    campaign = std::make_unique<io::Campaign>(command.options);
  } catch (const io::CampaignError& e) {
    report_error(e.what());
    return kBadInput;
  } catch (const io::ScenarioError& e) {
    report_error(e.what());
    return kBadInput;
  }
  // Every rank validated the same arguments: they agree on the outcome without talking.
  const fs::path out =
      command.out.empty()
          ? fs::path("out") / ("campaign-" + io::safe_folder_name(campaign->name(), "scenario"))
          : command.out;
  // SIGINT/SIGTERM are caught from before the staging folder exists: an interrupt always ends in
  // a published folder of the finished runs (perhaps none), never in a stray staging folder.
  StopSignalGuard stop_signals;
  // Rank 0 takes the output folder before any run (a busy or unwritable one stops everything
  // now); every rank writes into its staging folder, which is published at the end.
  std::unique_ptr<io::OutputFolder> folder;
  std::string folder_error;
  bool folder_refused = false;
  if (root) {
    try {
      folder = std::make_unique<io::OutputFolder>(
          out, io::OutputFolder::Options{"campaign", command.force});
    } catch (const io::OutputFolderRefused& e) {
      folder_error = e.what();
      folder_refused = true;
    } catch (const std::exception& e) {
      folder_error = e.what();
    }
  }
  const bool folder_failed = group.any(!folder_error.empty());
  const bool refused = group.any(folder_refused);
  if (folder_failed) {
    report_error(folder_error.c_str());
    return refused ? kBadInput : kFailure;
  }
  const fs::path staging = io::OutputFolder::staging_for(out);
  if (command.keep_runs) {
    io::CampaignOptions options = campaign->options();
    options.keep_runs_dir = staging / "runs";
    campaign = std::make_unique<io::Campaign>(std::move(options));
  }
  const int threads = command.threads > 0 ? command.threads : default_threads(group);
  const io::RunRange range = io::block_of(campaign->runs(), group.rank(), group.size());

  std::atomic<std::int64_t> completed{0};
  io::CampaignResults results;
  std::string error;
  const Clock::time_point start = Clock::now();
  {
    std::unique_ptr<ProgressBar> progress;
    if (root)
      progress = std::make_unique<ProgressBar>(
          group.size() > 1 ? fmt::format("{} (rank 0 of {})", campaign->name(), group.size())
                           : campaign->name(),
          range.size(), completed);
    try {
      results = io::run_campaign(*campaign, range, {threads, &g_interrupted, &completed});
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  // Every rank takes part in the collectives, whatever happened to its runs.
  const bool failed = group.any(!error.empty());
  const bool interrupted = group.any(g_interrupted.load());
  // Rank 0 gets every rank's results (a group of one keeps its own: no copy).
  if (group.size() > 1) {
    std::string bytes;
    results.encode(bytes);
    results = {};
    std::string all = group.gather(bytes);
    bytes = {};
    if (root && !failed) {
      try {
        results = io::CampaignResults::decode(all);
      } catch (const std::exception& e) {
        return print_error(e, kFailure);
      }
    }
  }
  if (failed) {
    if (!error.empty()) std::fprintf(stderr, "error (rank %d): %s\n", group.rank(), error.c_str());
    return kFailure;
  }
  if (!root) return interrupted ? kInterrupted : kOk;

  bool figures_failed = false;  // exit 1 once published (the message names them)
  try {
    const io::CampaignResults& merged = results;
    const io::CampaignExecution execution{
        threads, group.size(), std::chrono::duration<double>(Clock::now() - start).count(),
        interrupted};
    io::write_campaign_outputs(staging, *campaign, merged, execution);
    const io::FigureReport figures = command.figures
                                         ? io::write_campaign_figures(staging, *campaign, merged)
                                         : io::FigureReport{};
    folder->publish();
    print_figure_message(figures.message, staging, out);
    figures_failed = !figures.failed.empty();
    const io::CampaignSummary s = io::summarize_campaign(merged);
    std::printf(
        "campaign %s: %lld of %lld runs%s: %lld finished (%lld failed the acceptance), %lld "
        "diverged, %lld bad input; %.2f s on %d thread%s × %d process%s; outputs in %s\n",
        campaign->name().c_str(), static_cast<long long>(s.completed),
        static_cast<long long>(campaign->runs()), interrupted ? " (interrupted)" : "",
        static_cast<long long>(s.finished), static_cast<long long>(s.acceptance_failed),
        static_cast<long long>(s.diverged), static_cast<long long>(s.bad_input),
        execution.wall_time_s, threads, threads == 1 ? "" : "s", group.size(),
        group.size() == 1 ? "" : "es", out.string().c_str());
  } catch (const io::OutputFolderRefused& e) {  // someone's files appeared meanwhile
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  return interrupted ? kInterrupted : figures_failed ? kFailure : kOk;
}

int run_sweep_command(const SweepCommand& command) {
  std::vector<std::unique_ptr<io::Campaign>> campaigns;
  try {
    for (const auto& [spec, options] : command.controllers)
      campaigns.push_back(std::make_unique<io::Campaign>(options));
  } catch (const io::CampaignError& e) {
    return print_error(e, kBadInput);
  } catch (const io::ScenarioError& e) {
    return print_error(e, kBadInput);
  }
  // The heat maps' metric: one the plant's channels report (default: the first one's IAE).
  const std::vector<std::string> metrics = io::sweep_metrics(*campaigns.front());
  const std::string metric = command.metric.empty() ? metrics.front() : command.metric;
  if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end()) {
    std::string list;
    for (const std::string& m : metrics)
      list += (list.empty() ? "" : ", ") + m;
    std::fprintf(stderr, "error: --metric %s: not one of %s\n", metric.c_str(), list.c_str());
    return kBadInput;
  }
  const fs::path out =
      command.out.empty()
          ? fs::path("out") / ("sweep-" + io::safe_folder_name(command.scenario_name, "scenario"))
          : command.out;
  StopSignalGuard stop_signals;  // before the staging folder exists, as in the campaign
  std::unique_ptr<io::OutputFolder> folder;
  try {
    folder =
        std::make_unique<io::OutputFolder>(out, io::OutputFolder::Options{"sweep", command.force});
  } catch (const io::OutputFolderRefused& e) {
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  const fs::path staging = io::OutputFolder::staging_for(out);
  const int threads =
      command.threads > 0 ? command.threads : std::max(1, tbb::info::default_concurrency());
  std::vector<io::CampaignResults> results(campaigns.size());
  bool figures_failed = false;  // exit 1 once published (the messages name them)
  try {
    const Clock::time_point start = Clock::now();
    std::size_t flown = 0;  // the controllers whose campaign started
    for (std::size_t k = 0; k < campaigns.size() && !g_interrupted.load(); ++k, ++flown) {
      std::atomic<std::int64_t> completed{0};
      {
        const ProgressBar progress(command.controllers[k].first, campaigns[k]->runs(), completed);
        results[k] = io::run_campaign(*campaigns[k], {0, campaigns[k]->runs()},
                                      {threads, &g_interrupted, &completed});
      }
      const io::CampaignExecution execution{
          threads, 1, std::chrono::duration<double>(Clock::now() - start).count(),
          g_interrupted.load()};
      const fs::path dir =
          staging / io::safe_folder_name(command.controllers[k].first, "controller");
      io::write_campaign_outputs(dir, *campaigns[k], results[k], execution);
      const io::FigureReport f = command.figures
                                     ? io::write_campaign_figures(dir, *campaigns[k], results[k])
                                     : io::FigureReport{};
      print_figure_message(f.message, staging, out);
      figures_failed = figures_failed || !f.failed.empty();
    }
    // A controller is interrupted when the stop came while it flew (fewer runs than asked) or
    // before its turn (none).
    std::vector<io::SweepEntry> entries;
    for (std::size_t k = 0; k < campaigns.size(); ++k) {
      std::int64_t runs = 0;
      if (k < flown) results[k].for_each([&](const io::RunRecord&) { ++runs; });
      entries.push_back({command.controllers[k].first, campaigns[k].get(), &results[k],
                         runs < campaigns[k]->runs()});
    }
    io::write_file_atomically(staging / "grid.csv", io::sweep_grid_csv(entries));
    const std::string md = io::sweep_envelope_markdown(command.scenario_name, entries);
    io::write_file_atomically(staging / "envelope.md", md);
    const std::string paired = io::sweep_paired_markdown(command.scenario_name, entries);
    if (!paired.empty()) {
      io::write_file_atomically(staging / "paired.csv", io::sweep_paired_csv(entries));
      io::write_file_atomically(staging / "paired.md", paired);
    }
    const bool grid = campaigns.front()->grid_axes() > 0;
    if (command.figures && grid) {
      const std::string title =
          command.scenario_name + (g_interrupted.load() ? " (interrupted)" : "");
      const io::FigureReport f = io::render_figure_scripts(
          staging / "figures", io::sweep_figure_scripts(title, entries, metric));
      print_figure_message(f.message, staging, out);
      figures_failed = figures_failed || !f.failed.empty();
    }
    folder->publish();
    std::fputs(md.c_str(), stdout);
    if (!grid && !paired.empty()) std::fputs(("\n" + paired).c_str(), stdout);
    std::printf(
        "sweep %s: %zu controller%s × %lld runs in %.2f s on %d thread%s%s; outputs in %s\n",
        command.scenario_name.c_str(), campaigns.size(), campaigns.size() == 1 ? "" : "s",
        static_cast<long long>(campaigns.front()->runs()),
        std::chrono::duration<double>(Clock::now() - start).count(), threads,
        threads == 1 ? "" : "s", g_interrupted.load() ? " (interrupted)" : "",
        out.string().c_str());
  } catch (const io::OutputFolderRefused& e) {  // someone's files appeared meanwhile
    return print_error(e, kBadInput);
  } catch (const std::exception& e) {
    return print_error(e, kFailure);
  }
  return g_interrupted.load() ? kInterrupted : figures_failed ? kFailure : kOk;
}

}  // namespace afsmc::app
