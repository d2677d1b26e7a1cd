// PNG and SVG plots drawn by gnuplot (Debian's gnuplot-nox), fed data through a
// temporary file. Missing gnuplot is a clear error, never a silent no-plot.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "io/whole_file.hpp"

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

// What a plot's file name asks for: `.png` (gnuplot's pngcairo terminal) or
// `.svg` (its svg terminal), in any letter case. InputError for any other name:
// the format follows the name, and an .svg name never holds a PNG.
enum class PlotFormat { png, svg };
PlotFormat plot_format_of(const std::string& path);

// gnuplot's `set terminal` line for the format, `width` x `height` pixels.
std::string plot_terminal(PlotFormat format, int width_px, int height_px);

// Whether `bytes` are a file of the format (PNG's signature; an SVG's <svg element).
bool is_plot_file(PlotFormat format, const std::string& bytes);
const char* plot_format_name(PlotFormat format);  // "PNG", "SVG"

// Throws InputError when gnuplot is missing or fails, naming the output file
// and quoting gnuplot's own first complaint. The format follows the name.
void write_plot(const PlotSpec& spec, const std::string& path);

// Checks, before any work, that a plot could be written there: a .png or .svg
// name, gnuplot installed, the file can be created. InputError otherwise.
void check_plot_target(const std::string& path);

bool gnuplot_available();

// The temporary files a plot is drawn through, in $TMPDIR (else /tmp), every
// name ours (the user's file names never reach a gnuplot script): removed when
// the plot is done, and by the signal handlers when the tool is interrupted
// (Ctrl-C while gnuplot draws). InputError when no directory can be made.
class PlotWorkspace {
public:
    PlotWorkspace();
    ~PlotWorkspace();
    PlotWorkspace(const PlotWorkspace&) = delete;
    PlotWorkspace& operator=(const PlotWorkspace&) = delete;
    // One more file in the workspace (a data file of the plot's), removed with the rest.
    std::string file(const std::string& name);
    const std::string& image() const { return image_; }  // where the script sets its output
    const std::string& script() const { return script_; }
    const std::string& log() const { return log_; }

private:
    std::string dir_, script_, image_, log_;
    // A deque: the signal handlers hold each name's characters by address, and
    // a deque's elements stay where they are as it grows.
    std::deque<std::string> files_;
    std::vector<std::unique_ptr<RemovedOnSignal>> on_signal_;
};

// Runs gnuplot on `script` (which must draw into ws.image()) without a shell,
// then writes its image to `path` once it is a whole file of the format the
// name asks for. InputError naming `path` and quoting gnuplot's first complaint
// when gnuplot fails or writes no such file.
void draw_plot(const PlotWorkspace& ws, const std::string& script, const std::string& path);

// Printable ASCII but quotes and backslashes, at most 120 characters: safe
// inside a gnuplot '...' string (a title naming the user's file).
std::string gnuplot_plain(const std::string& text);

}  // namespace halftruck::host
