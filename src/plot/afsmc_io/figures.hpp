#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc::io {

//! One file of a figure folder: a figure's gnuplot script NAME.gp, which writes NAME.png
//! (pngcairo) and NAME.svg, or (figure = false) a file the figures load, e.g. common.gp (their
//! look and data). Scripts are run from their folder.
struct FigureScript {
  std::string name;    //!< file stem, e.g. "depth" (script NAME.gp, images NAME.png/.svg)
  std::string text;    //!< the script
  bool figure = true;  //!< false: loaded by the figures, makes no image
};

//! What the run figures say beyond the trajectory's columns: all of it from the scenario flown
//! and its assembled run (figure_options), so that a figure never cites a value the run did not
//! use.
struct FigureOptions {
  std::string title;  //!< heads every figure, e.g. the scenario's name
  //! The plant flown: its figure hook draws the figures when it has one (plant_list.hpp), else
  //! those of its channels.
  PlantId plant{};
  //! Each channel's reference in words, in the run's order, e.g. "10 m", "step 10 → 25 m at
  //! t = 20 s", "30°"; an empty or missing one is unsaid.
  std::vector<std::string> references;
  //! The zoomed panel of an actuator figure, drawn from ../actuator_window.csv (its actuator
  //! over the run's last control periods, at the control rate: sim::Run::actuator_window); an
  //! actuator without one gets the whole-run panel only.
  struct Zoom {
    std::string actuator;       //!< e.g. "delta_s"
    std::size_t periods = 0;    //!< the window's length [control periods]
    double control_period = 0;  //!< Ts [s]
    bool follows = false;       //!< the actuator is its command held (ideal, without delay)
    bool moves = false;         //!< it moves in the window
  };
  std::vector<Zoom> zooms;
  //! The zoom of `actuator`, none when it has none.
  [[nodiscard]] const Zoom* zoom(std::string_view actuator) const noexcept {
    for (const Zoom& z : zooms)
      if (z.actuator == actuator) return &z;
    return nullptr;
  }
  //! The curves of the actuator spectrum figure, read from ../spectrum.csv: its column, the
  //! actuator's column and the title of the curve; none: no spectrum figure. With what the
  //! segments were, in words.
  struct SpectrumCurve {
    std::string column;    //!< e.g. "psd_delta_s_deg2_per_hz"
    std::string actuator;  //!< e.g. "delta_s"
    std::string title;     //!< e.g. "delta_s (depth)", unless the plant's figures name it
    std::string unit;      //!< of the density, as drawn: "°²/Hz", "N²/Hz", "1/Hz"
  };
  std::vector<SpectrumCurve> spectrum;
  std::string spectrum_note;  //!< e.g. "Welch, 18 Hann segments of 20.48 s, Δf = 0.049 Hz"
  //! The run's channels (sim::Run::channel): what each flies, its actuator and its limit, its
  //! reference in words, its law's columns and its sliding band.
  struct Channel {
    sim::ChannelSpec spec;
    std::string reference;  //!< in words, e.g. "0.3 m"
    sim::LawSummary law;    //!< its law and the law's columns by role (sim::Run::law)
    double band = std::numeric_limits<double>::quiet_NaN();  //!< Φ of its sliding diagnostics
    std::string band_source;  //!< what Φ is: "boundary_layer", "dead_zone", "default"
    std::string s_unit;       //!< unit of s, e.g. "rad/s"
  };
  std::vector<Channel> channels;
  //! The words of the plant's columns (sim::Run::column_info); the plant's figure hook names
  //! its own when it has one.
  std::vector<sim::ColumnInfo> columns;
};

//! The references of a scenario's channels, in the order of its run's channels, with the units
//! their keys are in (its plant's references(), e.g. depth in m, heading in degrees).
[[nodiscard]] ChannelReferences scenario_references(const Scenario& scenario);

//! The options of a run of `scenario`: its name and its channels' references, in words.
[[nodiscard]] FigureOptions figure_options(const Scenario& scenario);
//! The same with the actuators' limits, the sliding bands and the actuator spectra of the
//! assembled `run` of it.
[[nodiscard]] FigureOptions figure_options(const Scenario& scenario, const sim::Run& run);

//! A reference as a title states it, in the channel's units: "10 m", "step 0 → 30° at t = 20 s",
//! "schedule 0 → 10 → 25 → 15 m", "ramp from 0 m at 0.5 m/s from t = 10 s, to 20 m", …
[[nodiscard]] std::string describe_reference(const ReferenceConfig& reference,
                                             const ReferenceUnits& units);

//! The figure folder of a run, meant for `RUN_DIR/figures/`: common.gp (the look, and the series
//! the figures plot, read once per gnuplot session from `../trajectory.csv` by column name into
//! datablocks, angles in degrees) and one script per figure the columns allow. Drawn by the
//! plant's figure hook when it has one (plants/NAME/figures.cpp, e.g. the paper's figures);
//! else per channel: its output and reference, each angle of the state with the value the
//! surface asks of it, its actuator (the whole run above its zoom at the control rate, options.
//! zooms; the ±limit lines; the command drawn only where it differs from the actual),
//! the sliding variable s, Vₛ = ½s² with its band, κ̂ and B̂; then the actuator spectra (from
//! ../spectrum.csv, when options.spectrum names curves). A curve whose columns are missing is
//! left out; a figure with no curve left (or without the time column "t") is skipped; no figure
//! at all: empty.
[[nodiscard]] std::vector<FigureScript> figure_scripts(const std::vector<std::string>& columns,
                                                       const FigureOptions& options);

