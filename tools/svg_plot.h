// A small SVG line-chart writer for `fba bench --plot`: labelled axes with ticks, one polyline
// per series, optional point markers, and a legend. No dependencies.
#pragma once

#include <string>
#include <vector>

namespace fba::cli {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; points are drawn in the given order
  bool dashed = false;       // e.g. an error-bounded variant beside the plain curve
  std::string dash = "5,3";  // its SVG stroke-dasharray, so several variants can be told apart
  bool markers_only = false; // baselines: single points, no line
  int color = -1;            // palette index; -1: the series' position in the panel
  std::string css_color;     // overrides the palette when set, e.g. "#555"
  bool in_legend = true;     // false: e.g. a variant drawn in its sibling's colour
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  bool log_x = false;  // logarithmic x axis (points with x <= 0 are left out)
  // When set, +infinity y values (a lossless PSNR) are drawn on a line above the finite
  // range carrying this label instead of being left out.
  std::string infinity_label;
};

// Lays out the panels side by side in one SVG document.
std::string RenderSvgPlot(const std::vector<PlotPanel>& panels);

}  // namespace fba::cli
