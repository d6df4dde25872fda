#include "afsmc_io/tune_figures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gnuplot_script.hpp"

namespace afsmc::io {

std::vector<FigureScript> tune_figure_scripts(const std::string& title, const TuneOptions& options,
                                              const TuneResult& result) {
  // history.csv: evaluation, one column per key, cost, runs, passed, best_cost.
  const std::size_t cost = options.keys.size() + 2, runs = cost + 1, passed = cost + 2,
                    best = cost + 3;
  std::string plot = fmt::format(
      "plot '../history.csv' every ::1 using 1:(${2} == ${3} ? ${0} : NaN) with points pt 7 ps 0.8 "
      "lc rgb '#0060ad' title 'passes every training run', \\\n"
      "     '' every ::1 using 1:(${2} == ${3} ? NaN : ${0}) with points pt 2 ps 0.8 "
      "lc rgb '#999999' title 'fails a training run', \\\n"
      "     '' every ::1 using 1:{1} with steps ls 2 dt 1 title 'lowest so far'",
      cost, best, passed, runs);
  if (std::isfinite(result.start.cost) && result.start.cost > 0)
    plot += fmt::format(", \\\n     {} with lines ls 4 title 'start (the scenario''s values)'",
                        gp::number(result.start.cost));
  std::string s = gp::style();
  s += "set datafile separator ','\n";
  s += fmt::format("set title {} noenhanced\n",
                   gp::quote(fmt::format("{}: {} evaluations of {} ({})", title,
                                         result.history.size(), options.budget, result.algorithm)));
  s += fmt::format(
      "set xlabel 'evaluation'\nset ylabel {}\n",
      gp::quote(fmt::format("mean cost over {} training runs (log scale)", options.train)));
  s += "set logscale y\nset format y '10^{%T}'\nset xrange [0:*]\n";
  s += gp::single_output("cost_history", plot);
  return {{"cost_history", s, true}};
}

}  // namespace afsmc::io
