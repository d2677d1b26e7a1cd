// Deliberate defects, one for each kind of check kept: the static analysis
// (scripts/lib/static_analysis.sh) runs clang-tidy and cppcheck on this file
// first and fails unless each reports every finding named in an "expect" line.
// Not part of any build.
#include <cstdint>

namespace bad {

// expect clang-tidy: cppcoreguidelines-virtual-class-destructor
class Sensor {
public:
    virtual double read() = 0;
    ~Sensor() = default;
};

// expect clang-tidy: cppcoreguidelines-pro-type-member-init
// expect cppcheck: uninitMemberVar
struct Sample {
    Sample() {}
    double value;
};

double mean_of(std::int32_t sum, std::int32_t n) {
    // expect clang-tidy: bugprone-integer-division
    return static_cast<double>(sum / n) * 1.0;
}

std::int16_t counts(double metres) {
    // expect clang-tidy: cppcoreguidelines-narrowing-conversions
    std::int16_t c = 0;
    c += metres * 1e4;
    return c;
}

std::int32_t last(std::int32_t n) {
    // expect clang-tidy: cppcoreguidelines-init-variables
    std::int32_t total;
    total = n;
    std::int32_t table[4] = {1, 2, 3, 4};
    // expect cppcheck: arrayIndexOutOfBounds
    return table[4] + total;
}

// expect clang-tidy: misc-no-recursion
std::uint64_t factorial(std::uint64_t n) {
    return n < 2 ? 1 : n * factorial(n - 1);
}

}  // namespace bad
