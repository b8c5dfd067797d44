#pragma once
// Line charts as SVG text (no dependency): a title, labelled axes with ticks, one polyline per
// series and a legend. Used for neuron outputs over time, fitness per generation and population,
// and speed per sweep value.
#include <string>
#include <vector>

namespace isee::analysis {

struct Series {
  std::string name;
  std::vector<double> x, y;  // same length
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool markers = false;  // draw a dot at each point (sweeps)
};

// Text made safe for SVG (and HTML) text and attributes.
std::string svg_escape(const std::string& text);

// Throws std::invalid_argument for series of unequal x/y length or without points.
std::string render_svg(const Chart& chart, int width = 800, int height = 450);

}  // namespace isee::analysis
