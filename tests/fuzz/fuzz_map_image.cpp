// libFuzzer target: any bytes as a comfort-limit map image, opened against a
// fixed 100 m route (`halftruck map --check-image` reads such files from
// users), as given and with its CRC made right. open() must refuse or accept without reading out of bounds;
// once accepted, every lookup in range answers a valid cell and every mass an answer, and lookups out of
// range answer invalid.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "halftruck/limit/comfort_limit_map.hpp"

namespace {

void check(const std::vector<std::uint8_t>& bytes) {
    static const std::vector<std::int16_t> counts(2001, 0);
    halftruck::CompactRoute route;
    route.counts = counts.data();
    route.count = counts.size();
    halftruck::ComfortLimitMap map;
    const halftruck::MapStatus s = map.open(bytes.data(), bytes.size(), route);
    if (s != halftruck::MapStatus::ok) {
        if (map.is_open() || map.limit(0, 0).status != halftruck::CellStatus::invalid) std::abort();
        return;
    }
    for (std::size_t p = 0; p < map.payload_count(); ++p)
        for (std::size_t c = 0; c < map.cell_count(); ++c)
            if (map.limit(p, c).status == halftruck::CellStatus::invalid) std::abort();
    if (map.limit(map.payload_count(), 0).status != halftruck::CellStatus::invalid) std::abort();
    for (float kg : {0.0f, 1000.0f, 7000.0f, 1e6f, map.payload_mass_kg(0)}) {
        const halftruck::MapLimit l = map.lowest_for_mass(kg, 0, map.cell_count() + 5);
        if ((l.load == halftruck::LoadStatus::ok) != (l.limit.status != halftruck::CellStatus::invalid))
            std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A copy of exactly `size` bytes, so ASan sees any read past the end.
    std::vector<std::uint8_t> bytes(data, data + size);
    check(bytes);
    // The same with its CRC made right, so the checks after the CRC are fuzzed too.
    if (size >= 4) {
        const std::uint32_t crc = halftruck::crc32(bytes.data(), size - 4);
        for (int i = 0; i < 4; ++i) bytes[size - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
        check(bytes);
    }
    return 0;
}
