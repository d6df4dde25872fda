#include "afsmc_io/campaign_figures.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string_view>

#include "afsmc/reference/reference_config.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "afsmc_io/campaign_outputs.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "figure_kit.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

namespace {

//! How a histogram shows a metric: in words and in the unit shown. The values of runs.csv are
//! already in the unit of their name (angles in degrees); fractions are shown in %.
struct Shown {
  std::string label;  // "IAE, ∫|e| dt"
  std::string unit;   // "°·s"
  double scale = 1.0;
};

//! The words of a plant column (sim::ColumnInfo), or null when the plant names none.
const sim::ColumnInfo* column_of(const Campaign& campaign, std::string_view name) {
  for (const sim::ColumnInfo& c : campaign.columns())
    if (c.name == name) return &c;
  return nullptr;
}

//! What moves the channels: fins (control surfaces: every actuator an angle, e.g. stern planes and
//! rudders), or another plant's actuator (a force, a torque).
bool fins(const Campaign& campaign) {
  const auto& channels = campaign.channels();
  return !channels.empty() && std::all_of(channels.begin(), channels.end(),
                                          [](const auto& c) { return c.actuator_unit == "rad"; });
}

Shown shown(const Campaign& campaign, const CampaignMetric& metric) {
  const std::string& base = metric.base;
  const std::string u = printed_unit(metric.unit);
  const std::string actuator = fins(campaign) ? "fin" : "actuator";
  if (base == "iae") return {"IAE, ∫|e| dt", u};
  if (base == "settling_time") return {"settling time", u};
  if (base == "steady_state_error") return {"steady-state error", u};
  if (base == "actuator_variation")
    return {fmt::format("{} variation Σ|Δ{}| / T", actuator, fins(campaign) ? "δ" : "u"), u};
  if (base == "high_frequency_power") return {actuator + " power above 1 Hz", u};
  if (base == "saturation_fraction")
    return {fmt::format("time at the {} limit", actuator), "%", 100.0};
  if (metric.name == "final_depth_error_m") return {"final depth error z_d − z", u};
  if (metric.name == "final_heading_error_deg") return {"final heading error ψ_d − ψ", u};
  if (base == "final_error" && metric.channel >= 0) {
    const sim::ChannelSpec& channel =
        campaign.channels().at(static_cast<std::size_t>(metric.channel));
    const sim::ColumnInfo* output = column_of(campaign, channel.output);
    return {output != nullptr ? fmt::format("final {} error {}_d − {}", output->words,
                                            output->symbol, output->symbol)
                              : fmt::format("final {} error, reference − output", channel.name),
            u};
  }
  if (base == "final_state") {
    const sim::ColumnInfo* column = column_of(campaign, metric.column);
    return {column != nullptr ? fmt::format("final {} {}", column->words, column->symbol)
                              : "final " + gp::enhanced_literal(metric.column),
            u};
  }
  // A metric added later: its name (shown as written) and unit.
  return {gp::enhanced_literal(metric.name), u};
}

std::string number(double v) {
  return fmt::format("{:.6g}", v);
}

//! The smallest of 1, 2 or 5 × 10^k at least `span`.
double tick_step(double span) {
  const double decade = std::pow(10.0, std::floor(std::log10(span)));
  for (const double f : {1.0, 2.0, 5.0})
    if (f * decade >= span) return f * decade;
  return 10.0 * decade;
}

//! One histogram panel: its data block and plot, or nothing when no run has a value.
struct Panel {
  std::string data;  // "$hN << EOD … EOD"
  std::string plot;  // settings + plot command
};

std::optional<Panel> histogram_panel(std::size_t id, const Shown& s, std::vector<double> values,
                                     std::size_t finished) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::nullopt;
  for (double& v : values)
    v *= s.scale;
  std::sort(values.begin(), values.end());
  const double lo = values.front(), hi = values.back();
  const std::size_t n = values.size();
  // Constant data (to 1e-9 of its magnitude): one bar, said so.
  const double magnitude = std::max({std::abs(lo), std::abs(hi), 1e-300});
  const bool constant = !(hi - lo > 1e-9 * magnitude);
  const std::size_t bins =
      constant ? 1
               : std::clamp<std::size_t>(
                     static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n)))), 5, 40);
  const double width =
      constant ? (lo != 0.0 ? std::abs(lo) * 0.1 : 1.0) : (hi - lo) / static_cast<double>(bins);
  std::vector<std::int64_t> counts(bins, 0);
  for (const double v : values) {
    const auto b = constant ? 0 : static_cast<std::size_t>((v - lo) / width);
    ++counts[std::min(b, bins - 1)];
  }
  const std::int64_t most = *std::max_element(counts.begin(), counts.end());
  Panel p;
  const std::string block = fmt::format("$h{}", id);
  p.data = block + " << EOD\n";
  for (std::size_t b = 0; b < bins; ++b)
    fmt::format_to(std::back_inserter(p.data), "{} {}\n",
                   number(constant ? lo : lo + (static_cast<double>(b) + 0.5) * width), counts[b]);
  p.data += "EOD\n";
  const double x_lo = constant ? lo - 2.5 * width : lo - 0.6 * width;
  const double x_hi = constant ? hi + 2.5 * width : hi + 0.6 * width;
  std::string title = fmt::format("{} (n = {}", s.label, n);
  if (n < finished) title += fmt::format(", {} without a value", finished - n);
  title += ")";
  p.plot = fmt::format(
      "  set title {} font ',12'\n"
      "  set xlabel {} font ',11'\n"
      "  set boxwidth {} absolute\n"
      "  set xrange [{}:{}]\n"
      "  set yrange [0:{}]\n",
      gp::quote(title), gp::quote(fmt::format("{} [{}]", s.label, s.unit)), number(width),
      number(x_lo), number(x_hi),
      number(std::max(1.0, std::ceil(static_cast<double>(most) * 1.18))));
  // At most about five tick labels, so that long numbers (1e-4 m errors) do not run together.
  p.plot += constant ? std::string("  set xtics autofreq\n")
                     : fmt::format("  set xtics {}\n", number(tick_step((x_hi - x_lo) / 5.0)));
  if (constant)
    p.plot += fmt::format("  set label 1 {} at graph 0.5, graph 0.93 center front font ',11'\n",
                          gp::quote(fmt::format("all {} runs: {} {}", n, number(lo), s.unit)));
  p.plot += fmt::format("  plot {} using 1:2 with boxes lc rgb '#4a90c8' notitle\n", block);
  if (constant) p.plot += "  unset label 1\n";
  return p;
}

