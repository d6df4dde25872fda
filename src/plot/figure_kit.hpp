#pragma once

// What figure scripts are drawn with: the series of a run's figure folder packed into gnuplot
// datablocks, a figure against time, an actuator figure, the actuator spectra, common.gp; and
// what a comparison's overlays plot. Private to the figures (src/plot) and to the plants' figure
// hooks (plants/NAME/figures.cpp, compiled with them): nothing here names a plant.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc_io/figures.hpp"

namespace afsmc::io {

//! One series of a datablock: a gnuplot expression over a row of trajectory.csv (by column
//! name), in the unit the figures show.
struct Series {
  std::string key;   //!< how the figures ask for it, e.g. "psi"
  std::string expr;  //!< e.g. (deg(column("delta_s")))
  std::string what;  //!< for the column map in common.gp, e.g. "heading ψ, unwrapped [°]"
};

//! Series packed greedily into datablocks of at most 13 series besides t (gnuplot's `using`
//! takes 14 columns); a group of series (e.g. x, y, z of the path) stays in one block.
class SeriesPlan {
 public:
  static constexpr std::size_t kPerBlock = 13;

  //! Where a series is: datablock $seriesB, column C (column 1 is the time t).
  struct Location {
    int block = 0;
    int column = 0;
  };

  void add_group(std::vector<Series> group);
  [[nodiscard]] bool has(const std::string& key) const { return where_.count(key) != 0; }
  [[nodiscard]] Location at(const std::string& key) const { return where_.at(key); }
  //! "$seriesB using 1:C": the series against time.
  [[nodiscard]] std::string vs_time(const std::string& key) const;
  [[nodiscard]] std::string block_of(const std::string& key) const;
  [[nodiscard]] int column(const std::string& key) const { return at(key).column; }
  [[nodiscard]] const std::vector<std::vector<Series>>& blocks() const { return blocks_; }
  //! Whether column 1 is the time t (else the row number: no figure against time).
  [[nodiscard]] bool timed() const { return timed_; }
  void set_timed(bool timed) { timed_ = timed; }

