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
  bool markers_only = false; // baselines: single points, no line
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
};

// Lays out the panels side by side in one SVG document.
std::string RenderSvgPlot(const std::vector<PlotPanel>& panels);

}  // namespace fba::cli
