#include "isee/analysis/svg_heat_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "isee/analysis/svg_plot.hpp"

namespace isee::analysis {
namespace {

std::string fmt(double v, const char* format = "%.4g") {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Viridis at five stops, linearly interpolated: readable in grey and by the colour-blind.
std::string colour(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (kStops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(i);
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x",
                static_cast<int>(std::lround(kStops[i][0] * (1 - f) + kStops[i + 1][0] * f)),
                static_cast<int>(std::lround(kStops[i][1] * (1 - f) + kStops[i + 1][1] * f)),
                static_cast<int>(std::lround(kStops[i][2] * (1 - f) + kStops[i + 1][2] * f)));
  return b;
}

}  // namespace

std::string render_heat_map_svg(const HeatMap& m, int cw, int ch) {
  if (m.value.size() != m.rows.size()) throw std::invalid_argument("heat map: one value row per row value");
  for (const auto& r : m.value)
    if (r.size() != m.columns.size()) throw std::invalid_argument("heat map: one value per column in every row");
  if (!m.note.empty()) {
    if (m.note.size() != m.rows.size()) throw std::invalid_argument("heat map: one note row per row value");
    for (const auto& r : m.note)
      if (r.size() != m.columns.size()) throw std::invalid_argument("heat map: one note per column in every row");
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : m.value)
    for (double v : r)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) lo = hi = 0;
  const double span = hi > lo ? hi - lo : 1.0;
  const int L = 110, T = 72, scale_w = 18;
  // Wide enough for the grid and its scale, and for the title (about 8 px a character at 15 px).
  const int W = std::max(L + cw * static_cast<int>(m.columns.size()) + 100, 8 * static_cast<int>(m.title.size()) + 40);
  const int H = T + ch * static_cast<int>(m.rows.size()) + 30;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << svg_escape(m.title)
    << "</text>\n"
    << "<text x=\"" << L + cw * static_cast<int>(m.columns.size()) / 2 << "\" y=\"44\" text-anchor=\"middle\">"
    << svg_escape(m.column_label) << "</text>\n"
    << "<text transform=\"translate(18," << T + ch * static_cast<int>(m.rows.size()) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << svg_escape(m.row_label) << "</text>\n";
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    o << "<text x=\"" << L + cw * static_cast<int>(c) + cw / 2 << "\" y=\"" << T - 8 << "\" text-anchor=\"middle\">"
      << fmt(m.columns[c]) << "</text>\n";
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    const int y = T + ch * static_cast<int>(r);
    o << "<text x=\"" << L - 8 << "\" y=\"" << y + ch / 2 + 4 << "\" text-anchor=\"end\">" << fmt(m.rows[r])
      << "</text>\n";
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
      const int x = L + cw * static_cast<int>(c);
      const double v = m.value[r][c];
      const double t = (v - lo) / span;
      const char* ink = t > 0.6 ? "black" : "white";
      o << "<rect class=\"cell\" x=\"" << x << "\" y=\"" << y << "\" width=\"" << cw << "\" height=\"" << ch
        << "\" fill=\"" << colour(t) << "\" stroke=\"white\"><title>" << svg_escape(m.row_label) << ' '
        << fmt(m.rows[r]) << ", " << svg_escape(m.column_label) << ' ' << fmt(m.columns[c]) << ": " << fmt(v)
        << "</title></rect>\n"
        << "<text x=\"" << x + cw / 2 << "\" y=\"" << y + ch / 2 - 2 << "\" text-anchor=\"middle\" fill=\"" << ink
        << "\">" << fmt(v, "%.1f") << "</text>\n";
      if (!m.note.empty() && !m.note[r][c].empty())
        o << "<text x=\"" << x + cw / 2 << "\" y=\"" << y + ch / 2 + 13
          << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"" << ink << "\">" << svg_escape(m.note[r][c])
          << "</text>\n";
    }
  }
  // The colour scale, low at the bottom.
  const int sx = L + cw * static_cast<int>(m.columns.size()) + 24, sh = ch * static_cast<int>(m.rows.size());
  for (int k = 0; k < 20; ++k)
    o << "<rect x=\"" << sx << "\" y=\"" << T + sh * (19 - k) / 20 << "\" width=\"" << scale_w << "\" height=\""
      << sh / 20 + 1 << "\" fill=\"" << colour(k / 19.0) << "\"/>\n";
  o << "<text x=\"" << sx + scale_w + 4 << "\" y=\"" << T + 10 << "\">" << fmt(hi, "%.1f") << "</text>\n"
    << "<text x=\"" << sx + scale_w + 4 << "\" y=\"" << T + sh << "\">" << fmt(lo, "%.1f") << "</text>\n"
    << "<text x=\"" << sx << "\" y=\"" << T + sh + 18 << "\">" << svg_escape(m.value_label) << "</text>\n"
    << "</svg>\n";
  return o.str();
}

}  // namespace isee::analysis