 private:
  bool timed_ = true;
  std::vector<std::vector<Series>> blocks_;
  std::map<std::string, Location> where_;
};

//! The words of a column (options.columns), or its bare name.
[[nodiscard]] sim::ColumnInfo column_words(const FigureOptions& o, const std::string& column);
//! A unit as a figure prints it: "deg" as "°" ("deg·s" as "°·s").
[[nodiscard]] std::string printed_unit(std::string_view unit);
//! A scenario key of `plant` as an axis label: its words and its unit as printed (key_words),
//! e.g. "current mean [m/s]", "vehicle fin coefficient factor" (a ratio: no unit).
[[nodiscard]] std::string axis_label(PlantId plant, std::string_view key);

//! column("NAME"), and the same in degrees: (deg(column("NAME"))).
[[nodiscard]] std::string col(std::string_view name);
[[nodiscard]] std::string deg_of(std::string_view name);

//! An actuator figure (a fin, a force, a torque): actual column, command column, symbols
//! (enhanced text), name, figure, caption; the gnuplot variable of its amplitude limit, the unit
//! shown, and whether it is an angle (shown in degrees).
struct Fin {
  std::string actual;
  std::string command;
  std::string symbol;
  std::string command_symbol;
  std::string name;  //!< e.g. "stern planes"
  std::string figure;
  std::string caption;
  std::string limit = "afsmc_fin_limit";
  std::string unit = "°";
  bool degrees = true;
};

//! The series of the actuators' columns the run has: each actual, and its command where it
//! differs from the actual visibly (else NaN), in the unit shown.
[[nodiscard]] std::vector<Series> actuator_series(const std::vector<std::string>& columns,
                                                  const std::vector<Fin>& fins);

//! The curve styles of the run figures: what was measured, its reference, any other line.
inline constexpr const char* kMeasured = "with lines ls 1";
inline constexpr const char* kReference = "with lines ls 2";
inline constexpr const char* kLine = "with lines";

//! "TITLE: what" (or "what"), for a noenhanced title.
[[nodiscard]] std::string heading_text(const FigureOptions& o, std::string_view what);
//! The first lines of figure NAME.gp: what it shows, how to run it, `load 'common.gp'`.
[[nodiscard]] std::string figure_header(std::string_view name, std::string_view caption);
//! One element of a plot command: DATA STYLE title 'TITLE' (notitle when empty).
[[nodiscard]] std::string element(std::string_view data, std::string_view style,
                                  std::string_view title);
[[nodiscard]] std::string plot_command(const std::vector<std::string>& elements,
                                       std::string_view verb = "plot");
//! Channel c's reference in words, empty when unsaid; ", reference R" (empty when unsaid).
[[nodiscard]] std::string_view reference_of(const FigureOptions& o, std::size_t c);
[[nodiscard]] std::string reference_suffix(std::string_view reference);

//! A curve of a figure against time: the series' key, its style and its title.
struct TimeCurve {
  std::string key;
  std::string style;
  std::string title;
};

//! The y axis of a Lyapunov figure: log scale, headroom above the data for its legend (inside,
//! top right, boxed: the band curves make it too wide for the row above the plot).
inline constexpr const char* kLyapunovAxis =
    "set logscale y\nset format y '10^{%T}'\nset offsets 0, 0, graph 0.3, graph 0.02\n"
    "set key inside top right vertical maxrows auto maxcols 1 opaque box lc rgb '#bbbbbb' "
    "samplen 3\n";

//! A figure of curves against time (none when the plan has none of its curves), then the
//! `extra` elements (e.g. band_curve's).
[[nodiscard]] std::optional<FigureScript> time_figure(
    const SeriesPlan& plan, std::string_view name, std::string_view caption, std::string_view title,
    std::string_view ylabel, std::string_view settings, const std::vector<TimeCurve>& curves,
    const std::vector<std::string>& extra = {});
//! The level ½Φ² of a sliding band Φ as a dashed line of colour `colour`, in the legend with what
//! Φ is (`source`: "boundary_layer", "dead_zone", or "default", the diagnostics' own band of a
//! law without either) and, when not empty, its channel's name.
[[nodiscard]] std::string band_curve(double band, std::string_view source, std::string_view colour,
                                     std::string_view channel);
//! The limit lines of an actuator panel: `limit` its gnuplot variable.
[[nodiscard]] std::string limit_elements(bool titled, std::string_view limit = "afsmc_fin_limit",
                                         std::string_view unit = "°");
//! An actuator figure: the whole run above a zoomed window, the ±limit lines, the command drawn
//! only where it differs from the actual.
[[nodiscard]] std::optional<FigureScript> fin_figure(const SeriesPlan& plan, const Fin& f,
                                                     const FigureOptions& o);
//! The power spectral density of every channel's actual actuator, log–log, from ../spectrum.csv,
//! with the band edges of metrics.json's spectrum tables; a curve whose actuator is one of
//! `fins` is titled by its name and symbol. Its file stem is `name` (a plant's own figures may
//! name theirs; the generic figures: "actuator_spectrum").
[[nodiscard]] std::optional<FigureScript> spectrum_figure(const FigureOptions& o,
                                                          const std::vector<Fin>& fins,
                                                          const std::string& name);
//! common.gp of a run's figure folder: the look, `limits` (the gnuplot variables of the
//! actuators' limits), the series read once per session, the zoomed window of each of `fins`.
[[nodiscard]] std::string common_script(const SeriesPlan& plan, const FigureOptions& options,
                                        const std::vector<Fin>& fins, std::string_view limits);
//! A limit [rad or the actuator's unit] as gnuplot reads it: in degrees for an angle, NaN when
//! there is none (not finite or not positive).
[[nodiscard]] std::string limit_value(double limit, bool degrees);

//! What a comparison's overlays plot, per controller read into $runN from its trajectory.csv:
//! the columns of $runN in words, the `using` expression that reads them, the gnuplot variables
//! of the actuators' limits, and one overlay figure per entry of `overlays`.
struct OverlayPlan {
  struct Overlay {
    std::string name;
    std::string what;  //!< title, before the reference
    std::string reference;
    std::string ylabel;
    int column, reference_column;  //!< in $runN; 0: none
    bool reversed, fin;
    std::string limit = "afsmc_fin_limit";  //!< the actuator's limit variable (fin overlays)
    std::string unit = "°";
  };
  std::string columns_doc;
  std::string using_expr;
  std::string limits;
  std::vector<Overlay> overlays;
  std::string measured = "plant";  //!< the title of the measured line, e.g. "vehicle"
};

}  // namespace afsmc::io
