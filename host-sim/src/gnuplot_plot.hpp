// PNG plots drawn by gnuplot (Debian's gnuplot-nox), fed data through a
// temporary file. Missing gnuplot is a clear error, never a silent no-plot.
#pragma once

#include <string>
#include <vector>

namespace halftruck::host {

struct PlotSeries {
    std::string title;
    std::vector<double> x;
    std::vector<double> y;
    std::string style = "lines";  // gnuplot's "with" clause, e.g. "linespoints"
};

struct PlotSpec {
    std::string title;
    std::string x_label;
    std::string y_label;
    std::vector<PlotSeries> series;
    std::vector<double> horizontal_lines;  // e.g. the 113 dB comfort limit
    std::string horizontal_label;
    int width_px = 900;
    int height_px = 560;
};

// Throws InputError when gnuplot is missing or fails, naming the output file
// and quoting gnuplot's own first complaint.
void write_png_plot(const PlotSpec& spec, const std::string& png_path);

// Checks, before any work, that a plot could be written there: gnuplot is
// installed and the file can be created. InputError otherwise.
void check_plot_target(const std::string& png_path);

bool gnuplot_available();

}  // namespace halftruck::host
