// A road the host can run: an obstacle from a SPEC, or a recorded profile whose
// samples this object owns (the core's RoadSource only borrows them).
#pragma once

#include <string>
#include <vector>

#include "halftruck/road/road_source.hpp"
#include "ride/host_fixed.hpp"
#include "road/road_csv.hpp"
#include "road/road_file.hpp"
#include "road/road_spec.hpp"

namespace halftruck::host {

class HostRoad {
public:
    static HostRoad from_spec(const RoadSpec& spec);
    static HostRoad from_profile(RoadProfile profile, const std::string& source_name,
                                 const std::string& description = "");
    // Reads FILE.csv or FILE.crg (by the file's ending) with the given options.
    static HostRoad from_file(const std::string& path, const RoadFileOptions& options = {});

    // Valid as long as this HostRoad lives and is not moved.
    template <typename T = double>
    RoadSource<T> source() const;
    const std::string& description() const { return description_; }
    const char* kind_name() const;
    const RoadSpec& spec() const { return spec_; }
    const RoadProfile& profile() const { return profile_; }
    const std::string& source_name() const { return source_name_; }
    // InputError when the road does not fit the fixed-point length format.
    void check_fits_fixed_point() const;

private:
    RoadKind kind_ = RoadKind::flat;
    RoadSpec spec_{};
    RoadProfile profile_{};
    std::vector<float> elevation_f_;  // the elevations in float, for float runs (distances stay double)
    std::vector<Quantities<HostFixed>::length> elevation_q_;  // and in fixed point
    double run_out_grade_ = 0.0;   // --follow-grade: beyond the last sample (RoadSource::with_run_out_grade)
    double largest_rise_m_ = 0.0;  // largest |elevation - first elevation|, for the fixed-point range
    double largest_rise_x_m_ = 0.0;
    std::string source_name_;
    std::string description_;
};

template <>
RoadSource<double> HostRoad::source<double>() const;
template <>
RoadSource<float> HostRoad::source<float>() const;
template <>
RoadSource<HostFixed> HostRoad::source<HostFixed>() const;

}  // namespace halftruck::host