std::string histogram_script(std::string_view name, std::string_view channel,
                             const Campaign& campaign, const CampaignResults& results,
                             std::span<const std::size_t> metric_indices) {
  const std::string& title = campaign.name();
  const std::size_t finished = results.finished_metric(0, nullptr).size();
  std::string data, plots;
  std::vector<std::string> skipped;
  std::size_t panels = 0;
  for (const std::size_t m : metric_indices) {
    const Shown label = shown(campaign, campaign.metrics().at(m));
    std::optional<Panel> p =
        histogram_panel(panels + 1, label, results.finished_metric(m, nullptr), finished);
    if (!p) {
      skipped.push_back(label.label);
      continue;
    }
    ++panels;
    data += p->data;
    plots += p->plot;
  }
  std::string s = fmt::format(
      "# afsmc campaign figure '{0}': histograms of the {1} metrics over {2} finished runs\n"
      "# (angles in degrees, rates in °/s, fractions in %; a metric no run has is left out).\n"
      "# Run from this directory: gnuplot {0}.gp; gnuplot figures.gp draws all.\n"
      "reset\nload 'common.gp'\n{3}"
      "set title offset 0, 0\n"
      "set style fill solid 0.85 border lc rgb '#1f4e79'\n"
      "set grid noxtics ytics\nset ylabel 'runs' font ',11'\nset tics font ',10'\n"
      "set format x '%.4g'\nset xtics nomirror out\nset ytics nomirror out\n",
      name, channel, finished, data);
  std::string heading =
      fmt::format("{}: {} metrics over {} finished runs", title, channel, finished);
  std::string footer;
  if (!skipped.empty())
    footer = fmt::format("no value in any run: {}", fmt::format("{}", fmt::join(skipped, ", ")));
  if (panels == 0) {
    // Nothing to draw: a page that says so (no empty axes).
    s += gp::multi_output(
        name,
        fmt::format("  set multiplot title {} noenhanced\n  unset border\n  unset tics\n"
                    "  unset grid\n  unset xlabel\n  unset ylabel\n"
                    "  set label 1 {} at screen 0.5, screen 0.5 center font ',13'\n"
                    "  set xrange [0:1]\n  set yrange [0:1]\n  plot NaN notitle\n"
                    "  unset multiplot\n",
                    gp::quote(heading),
                    gp::quote(finished == 0 ? "no run finished" : "no metric has a value")),
        1600, 500);
    return s;
  }
  const std::size_t cols = std::min<std::size_t>(panels, 4);
  const std::size_t rows = (panels + cols - 1) / cols;
  const int height = static_cast<int>(110 + 380 * rows);
  const double bottom = 70.0 / height, top = 1.0 - 90.0 / height;
  std::string body = fmt::format(
      "  set multiplot layout {},{} title {} noenhanced font ',14' margins 0.05, 0.99, {}, {} "
      "spacing 0.055, {}\n",
      rows, cols, gp::quote(heading), number(bottom), number(top), number(110.0 / height));
  body += plots;
  if (!footer.empty())
    body += fmt::format("  set label 2 {} at screen 0.5, screen {} center font ',11'\n",
                        gp::quote(footer), number(22.0 / height));
  body += "  unset multiplot\n";
  s += gp::multi_output(name, body, 1600, height);
  return s;
}

