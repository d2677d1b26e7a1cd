// A few lines of text for the target's console, without printf (newlib's printf
// would pull the heap in): strings, whole numbers and fixed-point decimals.
#pragma once

#include <cstdint>

namespace halftruck::selftest {

class Line {
public:
    Line& text(const char* s) {
        while (*s && n_ + 1 < sizeof buf_) buf_[n_++] = *s++;
        buf_[n_] = '\0';
        return *this;
    }
    Line& integer(std::int64_t v) {
        char digits[24];
        int k = 0;
        const bool negative = v < 0;
        std::uint64_t m = negative ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
        do {
            digits[k++] = static_cast<char>('0' + m % 10);
            m /= 10;
        } while (m != 0 && k < 23);
        if (negative) text("-");
        while (k > 0) {
            const char one[2] = {digits[--k], '\0'};
            text(one);
        }
        return *this;
    }
    // v with `places` decimals, rounded.
    Line& decimal(double v, int places) {
        std::int64_t scale = 1;
        for (int i = 0; i < places; ++i) scale *= 10;
        const double scaled = v * static_cast<double>(scale);
        const auto r = static_cast<std::int64_t>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
        const std::uint64_t m = r < 0 ? 0 - static_cast<std::uint64_t>(r) : static_cast<std::uint64_t>(r);
        if (r < 0) text("-");
        integer(static_cast<std::int64_t>(m / static_cast<std::uint64_t>(scale)));
        if (places > 0) {
            text(".");
            std::uint64_t frac = m % static_cast<std::uint64_t>(scale);
            for (std::int64_t div = scale / 10; div > 0; div /= 10) {
                const char one[2] = {static_cast<char>('0' + frac / static_cast<std::uint64_t>(div)), '\0'};
                text(one);
                frac %= static_cast<std::uint64_t>(div);
            }
        }
        return *this;
    }
    const char* c_str() const { return buf_; }

private:
    char buf_[200] = {};
    unsigned n_ = 0;
};

}  // namespace halftruck::selftest
