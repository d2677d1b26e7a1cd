#include "plot/iri_plot.hpp"

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/input_error.hpp"
#include "map/map_image.hpp"
#include "plot/gnuplot_plot.hpp"

namespace halftruck::host {

namespace {

struct ScratchDir {
    std::string path;
    ScratchDir() {
        char name[] = "/tmp/halftruck-iri-XXXXXX";
        if (::mkdtemp(name) == nullptr) throw InputError("cannot create a temporary directory for the plot");
        path = name;
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

}  // namespace

void write_iri_plot(const RoadProfile& profile, const IriResult& iri, const std::string& road_name,
                    const std::vector<LimitSegment>& limits, const std::string& plot_path) {
    const ScratchDir dir;
    const PlotFormat format = plot_format_of(plot_path);
    const std::string profile_data = dir.path + "/profile.dat", iri_data = dir.path + "/iri.dat";
    const std::string limit_data = dir.path + "/limit.dat";
    const std::string out_tmp = dir.path + "/iri.out", log_path = dir.path + "/gnuplot.log";
    const auto& x = profile.distance_m;
    {
        std::ofstream out(profile_data);
        out.precision(10);
        const std::size_t stride = x.size() / 20000 + 1;  // a plot's width holds no more
        for (std::size_t i = 0; i < x.size(); i += stride)
            out << x[i] << ' ' << (profile.elevation_m[i] - profile.elevation_m.front()) * 1000.0 << '\n';
    }
    {
        std::ofstream out(iri_data);
        out.precision(10);
        for (const IriSegment& s : iri.segments)
            out << s.from_m << ' ' << s.iri_m_per_km << '\n' << s.to_m << ' ' << s.iri_m_per_km << '\n';
    }
    {
        std::ofstream out(limit_data);
        out.precision(10);
        for (const LimitSegment& s : limits)
            out << s.from_m << ' ' << s.limit_kmh << '\n' << s.to_m << ' ' << s.limit_kmh << '\n';
    }
    std::string script = plot_terminal(format, 1400, limits.empty() ? 800 : 1100);
    script += "set output '" + out_tmp + "'\n";
    char title[256];
    std::snprintf(title, sizeof title, "IRI of %s: %.2f m/km overall (ASTM E1926, 80 km/h)",
                  gnuplot_plain(road_name).c_str(), iri.iri_m_per_km);
    script += "set multiplot layout " + std::string(limits.empty() ? "2" : "3") + ",1 title '" +
              std::string(title) + "'\n";
    char xrange[96];
    std::snprintf(xrange, sizeof xrange, "set xrange [%.17g:%.17g]\n", x.front(), x.back());
    script += xrange;
    script += "set grid\nset key outside right top\nset lmargin 10\nset rmargin 24\n";
    script += "set ylabel 'elevation, mm'\nplot '" + profile_data + "' with lines lw 1 title 'profile'\n";
    if (limits.empty()) script += "set xlabel 'distance, m'\n";
    script += "set ylabel 'IRI, m/km'\nset yrange [0:*]\n";
    script += "plot '" + iri_data + "' with lines lw 2 title 'IRI per segment'\n";
    if (!limits.empty()) {
        script += "set xlabel 'distance, m'\nset ylabel 'comfort limit, km/h'\n";
        script += "plot '" + limit_data + "' with lines lw 2 title 'comfort limit (map)'\n";
    }
    script += "unset multiplot\n";
    std::FILE* pipe = ::popen(("gnuplot >'" + log_path + "' 2>&1").c_str(), "w");
    if (!pipe) throw InputError("cannot draw " + gnuplot_plain(plot_path) + ": cannot start gnuplot");
    std::fputs(script.c_str(), pipe);
    const int status = ::pclose(pipe);
    std::error_code error;
    if (status != 0 || !std::filesystem::is_regular_file(out_tmp, error) || !is_plot_file(format, [&] {
            const std::vector<std::uint8_t> bytes = read_binary_file(out_tmp);
            return std::string(bytes.begin(), bytes.end());
        }())) {
        std::string complaint;
        std::ifstream log(log_path);
        std::getline(log, complaint);
        throw InputError("gnuplot drew no plot for '" + gnuplot_plain(plot_path) + "'" +
                         (complaint.empty() ? "" : ": " + gnuplot_plain(complaint)));
    }
    write_binary_file(plot_path, read_binary_file(out_tmp));
}

}  // namespace halftruck::host
