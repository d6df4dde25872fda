#pragma once

// Helpers shared by the gnuplot scripts of the run figures (figures.cpp), the comparison overlays
// (comparison.cpp) and the campaign figures (campaign_figures.cpp): quoting, the common look
// (fonts, colours, fixed margins so that every figure's plot area is the same), the terminals.
// Private to afsmc::io (not installed).

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <string_view>

namespace afsmc::io::gp {

//! A gnuplot single-quoted string literal ('' stands for '); line breaks and other control
//! characters become spaces.
inline std::string quote(std::string_view s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'')
      out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

//! A gnuplot double-quoted string literal (line breaks kept as \\n, \\ and " escaped; other
//! control characters become spaces): for text on two lines.
inline std::string double_quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\n')
      out += "\\n";
    else if (c == '"' || c == '\\')
      (out += '\\') += c;
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

//! User text inside an enhanced-text string, shown as written: the characters enhanced text
//! gives a meaning (_ ^ { } @ & ~ \\) escaped with a backslash (for a single-quoted string).
inline std::string enhanced_literal(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (std::string_view("_^{}@&~\\").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

//! A number as gnuplot reads it back exactly (shortest round trip; "NaN" for NaN, ±1e308 never
//! needed: callers pass finite values or test first).
inline std::string number(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt::format("{}", v);
}

//! The canvas of the single-panel figures [px], and where their plot area sits on it (screen
//! fractions): the same for every figure, whatever its labels, so that figures tile.
inline constexpr int kWidth = 1000, kHeight = 600;
inline constexpr double kLeft = 0.09, kRight = 0.97, kBottom = 0.12, kTop = 0.84;

//! The look every figure shares: UTF-8, enhanced text (δ_s is δ with a subscript s; titles from
//! user text are set noenhanced), a light grid, the line styles, and (unless `margins` is false)
//! the fixed plot area with the key in a row above it, right-aligned.
inline std::string style(bool margins = true) {
  std::string s =
      "set encoding utf8\n"
      "set grid lc rgb '#d9d9d9' lw 1 dt 1\n"
      "set border lw 1.2\n"
      "set tics nomirror out scale 0.6\n"
      "# Line styles: 1 measured or actual (blue), 2 reference (red, dashed), 3 command samples\n"
      "# (orange points), 4 limits (grey, dotted); linetypes 1-10: the Tableau 10 colours.\n"
      "set style line 1 lw 2 lc rgb '#0060ad'\n"
      "set style line 2 lw 2 dt (8, 5) lc rgb '#dd181f'\n"
      "set style line 3 pt 7 ps 0.35 lc rgb '#ff7f0e'\n"
      "set style line 4 lw 1.5 dt (2, 3) lc rgb '#555555'\n"
      "array afsmc_colours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', "
      "'#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf']\n"
      "do for [i = 1:10] { set linetype i lw 2 dt 1 lc rgb afsmc_colours[i] }\n"
      "set linetype cycle 10\n";
  if (margins)
    s += fmt::format(
        "# The plot area, the same in every single-panel figure (screen fractions).\n"
        "set lmargin at screen {}\nset rmargin at screen {}\n"
        "set bmargin at screen {}\nset tmargin at screen {}\n"
        "set title offset 0, 1.6\n"
        "set key at graph 1, graph 1.015 bottom right horizontal maxrows 1 samplen 3 "
        "spacing 1.1 width 1 noopaque nobox\n",
        kLeft, kRight, kBottom, kTop);
  return s;
}

inline std::string png_terminal(int width = kWidth, int height = kHeight) {
  return fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,12' linewidth 1", width,
                     height);
}
inline std::string svg_terminal(int width = kWidth, int height = kHeight) {
  return fmt::format(
      "set terminal svg size {},{} dynamic enhanced font 'Sans,12' linewidth 1 background rgb "
      "'white'",
      width, height);
}

//! The end of a single-panel figure: `plot` (the command that draws it) into NAME.png, and the
//! same plot into NAME.svg through `refresh` (the data are read once).
inline std::string single_output(std::string_view name, std::string_view plot, int width = kWidth,
                                 int height = kHeight) {
  return fmt::format(
      "\n{}\nset output '{}.png'\n{}\n{}\nset output '{}.svg'\nrefresh\nset output\n",
      png_terminal(width, height), name, plot, svg_terminal(width, height), name);
}

//! The end of a multi-panel figure: `body` (set multiplot … unset multiplot) drawn for each of
//! NAME.png and NAME.svg (a multiplot cannot be refreshed).
inline std::string multi_output(std::string_view name, std::string_view body, int width = kWidth,
                                int height = kHeight) {
  return fmt::format(
      "\ndo for [ext in 'png svg'] {{\n"
      "  if (ext eq 'png') {{\n    {}\n  }} else {{\n    {}\n  }}\n"
      "  set output '{}.'.ext\n{}  set output\n}}\n",
      png_terminal(width, height), svg_terminal(width, height), name, body);
}

}  // namespace afsmc::io::gp
