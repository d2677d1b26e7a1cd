#include "plot/iri_plot.hpp"

#include <cstdio>
#include <fstream>

#include "cli/input_error.hpp"
#include "map/map_image.hpp"
#include "plot/gnuplot_plot.hpp"

namespace halftruck::host {

void write_iri_plot(const RoadProfile& profile, const IriResult& iri, const std::string& road_name,
                    const std::vector<LimitSegment>& limits, const std::string& plot_path) {
    const PlotFormat format = plot_format_of(plot_path);
    PlotWorkspace ws;
    const std::string profile_data = ws.file("profile.dat"), iri_data = ws.file("iri.dat");
    const std::string limit_data = ws.file("limit.dat");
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
    script += "set output '" + ws.image() + "'\n";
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
    draw_plot(ws, script, plot_path);
}

}  // namespace halftruck::host