//! What one gnuplot process made of a figure folder.
struct FigureReport {
  std::vector<std::filesystem::path> scripts;  //!< files written, DIR/NAME.gp and DIR/figures.gp
  std::vector<std::filesystem::path> images;   //!< images made, NAME.png and NAME.svg
  std::vector<std::string> made;               //!< figures made, in order
  std::vector<std::string> failed;             //!< figures gnuplot could not make
  bool gnuplot_found = false;                  //!< whether gnuplot was found on PATH
  bool timed_out = false;                      //!< gnuplot was killed after the timeout
  double seconds = 0;                          //!< wall time of its gnuplot process [s]
  std::string message;  //!< one-paragraph summary for the user (failures with gnuplot's output,
                        //!< or how to get the figures when gnuplot is missing)
};

//! A figure folder to render: its files, in the order the figures are drawn.
struct FigureSet {
  std::filesystem::path dir;          //!< where the files go and gnuplot runs (created if needed)
  std::vector<FigureScript> scripts;  //!< written as DIR/NAME.gp
  std::filesystem::path shown = {};   //!< how messages name DIR (e.g. where it will be); empty: DIR
};

//! How figures are rendered.
struct RenderOptions {
  //! A gnuplot process still running after this long is killed and its figures not yet made
  //! fail. Unset: $AFSMC_GNUPLOT_TIMEOUT_S if it is a positive number, else 60 s.
  std::optional<double> timeout_s;
  //! At most this many gnuplot processes at once; 0: the cores available.
  unsigned processes = 0;
};

//! Renders figure folders, each by ONE gnuplot process (fed DIR/figures.gp on its standard
//! input, so that an error in one figure does not stop the next; the data are read once), up to
//! RenderOptions::processes at a time, while the caller goes on (e.g. flies the next run).
//! gnuplot is found on PATH (empty entries are not searched) and run without a shell, in its own
//! process group, stdin from figures.gp, output captured. A figure counts as made when gnuplot
//! reports it drew it without error and both images exist and are non-empty; the images of a
//! failed figure are removed (and those of the folder's figures before gnuplot starts), so that
//! none is left that looks complete. Not thread-safe: one thread adds and waits.
class FigureRenderer {
 public:
  explicit FigureRenderer(RenderOptions options = {});
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;
  //! Kills (SIGKILL, the whole process group) and reaps the processes still running, and
  //! removes their unfinished images.
  ~FigureRenderer();

  //! Writes the set's files now (each atomically, plus DIR/figures.gp that draws every figure in
  //! order; throws std::runtime_error when one cannot be written) and starts its gnuplot as soon
  //! as a process slot is free. Returns its index in wait()'s reports.
  std::size_t add(FigureSet set);
  //! Waits for every set added; their reports, in the order added. The renderer is empty after.
  std::vector<FigureReport> wait();
  //! The timeout in force [s].
  [[nodiscard]] double timeout_s() const noexcept { return timeout_s_; }

 private:
  struct Job;
  void start_ready();
  bool reap(bool block);
  void finish(Job& job, int status, bool timed_out);

  double timeout_s_;
  unsigned processes_;
  std::optional<std::filesystem::path> gnuplot_;
  std::vector<Job*> jobs_;
};

//! One line for the user about a batch of reports: "56 of 56 figures of 4 folders in 2.1 s",
//! then every failure's message on its own line.
[[nodiscard]] std::string figure_summary(const std::vector<FigureReport>& reports, double seconds);

//! Writes figure_scripts(columns, options) into `run_dir/figures/` and renders them (one gnuplot
//! process, see FigureRenderer); `columns` is the header of `run_dir/trajectory.csv`. Throws
//! std::runtime_error when `run_dir/trajectory.csv` does not exist, or a file cannot be written;
//! gnuplot's failures are reported, not thrown.
FigureReport write_run_figures(const std::filesystem::path& run_dir,
                               const std::vector<std::string>& columns,
                               const FigureOptions& options, RenderOptions render = {});

//! The FigureSet of a run's figures (write_run_figures without the rendering), for a renderer
//! that draws several runs at once. Throws as write_run_figures does.
[[nodiscard]] FigureSet run_figure_set(const std::filesystem::path& run_dir,
                                       const std::vector<std::string>& columns,
                                       const FigureOptions& options);

//! Writes `scripts` into `dir` and renders them with one gnuplot process, as write_run_figures
//! does; for figures whose data lie elsewhere (comparison overlays, campaigns).
FigureReport render_figure_scripts(const std::filesystem::path& dir,
                                   const std::vector<FigureScript>& scripts,
                                   RenderOptions render = {});

}  // namespace afsmc::io
