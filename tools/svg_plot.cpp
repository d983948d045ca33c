#include "tools/svg_plot.h"
#include "tools/text_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace fba::cli {
namespace {

constexpr double kPanelW = 660, kPanelH = 440;
constexpr double kLeft = 70, kRight = 230, kTop = 40, kBottom = 55;  // margins inside a panel
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                    "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939"};

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// "Nice" tick step (1, 2 or 5 times a power of ten) giving about `target` intervals.
double TickStep(double span, int target) {
  if (!(span > 0)) return 1;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

std::string TickLabel(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Log-axis ticks: every decade, plus 2x and 5x when the span is at most three decades.
std::vector<double> LogTicks(double lmin, double lmax) {
  std::vector<double> ticks;
  const bool fine = lmax - lmin <= 3;
  for (double d = lmin; d <= lmax + 1e-9; d += 1) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !fine) continue;
      const double l = d + std::log10(m);
      if (l <= lmax + 1e-9) ticks.push_back(l);
    }
  }
  return ticks;
}

std::string LogTickLabel(double l) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, l));
  return buf;
}

void RenderPanel(std::ostringstream& svg, const PlotPanel& panel, double ox) {
  const bool draw_inf = !panel.infinity_label.empty();
  auto xv = [&](double x) { return panel.log_x ? (x > 0 ? std::log10(x) : NAN) : x; };
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  bool any_inf = false;
  for (const PlotSeries& s : panel.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const double x = xv(s.x[i]);
      const bool inf_y = draw_inf && std::isinf(s.y[i]) && s.y[i] > 0;
      if (!std::isfinite(x) || (!std::isfinite(s.y[i]) && !inf_y)) continue;
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
      if (inf_y) {
        any_inf = true;
        continue;
      }
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1;
  if (!std::isfinite(ymin)) ymin = 0, ymax = 1;
  if (xmax - xmin < 1e-9) xmax = xmin + 1;
  if (ymax - ymin < 1e-9) ymax = ymin + 1;
  const double xstep = TickStep(xmax - xmin, 6), ystep = TickStep(ymax - ymin, 6);
  std::vector<double> xticks;
  if (panel.log_x) {
    xmin = std::floor(xmin);
    xmax = std::ceil(xmax);
    if (xmax - xmin < 1) xmax = xmin + 1;
    xticks = LogTicks(xmin, xmax);
  } else {
    xmin = std::floor(xmin / xstep) * xstep;
    xmax = std::ceil(xmax / xstep) * xstep;
    for (double t = xmin; t <= xmax + xstep * 1e-6; t += xstep) xticks.push_back(t);
  }
  ymin = std::floor(ymin / ystep) * ystep;
  ymax = std::ceil(ymax / ystep) * ystep;
  const double tick_top = ymax;
  const double y_inf = ymax + ystep;  // where +infinity is drawn
  if (any_inf) ymax = y_inf + 0.3 * ystep;

  const double pw = kPanelW - kLeft - kRight, ph = kPanelH - kTop - kBottom;
  auto px = [&](double x) { return ox + kLeft + (xv(x) - xmin) / (xmax - xmin) * pw; };
  auto pxl = [&](double l) { return ox + kLeft + (l - xmin) / (xmax - xmin) * pw; };
  auto py = [&](double y) { return kTop + ph - ((std::isinf(y) ? y_inf : y) - ymin) / (ymax - ymin) * ph; };

  svg << "<text x='" << FormatFixed(ox + kLeft + pw / 2, 2) << "' y='22' text-anchor='middle' font-size='15' "
      << "font-weight='bold'>" << Escape(panel.title) << "</text>\n";
  svg << "<rect x='" << FormatFixed(ox + kLeft, 2) << "' y='" << FormatFixed(kTop, 2) << "' width='" << FormatFixed(pw, 2) << "' height='"
      << FormatFixed(ph, 2) << "' fill='none' stroke='#333'/>\n";
  for (double t : xticks) {
    svg << "<line x1='" << FormatFixed(pxl(t), 2) << "' y1='" << FormatFixed(kTop, 2) << "' x2='" << FormatFixed(pxl(t), 2) << "' y2='"
        << FormatFixed(kTop + ph, 2) << "' stroke='#ddd'/>\n";
    svg << "<text x='" << FormatFixed(pxl(t), 2) << "' y='" << FormatFixed(kTop + ph + 16, 2) << "' text-anchor='middle' "
        << "font-size='11'>" << (panel.log_x ? LogTickLabel(t) : TickLabel(t, xstep)) << "</text>\n";
  }
  for (double t = ymin; t <= tick_top + ystep * 1e-6; t += ystep) {
    svg << "<line x1='" << FormatFixed(ox + kLeft, 2) << "' y1='" << FormatFixed(py(t), 2) << "' x2='" << FormatFixed(ox + kLeft + pw, 2)
        << "' y2='" << FormatFixed(py(t), 2) << "' stroke='#ddd'/>\n";
    svg << "<text x='" << FormatFixed(ox + kLeft - 6, 2) << "' y='" << FormatFixed(py(t) + 4, 2) << "' text-anchor='end' "
        << "font-size='11'>" << TickLabel(t, ystep) << "</text>\n";
  }
  if (any_inf) {
    svg << "<line x1='" << FormatFixed(ox + kLeft, 2) << "' y1='" << FormatFixed(py(y_inf), 2) << "' x2='" << FormatFixed(ox + kLeft + pw, 2)
        << "' y2='" << FormatFixed(py(y_inf), 2) << "' stroke='#999' stroke-dasharray='2,3'/>\n";
    svg << "<text x='" << FormatFixed(ox + kLeft - 6, 2) << "' y='" << FormatFixed(py(y_inf) + 4, 2)
        << "' text-anchor='end' font-size='11'>inf</text>\n";
    svg << "<text x='" << FormatFixed(ox + kLeft + 4, 2) << "' y='" << FormatFixed(py(y_inf) - 4, 2) << "' font-size='10' fill='#666'>"
        << Escape(panel.infinity_label) << "</text>\n";
  }
  svg << "<text x='" << FormatFixed(ox + kLeft + pw / 2, 2) << "' y='" << FormatFixed(kPanelH - 12, 2)
      << "' text-anchor='middle' font-size='13'>" << Escape(panel.x_label) << "</text>\n";
  svg << "<text transform='translate(" << FormatFixed(ox + 18, 2) << "," << FormatFixed(kTop + ph / 2, 2)
      << ") rotate(-90)' text-anchor='middle' font-size='13'>" << Escape(panel.y_label) << "</text>\n";

  int legend_row = 0;
  for (size_t si = 0; si < panel.series.size(); ++si) {
    const PlotSeries& s = panel.series[si];
    const size_t ci = s.color >= 0 ? static_cast<size_t>(s.color) : si;
    const std::string colour = s.css_color.empty() ? kPalette[ci % std::size(kPalette)] : s.css_color;
    std::string points;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const bool inf_y = any_inf && std::isinf(s.y[i]) && s.y[i] > 0;
      if (!std::isfinite(xv(s.x[i])) || (!std::isfinite(s.y[i]) && !inf_y)) continue;
      points += FormatFixed(px(s.x[i]), 2) + "," + FormatFixed(py(s.y[i]), 2) + " ";
      if (s.markers_only)
        svg << "<rect x='" << FormatFixed(px(s.x[i]) - 4, 2) << "' y='" << FormatFixed(py(s.y[i]) - 4, 2)
            << "' width='8' height='8' fill='" << colour << "'/>\n";
      else
        svg << "<circle cx='" << FormatFixed(px(s.x[i]), 2) << "' cy='" << FormatFixed(py(s.y[i]), 2) << "' r='2.5' fill='" << colour
            << "'/>\n";
    }
    if (!s.markers_only && !points.empty())
      svg << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.6'"
          << (s.dashed ? " stroke-dasharray='" + s.dash + "'" : std::string()) << " points='" << points << "'/>\n";
    if (!s.in_legend) continue;
    const double ly = kTop + 8 + 16 * static_cast<double>(legend_row++);
    const double lx = ox + kLeft + pw + 12;
    if (s.markers_only)
      svg << "<rect x='" << FormatFixed(lx + 6, 2) << "' y='" << FormatFixed(ly - 4, 2) << "' width='8' height='8' fill='" << colour
          << "'/>\n";
    else
      svg << "<line x1='" << FormatFixed(lx, 2) << "' y1='" << FormatFixed(ly, 2) << "' x2='" << FormatFixed(lx + 20, 2) << "' y2='" << FormatFixed(ly, 2)
          << "' stroke='" << colour << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='" + s.dash + "'" : std::string())
          << "/>\n";
    svg << "<text x='" << FormatFixed(lx + 25, 2) << "' y='" << FormatFixed(ly + 4, 2) << "' font-size='11'>" << Escape(s.label)
        << "</text>\n";
  }
}

}  // namespace

std::string RenderSvgPlot(const std::vector<PlotPanel>& panels) {
  std::ostringstream svg;
  const double width = kPanelW * static_cast<double>(std::max<size_t>(1, panels.size()));
  svg << "<?xml version='1.0' encoding='UTF-8'?>\n"
      << "<svg xmlns='http://www.w3.org/2000/svg' width='" << FormatFixed(width, 2) << "' height='" << FormatFixed(kPanelH, 2)
      << "' viewBox='0 0 " << FormatFixed(width, 2) << " " << FormatFixed(kPanelH, 2) << "' font-family='sans-serif'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  for (size_t i = 0; i < panels.size(); ++i) RenderPanel(svg, panels[i], kPanelW * static_cast<double>(i));
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace fba::cli
