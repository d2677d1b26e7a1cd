#include "gnuplot_plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

bool gnuplot_available() {
    return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

void check_plot_target(const std::string& png_path) {
    if (!gnuplot_available())
        throw InputError("cannot draw '" + png_path +
                         "': gnuplot is not installed (apt-get install gnuplot-nox)");
    std::FILE* probe = std::fopen(png_path.c_str(), "ab");
    if (!probe) throw InputError("cannot create '" + png_path + "': " + std::strerror(errno));
    std::fclose(probe);
}

void write_png_plot(const PlotSpec& spec, const std::string& png_path) {
    check_plot_target(png_path);
    char data_path[] = "/tmp/halftruck-plot-XXXXXX";
    const int fd = ::mkstemp(data_path);
    if (fd < 0) throw InputError("cannot draw '" + png_path + "': no temporary file");
    ::close(fd);
    const std::string log_path = std::string(data_path) + ".log";
    {
        std::ofstream data(data_path);
        data.precision(10);
        for (const PlotSeries& s : spec.series) {
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
                data << s.x[i] << ' ' << s.y[i] << '\n';
            data << "\n\n";  // a blank pair of lines separates gnuplot data sets
        }
    }
    // noenhanced: file names' underscores are not subscripts.
    std::string script = "set terminal pngcairo noenhanced size " + std::to_string(spec.width_px) + "," +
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

    // gnuplot's own output goes to a log, never onto our stdout (it may carry --json).
    std::FILE* pipe = ::popen(("gnuplot >'" + log_path + "' 2>&1").c_str(), "w");
    if (!pipe) throw InputError("cannot draw '" + png_path + "': cannot start gnuplot");
    std::fputs(script.c_str(), pipe);
    const int status = ::pclose(pipe);
    std::remove(data_path);
    std::string complaint;
    if (std::FILE* log = std::fopen(log_path.c_str(), "r")) {
        char line[256];
        while (complaint.empty() && std::fgets(line, sizeof line, log)) {
            std::string text(line);
            while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
            if (!text.empty() && text.find_first_not_of(" ^") != std::string::npos) complaint = text;
        }
        std::fclose(log);
    }
    std::remove(log_path.c_str());
    if (status != 0)
        throw InputError("gnuplot failed drawing '" + png_path + "'" +
                         (complaint.empty() ? "" : ": " + complaint));
}

}  // namespace halftruck::host
