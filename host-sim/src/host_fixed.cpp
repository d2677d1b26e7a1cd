#include "host_fixed.hpp"

namespace halftruck::host {

namespace {
// One tool run is one thread: a plain counter, reset at the start of each run.
std::uint64_t& saturations() {
    static std::uint64_t n = 0;
    return n;
}
}  // namespace

void HostSaturations::add() {
    ++saturations();
}
std::uint64_t HostSaturations::count() {
    return saturations();
}
void HostSaturations::reset() {
    saturations() = 0;
}

}  // namespace halftruck::host
