#include "plot/map_plot.hpp"

#include <cstdio>
#include <fstream>

#include "cli/input_error.hpp"
#include "map/map_image.hpp"
#include "plot/gnuplot_plot.hpp"

namespace halftruck::host {

void write_map_plot(const RouteMap& map, const CompactRoute& route, const std::string& route_name,
                    const std::string& png_path) {
    const PlotFormat format = plot_format_of(png_path);
    PlotWorkspace ws;
    const std::string profile_path = ws.file("profile.dat"), limits_path = ws.file("limits.dat");
    {
        std::ofstream out(profile_path);
        out.precision(10);
        // At most about 20 000 points: a plot's width holds no more.
        const std::size_t stride = route.count / 20000 + 1;
        for (std::size_t i = 0; i < route.count; i += stride)
            out << route.begin_m + route.spacing_m * static_cast<double>(i) << ' '
                << route.elevation_m(i) * 1000.0 << '\n';
    }
    {
        std::ofstream out(limits_path);
        out.precision(10);
        const std::vector<MapSegment> segments = map_segments(map, route);
        for (std::size_t p = 0; p < map.payloads.size(); ++p) {
            for (const MapSegment& s : segments) {
                const double v = s.limits[p].limit_kmh();
                out << s.from_m << ' ' << v << '\n' << s.to_m << ' ' << v << '\n';
            }
            out << "\n\n";
        }
    }
    std::string script = plot_terminal(format, 1400, 800);
    script += "set output '" + ws.image() + "'\n";
    char judged[96];  // the measure the limits were searched by
    if (map.metric == ComfortMetric::iso2631)
        std::snprintf(judged, sizeof judged, "ISO 2631-1 MTVV at most %g m/s^2", map.threshold);
    else
        std::snprintf(judged, sizeof judged, "peak RCL at most %g dB", map.threshold);
    script += "set multiplot layout 2,1 title 'comfort-limit map of " + gnuplot_plain(route_name) + " (" +
              judged + ")'\n";
    char xrange[96];  // the same x axis for the profile and the limit
    std::snprintf(xrange, sizeof xrange, "set xrange [%.17g:%.17g]\n", route.begin_m, route.end_m());
    script += xrange;
    script += "set grid\nset key outside right top\nset lmargin 10\nset rmargin 30\n";
    script += "set ylabel 'elevation, mm'\nplot '" + profile_path + "' with lines lw 1 title 'profile'\n";
    script += "set xlabel 'along the route, m'\nset ylabel 'comfort limit, km/h'\n";
    script += "set yrange [0:*]\nplot ";
    for (std::size_t p = 0; p < map.payloads.size(); ++p) {
        char title[96];
        std::snprintf(title, sizeof title, "%.0f kg (150 = above range)",
                      map.payloads[p].params.sprung_mass_kg);
        script += (p ? ", '" : "'") + limits_path + "' index " + std::to_string(p) +
                  " with lines lw 2 title '" + title + "'";
    }
    script += "\nunset multiplot\n";
    draw_plot(ws, script, png_path);
}

}  // namespace halftruck::host
