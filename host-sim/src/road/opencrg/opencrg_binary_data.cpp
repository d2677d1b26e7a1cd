#include <cmath>
#include <cstdint>
#include <cstring>

#include "cli/input_error.hpp"
#include "road/opencrg/opencrg_payload.hpp"

namespace halftruck::host::crg {
namespace {

constexpr std::size_t kBinaryRecordBytes = 80;  // bytes of a binary record

std::size_t padded(std::size_t n) {
    return (n + kBinaryRecordBytes - 1) / kBinaryRecordBytes * kBinaryRecordBytes;
}

// The big-endian IEEE number of `width` (4 or 8) bytes at `p`.
double big_endian(const char* p, std::size_t width) {
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < width; ++i) bits = bits << 8 | static_cast<unsigned char>(p[i]);
    if (width == 8) {
        double d = 0.0;
        std::memcpy(&d, &bits, sizeof d);
        return d;
    }
    const auto bits32 = static_cast<std::uint32_t>(bits);
    float f = 0.0f;
    std::memcpy(&f, &bits32, sizeof f);
    return static_cast<double>(f);
}

bool all_nan(const char* data, std::size_t row, const ChannelDefs& defs, std::size_t width) {
    for (std::size_t c = 0; c < defs.channels; ++c)
        if (!std::isnan(big_endian(data + (row * defs.channels + c) * width, width))) return false;
    return true;
}

}  // namespace

Payload read_binary_payload(std::string_view bytes, const HeaderBlocks& blocks, const ChannelDefs& defs,
                            const GridLayout& layout, const std::string& source) {
    Payload out;
    out.source = source;
    out.binary = true;
    out.channels = defs.channels;
    out.first = blocks.data_offset;
    out.width = defs.double_precision() ? 8 : 4;
    const std::size_t row_bytes = defs.channels * out.width;
    const std::size_t size = bytes.size() - blocks.data_offset;
    const char* data = bytes.data() + blocks.data_offset;
    const std::string at = source + ": binary data: " + std::to_string(size) +
                           " bytes after the header at byte " + std::to_string(blocks.data_offset);
    const std::string row_shape =
        " x " + std::to_string(defs.channels) + " channels of " + std::to_string(out.width) + " bytes";
    if (size == 0) throw InputError(at + ": no road data");
    if (layout.rows) {
        out.rows = *layout.rows;  // rows x channels <= kMaxValues, so no overflow here
        const std::size_t expected = padded(out.rows * row_bytes);
        if (size != expected)
            throw InputError(at + ", but the header declares " + layout.rows_text + row_shape + " (" +
                             std::to_string(out.rows * row_bytes) + " bytes, " + std::to_string(expected) +
                             " padded to 80-byte records): " +
                             (size < expected ? "the data are cut short" : "more data than declared"));
    } else {
        if (size % kBinaryRecordBytes != 0)
            throw InputError(at +
                             ": not a whole number of 80-byte records (REFERENCE_LINE_END_U is not given, "
                             "so the rows are counted from the size)");
        if (size / row_bytes > kMaxValues / defs.channels)
            throw InputError(at + ": more than the " + std::to_string(kMaxValues) +
                             " values this reader accepts");
        // Padding may hold whole rows of NaN (rows shorter than a record): as
        // the MATLAB API does, the rows end at the last that is not all NaN.
        out.rows = size / row_bytes;
        while (out.rows > 0 && padded((out.rows - 1) * row_bytes) == size &&
               all_nan(data, out.rows - 1, defs, out.width))
            --out.rows;
        if (out.rows == 0 || padded(out.rows * row_bytes) != size)
            throw InputError(at + ": not whole rows of" + row_shape + " padded to 80-byte records");
    }
    const std::size_t count = out.rows * defs.channels;
    out.values.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
        const double v = big_endian(data + k * out.width, out.width);
        if (std::isinf(v))
            throw InputError(out.location(k / defs.channels, k % defs.channels) + " (row " +
                             std::to_string(k / defs.channels + 1) + ", channel " +
                             std::to_string(k % defs.channels + 1) + "): the value is infinite");
        out.values.push_back(v);
    }
    for (std::size_t k = count; k < size / out.width; ++k)
        if (!std::isnan(big_endian(data + k * out.width, out.width)))
            throw InputError(source + ": binary data at byte " +
                             std::to_string(blocks.data_offset + k * out.width) +
                             ": a number after the last of the " + std::to_string(out.rows) +
                             " rows, where only NaN padding may be: more data than the header declares");
    return out;
}

}  // namespace halftruck::host::crg
