#include "gnuplot_plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "input_error.hpp"

namespace halftruck::host {

namespace {

// gnuplot strings in single quotes: double any embedded quote.
std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void write_png_plot(const PlotSpec& spec, const std::string& png_path) {
    if (!gnuplot_available())
        throw InputError("cannot draw '" + png_path + "': gnuplot is not installed (apt-get install gnuplot-nox)");
    char data_path[] = "/tmp/halftruck-plot-XXXXXX";
    const int fd = ::mkstemp(data_path);
    if (fd < 0) throw InputError("cannot draw '" + png_path + "': no temporary file");
    ::close(fd);
    {
        std::ofstream data(data_path);
        data.precision(10);
        for (const PlotSeries& s : spec.series) {
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) data << s.x[i] << ' ' << s.y[i] << '\n';
            data << "\n\n";  // a blank pair of lines separates gnuplot data sets
        }
    }
    std::string script = "set terminal pngcairo size " + std::to_string(spec.width_px) + "," +
                         std::to_string(spec.height_px) + " font 'Sans,11'\n";
    script += "set output " + quoted(png_path) + "\n";
    script += "set title " + quoted(spec.title) + "\n";
    script += "set xlabel " + quoted(spec.x_label) + "\nset ylabel " + quoted(spec.y_label) + "\n";
    script += "set grid\nset key outside right top\n";
    script += "plot ";
    for (std::size_t i = 0; i < spec.series.size(); ++i) {
        script += (i ? ", " : "") + quoted(data_path) + " index " + std::to_string(i) + " with " +
                  spec.series[i].style + " lw 2 title " + quoted(spec.series[i].title);
    }
    for (double y : spec.horizontal_lines)
        script += ", " + std::to_string(y) + " with lines dt 2 lw 2 lc rgb 'red' title " +
                  quoted(spec.horizontal_label);
    script += "\n";

    std::FILE* pipe = ::popen("gnuplot 2>&1", "w");
    if (!pipe) throw InputError("cannot draw '" + png_path + "': cannot start gnuplot");
    std::fputs(script.c_str(), pipe);
    const int status = ::pclose(pipe);
    std::remove(data_path);
    if (status != 0) throw InputError("gnuplot failed drawing '" + png_path + "'");
}

}  // namespace halftruck::host
