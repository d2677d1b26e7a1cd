// Profilometer files in UMTRI's ERD format (RoadRuf, ProVAL): a text header
// (the file's kind, the data layout, channel names and units, "END"), then the
// data as text in the same file or as binary in a ".bin" companion.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "road/road_csv.hpp"

namespace halftruck::host {

struct ErdFile {
    std::string source_name;
    std::string title;                             // TITLE, when given
    bool binary = false;                           // the data are in the .bin companion
    std::string data_name;                         // where the data were read from
    std::size_t samples = 0;                       // per channel
    double spacing_m = 0.0;                        // the interval, converted from its unit (XUNITS)
    std::vector<std::string> names;                // SHORTNAM per channel ("channel N" when not given)
    std::vector<std::string> units;                // UNITSNAM per channel, as written
    std::vector<std::vector<double>> elevation_m;  // per channel, converted to metres
};

// Reads the companion binary part: given its path, its bytes.
using ErdDataLoader = std::function<std::string(const std::string& path)>;

// Line 1 "ERDFILEV2...", line 2 "NCHAN, NPTS, STORAGE, 1, BYTES, INTERVAL[, ...]"
// (STORAGE -1: text after END; otherwise binary, BYTES 4 for IEEE float32 or
// 8 for float64, little endian, rows of NCHAN values), keyword lines (8
// characters, then 8-character fields per channel: SHORTNAM, UNITSNAM; XUNITS
// or GENUNITS the interval's unit), "END". InputError naming the file and the
// line (header, text data) or byte offset (binary data), the field and the
// value for anything else: unknown units, counts that do not match, values
// that are not finite numbers, sizes beyond 5e7 values (bounded before anything
// is allocated).
ErdFile parse_erd(const std::string& bytes, const std::string& source_name, const ErdDataLoader& loader);
ErdFile read_erd(const std::string& path);

// The profile of one channel: by its name (SHORTNAM, any letter case) or its
// number 1..NCHAN; none given is the only channel, or an InputError listing
// them when there are several.
RoadProfile erd_profile(const ErdFile& erd, const std::optional<std::string>& channel);
std::size_t erd_channel_index(const ErdFile& erd, const std::optional<std::string>& channel);

// Where the binary part of `path` is: the header's name with ".bin" for its
// extension (or appended, if it has none).
std::string erd_binary_path(const std::string& path);

}  // namespace halftruck::host
