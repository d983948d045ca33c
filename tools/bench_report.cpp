#include "tools/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "tools/svg_plot.h"
#include "tools/text_format.h"

namespace fba::bench {
namespace {

using cli::FormatFixed;

using cli::PlotPanel;
using cli::PlotSeries;
using cli::RenderSvgPlot;

std::string Opt(const std::optional<double>& v, int decimals) { return v ? FormatFixed(*v, decimals) : ""; }

std::string Dash(std::string s) { return s.empty() ? "-" : s; }

struct TableLine {
  std::vector<std::string> cells;
  std::string note;  // an n/a row: printed after the first two cells instead of the numbers
  bool blank = false;
};

// Line styles of the codec series after the first (solid) one: error-bounded series dotted,
// others dashed.
struct LineStyle {
  const char* name;
  const char* pattern;  // SVG stroke-dasharray
};
constexpr LineStyle kDashed = {"dashed", "5,3"};
constexpr LineStyle kDotted = {"dotted", "1.5,2.5"};

const std::vector<std::string> kTableHeader = {"input",   "setting", "bytes",   "bits/fr", "kbit/s",
                                               "x zlib9", "fap max", "fap rms", "fap dB",  "psnr dB",
                                               "ssim",    "enc f/s", "dec f/s"};

}  // namespace

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string FormatTable(const BenchResult& result, const std::vector<BenchSetting>& settings) {
  std::vector<TableLine> lines;
  lines.push_back({kTableHeader, "", false});
  std::string last_input;
  for (const BenchRow& r : result.rows) {
    if (!last_input.empty() && r.input != last_input) lines.push_back({{}, "", true});
    const bool first = r.input != last_input;
    last_input = r.input;
    TableLine line;
    line.cells = {first ? r.input : "", settings[r.setting].name};
    if (r.not_available) {
      line.note = "n/a: " + *r.not_available;
    } else {
      line.cells.insert(line.cells.end(),
                        {std::to_string(r.bytes), FormatFixed(r.bits_per_frame, 1), FormatFixed(r.kbit_per_s, 3),
                         r.vs_zlib9 > 0 ? FormatFixed(r.vs_zlib9, 2) : "-", FormatFixed(r.fap_max, 0), FormatFixed(r.fap_rms, 2),
                         FormatFixed(r.fap_psnr, 1), Dash(Opt(r.psnr, 2)), Dash(Opt(r.ssim, 4)),
                         Dash(Opt(r.encode_fps, 0)), Dash(Opt(r.decode_fps, 0))});
    }
    lines.push_back(std::move(line));
  }
  std::vector<size_t> width(kTableHeader.size(), 0);
  for (const TableLine& l : lines)
    for (size_t c = 0; c < l.cells.size(); ++c) width[c] = std::max(width[c], l.cells[c].size());
  std::ostringstream out;
  for (const TableLine& l : lines) {
    if (l.blank) {
      out << "\n";
      continue;
    }
    std::string text;
    for (size_t c = 0; c < l.cells.size(); ++c) {
      const std::string& cell = l.cells[c];
      const std::string pad(width[c] - cell.size(), ' ');
      if (c > 0) text += "  ";
      text += c < 2 ? cell + pad : pad + cell;  // names left, numbers right
    }
    if (!l.note.empty()) text += "  " + l.note;
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << "\n";
  }
  return out.str();
}

std::string FullCsv(const BenchResult& result, const std::vector<BenchSetting>& settings) {
  std::ostringstream out;
  out << "input,setting,series,quant,intra_period,frames,fps,bits,bytes,bits_per_frame,kbit_s,vs_zlib9,"
         "fap_max,fap_rms,fap_psnr_db,quant_bound,psnr_db,ssim,encode_fps,decode_fps,note\n";
  for (const BenchRow& r : result.rows) {
    const BenchSetting& s = settings[r.setting];
    out << CsvField(r.input) << ',' << CsvField(s.name) << ',' << CsvField(s.series) << ','
        << (s.quant >= 0 ? std::to_string(s.quant) : "") << ','
        << (s.intra_period > 0 ? std::to_string(s.intra_period) : "") << ',' << r.frames << ',' << FormatFixed(r.fps, 3)
        << ',';
    if (r.not_available) {
      out << std::string(13, ',') << CsvField("n/a: " + *r.not_available) << "\n";  // 13 empty columns
      continue;
    }
    out << r.bits << ',' << r.bytes << ',' << FormatFixed(r.bits_per_frame, 3) << ',' << FormatFixed(r.kbit_per_s, 4) << ','
        << (r.vs_zlib9 > 0 ? FormatFixed(r.vs_zlib9, 3) : "") << ',' << FormatFixed(r.fap_max, 0) << ','
        << FormatFixed(r.fap_rms, 4) << ',' << FormatFixed(r.fap_psnr, 2) << ','
        << (s.quant > 0 ? std::to_string(r.quantiser_bound) : "") << ',' << Opt(r.psnr, 3) << ','
        << Opt(r.ssim, 5) << ',' << Opt(r.encode_fps, 0) << ',' << Opt(r.decode_fps, 0) << ",\n";
  }
  return out.str();
}

std::string SizesCsv(const BenchResult& result, const std::vector<BenchSetting>& settings) {
  std::ostringstream out;
  out << "input,setting,frames,bits,bits_per_frame\n";
  for (const BenchRow& r : result.rows) {
    out << CsvField(r.input) << ',' << CsvField(settings[r.setting].name) << ',' << r.frames << ',';
    if (r.not_available)
      out << "n/a,n/a\n";
    else
      out << r.bits << ',' << FormatFixed(r.bits_per_frame, 3) << "\n";
  }
  return out.str();
}

std::string RatePlotSvg(const BenchResult& result, const std::vector<BenchSetting>& settings) {
  // Inputs in order of appearance; the first non-baseline series is drawn solid (in the legend),
  // further codec series in the same colour, dashed, or dotted for error-bounded ones.
  std::vector<std::string> inputs, codec_series, baseline_series;
  std::vector<std::string> error_bounded_series;
  auto add_unique = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  for (const BenchRow& r : result.rows) add_unique(inputs, r.input);
  for (const BenchSetting& s : settings) {
    add_unique(s.baseline ? baseline_series : codec_series, s.series);
    if (s.error_bounded) add_unique(error_bounded_series, s.series);
  }
  auto style = [&](const std::string& series) {
    const bool dotted =
        std::find(error_bounded_series.begin(), error_bounded_series.end(), series) != error_bounded_series.end();
    return dotted ? kDotted : kDashed;
  };
  const bool have_render = std::any_of(result.rows.begin(), result.rows.end(),
                                       [](const BenchRow& r) { return r.psnr.has_value(); });

  struct Curve {
    std::vector<std::pair<double, double>> psnr, rms;  // (kbit/s, value)
  };
  std::map<std::pair<std::string, std::string>, Curve> curves;  // (input or "", series)
  for (const BenchRow& r : result.rows) {
    if (r.not_available || !(r.kbit_per_s > 0)) continue;
    const BenchSetting& s = settings[r.setting];
    Curve& c = curves[{s.baseline ? "" : r.input, s.series}];
    if (r.psnr) c.psnr.push_back({r.kbit_per_s, *r.psnr});
    c.rms.push_back({r.kbit_per_s, r.fap_rms});
  }
  auto make_series = [](const std::vector<std::pair<double, double>>& pts, std::string label) {
    std::vector<std::pair<double, double>> sorted = pts;
    std::sort(sorted.begin(), sorted.end());
    PlotSeries s;
    s.label = std::move(label);
    for (const auto& [x, y] : sorted) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
    return s;
  };
  auto build_panel = [&](bool psnr_panel) {
    PlotPanel p;
    p.log_x = true;
    p.x_label = "bitrate, kbit/s (log scale)";
    if (psnr_panel) {
      p.title = "Rendered PSNR vs bitrate";
      p.y_label = "PSNR of the render, dB (luma)";
      p.infinity_label = "lossless (PSNR = inf)";
    } else {
      p.title = "FAP error vs bitrate";
      p.y_label = "RMS error, FAP units";
    }
    for (size_t i = 0; i < inputs.size(); ++i)
      for (size_t k = 0; k < codec_series.size(); ++k) {
        auto it = curves.find({inputs[i], codec_series[k]});
        if (it == curves.end()) continue;
        PlotSeries s = make_series(psnr_panel ? it->second.psnr : it->second.rms, inputs[i]);
        s.color = static_cast<int>(i);
        s.dashed = k > 0;
        if (k > 0) s.dash = style(codec_series[k]).pattern;
        s.in_legend = k == 0;
        p.series.push_back(std::move(s));
      }
    for (size_t k = 1; k < codec_series.size(); ++k) {  // explain the dashed curves
      PlotSeries s;
      s.label = std::string(style(codec_series[k]).name) + ": " + codec_series[k];
      s.dashed = true;
      s.dash = style(codec_series[k]).pattern;
      s.css_color = "#555";
      p.series.push_back(std::move(s));
    }
    for (size_t b = 0; b < baseline_series.size(); ++b) {
      auto it = curves.find({"", baseline_series[b]});
      if (it == curves.end()) continue;
      PlotSeries s = make_series(psnr_panel ? it->second.psnr : it->second.rms,
                                 "baseline: " + baseline_series[b] + " (all inputs)");
      s.markers_only = true;
      s.color = static_cast<int>(inputs.size() + b);
      p.series.push_back(std::move(s));
    }
    return p;
  };
  std::vector<PlotPanel> panels;
  if (have_render) panels.push_back(build_panel(true));
  panels.push_back(build_panel(false));
  return RenderSvgPlot(panels);
}

}  // namespace fba::bench