//! The reference of the base scenario on the grid, as a datablock, when every run shares it
//! (no --vary key of the channel's reference); empty otherwise.
std::string reference_block(const Campaign& campaign, std::string_view channel,
                            const ReferenceConfig& config, const ReferenceUnits& units,
                            double display_scale) {
  for (const VaryKey& v : campaign.vary())
    if (v.key.starts_with(std::string(channel) + ".reference")) return {};
  ReferenceSignal signal;
  try {
    signal = to_signal(config, units);
  } catch (const std::exception&) {
    return {};
  }
  std::string s = "$reference << EOD\nt,reference\n";  // read as envelope.csv is
  for (const double t : campaign.grid().t)
    fmt::format_to(std::back_inserter(s), "{},{}\n", t,
                   number(sample(signal, t).value / units.scale * display_scale));
  return s + "EOD\n";
}

std::string envelope_script(std::string_view name, std::string_view quantity,
                            std::string_view ylabel, std::string_view column,
                            std::string_view scale, std::string_view settings,
                            const std::string& title, std::size_t finished,
                            const std::string& reference, const std::string& reference_data) {
  const auto c = [&](std::string_view suffix) {
    return fmt::format("(column(\"{}_{}\"){})", column, suffix, scale);
  };
  std::string heading = fmt::format("{}: {} of {} finished runs", title, quantity, finished);
  if (!reference.empty() && !reference_data.empty())
    heading += fmt::format(", reference {}", reference);
  std::string s = fmt::format(
      "# afsmc campaign figure '{0}': {1} of every finished run vs time: min–max and p5–p95\n"
      "# bands and the median, from ../envelope.csv. Run from this directory: gnuplot {0}.gp\n"
      "reset\nload 'common.gp'\n{6}"
      "set datafile separator ','\nset datafile columnheaders\n"
      "set title {2} noenhanced\nset xlabel 'time t [s]'\n"
      "set ylabel {3}\nset autoscale xfix\nset offsets 0, 0, graph 0.04, graph 0.04\n{4}",
      name, quantity, gp::quote(heading), gp::quote(ylabel), settings, finished, reference_data);
  std::vector<std::string> elements{
      fmt::format("'../envelope.csv' using (column(\"t\")):{}:{} with filledcurves fc rgb "
                  "'#c6dbef' title 'min–max'",
                  c("min"), c("max")),
      fmt::format("'' using (column(\"t\")):{}:{} with filledcurves fc rgb '#6baed6' title "
                  "'p5–p95'",
                  c("p5"), c("p95")),
      fmt::format("'' using (column(\"t\")):{} with lines lw 2 lc rgb '#08306b' title 'median'",
                  c("p50"))};
  if (!reference_data.empty())
    elements.emplace_back("$reference using 1:2 with lines ls 2 title 'reference (every run)'");
  s += gp::single_output(name, fmt::format("plot {}", fmt::join(elements, ", \\\n     ")));
  return s;
}

