#include "plot/gnuplot_plot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "cli/input_error.hpp"
#include "io/input_text.hpp"
#include "io/utf8_text.hpp"
#include "io/whole_file.hpp"

namespace halftruck::host {

namespace {

// Text shown in the plot (titles, labels), as a gnuplot single-quoted string.
// In single quotes gnuplot expands nothing (no backslash escapes, no `...`, no
// @macros): only a quote ends the string, and a doubled one stands for itself.
// A newline would end the command, so control characters never get there.
std::string shown(const std::string& text) {
    std::string out = "'";
    for (char c : text::printable_line(text)) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

// gnuplot on our script, without a shell, its output in the log. The exit
// status, or -1 when it could not be run.
int run_gnuplot(const std::string& script_path, const std::string& log_path) {
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        const int in = ::open("/dev/null", O_RDONLY);
        const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (in < 0 || log < 0) ::_exit(127);
        ::dup2(in, 0);
        ::dup2(log, 1);  // never onto our stdout: it may carry --json
        ::dup2(log, 2);
        ::execlp("gnuplot", "gnuplot", script_path.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// gnuplot's first line that says something (its complaints underline with ^).
std::string first_complaint(const std::string& log_path) {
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
    return text::printable_line(complaint);
}

bool read_whole(const std::string& path, std::string& bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

}  // namespace

PlotWorkspace::PlotWorkspace() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/halftruck-plot-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw InputError(std::string("cannot draw a plot: no temporary directory: ") + std::strerror(errno));
    dir_ = pattern;
    on_signal_.push_back(std::make_unique<RemovedOnSignal>(dir_, RemovedOnSignal::Kind::directory));
    script_ = file("plot.gp");
    image_ = file("plot.out");
    log_ = file("gnuplot.log");
}

PlotWorkspace::~PlotWorkspace() {
    for (const std::string& f : files_) std::remove(f.c_str());
    ::rmdir(dir_.c_str());
}

std::string PlotWorkspace::file(const std::string& name) {
    files_.push_back(dir_ + "/" + name);
    on_signal_.push_back(std::make_unique<RemovedOnSignal>(files_.back(), RemovedOnSignal::Kind::file));
    return files_.back();
}

void draw_plot(const PlotWorkspace& ws, const std::string& script, const std::string& path) {
    const PlotFormat format = plot_format_of(path);
    const std::string what = "cannot draw " + text::quote(path);
    {
        std::ofstream out(ws.script());
        out << script << "unset output\n";  // closes the image before gnuplot exits
        if (!out.flush()) throw InputError(what + ": cannot write its gnuplot script");
    }
    const int status = run_gnuplot(ws.script(), ws.log());
    if (status != 0) {
        const std::string complaint = first_complaint(ws.log());
        throw InputError("gnuplot failed drawing " + text::quote(path) +
                         (complaint.empty() ? "" : ": " + complaint));
    }
    // Only a plot gnuplot really wrote is copied to where the user asked.
    std::string bytes;
    if (!read_whole(ws.image(), bytes) || !is_plot_file(format, bytes))
        throw InputError(what + ": gnuplot exited without writing a" +
                         (format == PlotFormat::svg ? "n " : " ") + plot_format_name(format));
    write_whole_file(path, bytes);
}

PlotFormat plot_format_of(const std::string& path) {
    const auto dot = path.find_last_of('.');
    const auto slash = path.find_last_of('/');
    std::string ending = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                             ? std::string()
                             : path.substr(dot + 1);
    for (char& c : ending) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (ending == "png") return PlotFormat::png;
    if (ending == "svg") return PlotFormat::svg;
    throw InputError("--plot " + text::quote(path) +
                     ": the name must end in .png or .svg (the plot's format follows its name)");
}

std::string plot_terminal(PlotFormat format, int width_px, int height_px) {
    const std::string size = " size " + std::to_string(width_px) + "," + std::to_string(height_px);
    // noenhanced: underscores in titles are not subscripts.
    return format == PlotFormat::svg
               ? "set terminal svg noenhanced" + size + " font 'Sans,11' background 'white'\n"
               : "set terminal pngcairo noenhanced" + size + " font 'Sans,11'\n";
}

bool is_plot_file(PlotFormat format, const std::string& bytes) {
    if (format == PlotFormat::png) return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0;
    return bytes.find("<svg") != std::string::npos && bytes.find("</svg>") != std::string::npos;
}

const char* plot_format_name(PlotFormat format) {
    return format == PlotFormat::svg ? "SVG" : "PNG";
}

bool gnuplot_available() {
    return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

void check_plot_target(const std::string& png_path) {
    plot_format_of(png_path);
    if (!gnuplot_available())
        throw InputError("cannot draw " + text::quote(png_path) +
                         ": gnuplot is not installed (apt-get install gnuplot-nox)");
    check_writable(png_path);  // nothing left under the name: the plot comes whole, later
}

void write_plot(const PlotSpec& spec, const std::string& png_path) {
    check_plot_target(png_path);
    const PlotFormat format = plot_format_of(png_path);
    PlotWorkspace ws;
    const std::string data_path = ws.file("data.txt");
    {
        std::ofstream data(data_path);
        data.precision(10);
        for (const PlotSeries& s : spec.series) {
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
                data << s.x[i] << ' ' << s.y[i] << '\n';
            data << "\n\n";  // a blank pair of lines separates gnuplot data sets
        }
        if (!data.flush())
            throw InputError("cannot draw " + text::quote(png_path) + ": cannot write its data");
    }
    std::string script = plot_terminal(format, spec.width_px, spec.height_px);
    script += "set output '" + ws.image() + "'\n";
    script += "set title " + shown(spec.title) + "\n";
    script += "set xlabel " + shown(spec.x_label) + "\nset ylabel " + shown(spec.y_label) + "\n";
    script += "set grid\nset key outside right top\n";
    script += "plot ";
    for (std::size_t i = 0; i < spec.series.size(); ++i) {
        script += (i ? ", " : "") + std::string("'") + data_path + "' index " + std::to_string(i) + " with " +
                  spec.series[i].style + " lw 2 title " + shown(spec.series[i].title);
    }
    for (double y : spec.horizontal_lines)
        script += ", " + std::to_string(y) + " with lines dt 2 lw 2 lc rgb 'red' title " +
                  shown(spec.horizontal_label);
    script += "\n";
    draw_plot(ws, script, png_path);
}

std::string gnuplot_plain(const std::string& text) {
    std::string out;
    for (char c : text) {
        const auto u = static_cast<unsigned char>(c);
        out += (u >= 32 && u < 127 && c != '\'' && c != '\\' && c != '"') ? c : '?';
    }
    return out.substr(0, 120);
}

}  // namespace halftruck::host
