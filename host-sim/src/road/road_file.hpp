// Reading a road file of either kind into a longitudinal profile: a CSV profile
// as it is, an OpenCRG surface through one wheel track or the mean of a band;
// then, if asked, detrended and enveloped.
#pragma once

#include <optional>
#include <string>

#include "road/road_csv.hpp"

namespace halftruck::host {

struct RoadFileOptions {
    std::optional<double> track_v_m;                    // OpenCRG: lateral offset of the wheel track
    std::optional<std::pair<double, double>> band_v_m;  // OpenCRG: mean over v1..v2 instead
    std::optional<std::string> channel;                 // ERD: the profile channel, by name or number
    bool detrend = false;
    std::optional<double> envelope_m;  // contact-patch length for enveloping
    bool follow_grade = false;         // on its run-up grade, its run-out continued (follow_grade())
};

struct RoadFile {
    RoadProfile profile;
    std::string description;     // what was read and how, for reports
    double run_out_grade = 0.0;  // --follow-grade: the grade beyond its last sample (m/m)
};

// By the file's ending: .csv, .crg, .erd (a profilometer file, its data as
// text or in a .bin beside it) or .txt (a profiler's plain text export, its
// columns named with their units: profile_text.hpp). InputError for any other ending, for OpenCRG
// options given with another kind, --channel with a file that has no
// channels, and for both --track-v and --band.
RoadFile read_road_file(const std::string& path, const RoadFileOptions& options);

// By the file's ending, in any letter case, as read_road_file decides.
bool is_opencrg_file(const std::string& path);
bool is_erd_file(const std::string& path);
bool is_profile_text_file(const std::string& path);

// "V1:V2" as given to --band.
std::pair<double, double> parse_band(const std::string& text);

}  // namespace halftruck::host