//! The runs a scatter shows: those of index below this (a 10⁶-run campaign keeps a readable
//! figure and a bounded script).
constexpr std::int64_t kScatterRuns = 5000;

//! The metrics a scatter shows (campaign.metrics() indices): per channel its IAE, actuator
//! variation and final error, then the final states.
std::vector<std::size_t> scatter_metrics(const Campaign& campaign) {
  std::vector<std::size_t> out;
  const std::vector<CampaignMetric>& metrics = campaign.metrics();
  for (std::size_t c = 0; c < campaign.channels().size(); ++c)
    for (const char* base : {"iae", "actuator_variation", "final_error"})
      for (std::size_t m = 0; m < metrics.size(); ++m)
        if (metrics[m].channel == static_cast<int>(c) && metrics[m].base == base) out.push_back(m);
  for (std::size_t m = 0; m < metrics.size(); ++m)
    if (metrics[m].base == "final_state") out.push_back(m);
  return out;
}

//! Per --vary key v: the metrics that say most (scatter_metrics) against the drawn value, a
//! panel each, three to a row, passed runs and the others apart.
std::string scatter_script(std::string_view name, const Campaign& campaign,
                           const CampaignResults& results, std::size_t v) {
  const std::vector<std::size_t> shown_metrics = scatter_metrics(campaign);
  const VaryKey& key = campaign.vary()[v];
  std::string pass = "$pass << EOD\n", fail = "$fail << EOD\n";
  std::int64_t plotted = 0, failed = 0;
  results.for_each([&](const RunRecord& r) {
    if (r.index >= kScatterRuns || r.outcome == RunOutcome::bad_input) return;
    const bool ok = r.outcome == RunOutcome::finished && r.acceptance_passed;
    std::string& to = ok ? pass : fail;
    to += number(r.drawn[v]);
    for (const std::size_t m : shown_metrics)
      to += " " + (std::isfinite(r.metrics[m]) ? number(r.metrics[m]) : std::string("NaN"));
    to += "\n";
    ++plotted;
    failed += ok ? 0 : 1;
  });
  pass += "EOD\n";
  fail += "EOD\n";
  std::string s = fmt::format(
      "# afsmc campaign figure '{0}': metrics against the drawn {1} (runs of index < {2}, "
      "rejected draws left out).\nreset\nload 'common.gp'\n{3}{4}",
      name, key.key, kScatterRuns, pass, fail);
  const std::size_t cols = std::min<std::size_t>(3, shown_metrics.size());
  const std::size_t rows = (shown_metrics.size() + cols - 1) / cols;
  const int height = static_cast<int>(150 + 350 * rows);
  std::string body = fmt::format(
      "  set multiplot layout {},{} title {} noenhanced font ',14' margins 0.06, 0.99, {}, {} "
      "spacing 0.07, {}\n  set xlabel {} noenhanced font ',10'\n  set tics font ',9'\n"
      "  unset key\n",
      rows, cols,
      gp::quote(fmt::format("{}: the metrics against the drawn {}; {} runs, blue dots passed, "
                            "orange crosses {} not passed",
                            campaign.name(), key_words(campaign.base().plant, key.key).words,
                            plotted, failed)),
      number(76.5 / height), number(1.0 - 102.0 / height), number(110.5 / height),
      gp::quote(axis_label(campaign.base().plant, key.key)));
  for (std::size_t k = 0; k < shown_metrics.size(); ++k) {
    const CampaignMetric& metric = campaign.metrics()[shown_metrics[k]];
    const Shown label = shown(campaign, metric);
    const bool final = metric.base == "final_error" || metric.base == "final_state";
    body += fmt::format(
        "  set ylabel {} font ',10'\n  plot $pass using 1:{} with points pt 7 ps 0.4 lc rgb "
        "'#2166ac' title 'passed', $fail using 1:{} with points pt 2 ps 0.6 lc rgb '#e66101' "
        "title 'not passed'\n",
        gp::quote(
            final ? fmt::format("{} [{}]", label.label, label.unit)
                  : fmt::format("{} {} [{}]",
                                campaign.channels()[static_cast<std::size_t>(metric.channel)].name,
                                label.label, label.unit)),
        k + 2, k + 2);
  }
  body += "  unset multiplot\n";
  s += gp::multi_output(name, body, 1500, height);
  return s;
}

//! An envelope figure's words for channel c: the quantity, its axis label and settings.
struct EnvelopeWords {
  std::string quantity, ylabel, settings;
};

EnvelopeWords envelope_words(const Campaign& campaign, std::size_t c) {
  const sim::ChannelSpec& channel = campaign.channels()[c];
  if (fins(campaign) && channel.name == "depth")
    return {"depth z", "depth z [m] (positive down)", "set yrange [*:*] reverse\n"};
  if (fins(campaign) && channel.name == "heading") return {"heading ψ", "heading ψ [°]", ""};
  const std::string unit = printed_unit(output_unit(channel));
  const sim::ColumnInfo* output = column_of(campaign, channel.output);
  const std::string quantity = output != nullptr
                                   ? fmt::format("{} {}", output->words, output->symbol)
                                   : fmt::format("{} {}", channel.name, channel.output);
  return {quantity, fmt::format("{} [{}]", quantity, unit), ""};
}

}  // namespace

std::vector<FigureScript> campaign_figure_scripts(const Campaign& campaign,
                                                  const CampaignResults& results) {
  const std::size_t finished = results.finished_metric(0, nullptr).size();
  const std::vector<sim::ChannelSpec>& channels = campaign.channels();
  std::vector<FigureScript> scripts;
  scripts.push_back(
      {"common",
       "# afsmc campaign figures: the look every figure of this folder shares.\n" + gp::style(),
       false});
  // Per channel its metrics and its final error; the final states on the last channel's page.
  for (std::size_t c = 0; c < channels.size(); ++c) {
    std::vector<std::size_t> metrics;
    for (std::size_t m = 0; m < campaign.metrics().size(); ++m) {
      const CampaignMetric& metric = campaign.metrics()[m];
      if (metric.channel == static_cast<int>(c) || (metric.channel < 0 && c + 1 == channels.size()))
        metrics.push_back(m);
    }
    const std::string name = "histograms_" + channels[c].name;
    scripts.push_back({name, histogram_script(name, channels[c].name, campaign, results, metrics)});
  }
  for (std::size_t v = 0; v < campaign.vary().size(); ++v) {
    const std::string name = fmt::format("scatter_{}", v + 1);
    scripts.push_back({name, scatter_script(name, campaign, results, v)});
  }
  if (finished > 0 && results.envelope().runs() > 0) {
    const auto references = scenario_references(campaign.base());
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const EnvelopeWords words = envelope_words(campaign, c);
      std::string described, block;
      if (c < references.size()) {
        described = describe_reference(references[c].first, references[c].second);
        block = reference_block(campaign, channels[c].name, references[c].first,
                                references[c].second, 1.0);
      }
      const std::string name = "envelope_" + channels[c].name;
      scripts.push_back(
          {name, envelope_script(name, words.quantity, words.ylabel, envelope_column(channels[c]),
                                 "", words.settings, campaign.name(), finished, described, block)});
    }
  }
  return scripts;
}

FigureReport write_campaign_figures(const std::filesystem::path& dir, const Campaign& campaign,
                                    const CampaignResults& results) {
  return render_figure_scripts(dir / "figures", campaign_figure_scripts(campaign, results));
}

}  // namespace afsmc::io
