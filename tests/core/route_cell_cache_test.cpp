// A wheel that keeps its cell of a route across lookups (RouteCellCache,
// RoadSource::at(x, cache)) gets, bit for bit, what a lookup without it gets,
// however it moves: small steps, standing, backwards, jumps, out of the window
// and back, onto a sample and a unit either side of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <vector>

#include "halftruck/road/road_source.hpp"
#include "halftruck/road/route_lookup.hpp"

namespace halftruck {
namespace {

using Fixed = FixedScalar<SaturateOnOverflow>;

struct CacheRoute {
    std::vector<std::int16_t> counts;
    CompactRoute route{};
    // Heights of a sine and a grade (from `grade_from_m` on), in counts.
    CacheRoute(double spacing_m, double begin_m, std::size_t n, double quantum_m, double grade = 0.0,
               double grade_from_m = 0.0) {
        for (std::size_t i = 0; i < n; ++i) {
            const double x = spacing_m * static_cast<double>(i);
            const double z = 0.05 * std::sin(0.9 * x) + (x > grade_from_m ? grade * (x - grade_from_m) : 0.0);
            counts.push_back(static_cast<std::int16_t>(std::lround(z / quantum_m)));
        }
        route.counts = counts.data();
        route.count = n;
        route.spacing_m = spacing_m;
        route.quantum_m = quantum_m;
        route.begin_m = begin_m;
    }
};

template <typename Q>
bool same_bits(Q a, Q b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Where a wheel goes: every kind of move from `from_m` over the window and
// beyond it on both sides, plus the samples and a unit either side of each.
std::vector<RoadPosition> walk(const CompactRoute& r, double from_m, double to_m) {
    std::vector<RoadPosition> out;
    const RoadPosition unit = RoadPosition::from_units(1);
    RoadPosition x(from_m - 2.0);
    std::uint32_t seed = 12345;
    const auto next = [&seed]() {
        seed = seed * 1664525u + 1013904223u;
        return seed >> 8;
    };
    for (int i = 0; i < 40000; ++i) {
        const std::uint32_t kind = next() % 100;
        double step_m = 0.0083;                              // 30 km/h at 1 ms
        if (kind < 20) step_m = 0.025;                       // 90 km/h
        if (kind >= 20 && kind < 30) step_m = 0.0;           // standing
        if (kind >= 30 && kind < 40) step_m = -0.004;        // backwards
        if (kind >= 40 && kind < 45) step_m = 0.0001;        // crawling
        if (kind >= 45 && kind < 47) step_m = r.spacing_m;   // a whole cell
        if (kind >= 47 && kind < 49) step_m = -r.spacing_m;  // and back
        x += RoadPosition(step_m);
        if (kind == 49) x = RoadPosition(from_m + (to_m - from_m) * (next() % 1000) / 1000.0);   // a jump
        if (kind == 50) x = RoadPosition(from_m) + RoadPosition::from_units(next() % 3) - unit;  // the start
        if (kind == 51) x = RoadPosition(to_m) + RoadPosition::from_units(next() % 3) - unit;    // the end
        if (x > RoadPosition(to_m + 3.0)) x = RoadPosition(from_m - 1.0);
        out.push_back(x);
    }
    for (std::size_t i = 0; i < r.count; ++i) {
        const RoadPosition sample(r.begin_m + r.spacing_m * static_cast<double>(i));
        for (RoadPosition p : {sample - unit, sample, sample + unit, sample + unit, sample - unit})
            out.push_back(p);
    }
    return out;
}

// The wheel's lookups with its cache against lookups without; how many found
// the wheel still in its cell.
template <typename S>
std::size_t expect_cache_is_invisible(const CompactRoute& r, double from_m, double to_m) {
    using P = Position<S>;
    const auto road = RoadSource<S>::route(&r, P(from_m), P(to_m));
    EXPECT_EQ(road.check(), RoadStatus::ok);
    typename RoadSource<S>::WheelCache cache{};
    std::size_t hits = 0;
    for (const RoadPosition x : walk(r, from_m, to_m)) {
        const bool kept = static_cast<std::uint64_t>((x - cache.from).units()) < cache.width;
        hits += kept ? 1 : 0;
        const RoadPoint<S> cached = road.at(x, cache);
        const RoadPoint<S> plain = road.at(x);
        EXPECT_TRUE(same_bits(cached.elevation_m, plain.elevation_m)) << static_cast<double>(x);
        EXPECT_TRUE(same_bits(cached.slope, plain.slope)) << static_cast<double>(x);
        if (::testing::Test::HasFailure()) break;
    }
    return hits;
}

TEST(RouteCellCache, AWheelGetsWhatALookupGets) {
    const CacheRoute five_cm(0.05, 0.0, 2001, 1e-4);
    const CacheRoute odd(0.0137, -250.5, 3000, 2e-4);  // no binary fraction, a negative begin
    const CacheRoute graded(0.05, -3.0, 3001, 1e-4, 0.04, 30.0);
    for (const auto& [r, from, to] : {std::tuple{&five_cm, 0.0, 100.0}, std::tuple{&five_cm, 12.34, 56.7},
                                      std::tuple{&odd, -250.5, -210.0}, std::tuple{&odd, -240.0, -211.0},
                                      std::tuple{&graded, 60.0, 110.0}, std::tuple{&graded, 25.0123, 33.3377},
                                      std::tuple{&graded, 100.0, graded.route.end_m()}}) {
        SCOPED_TRACE(testing::Message() << "window " << from << " to " << to);
        // Most lookups find the wheel where it was (the walk is mostly small moves).
        const std::size_t fixed_hits = expect_cache_is_invisible<Fixed>(r->route, from, to);
        const std::size_t float_hits = expect_cache_is_invisible<float>(r->route, from, to);
        EXPECT_GT(fixed_hits, 10000u);
        EXPECT_EQ(fixed_hits, float_hits);
    }
}

TEST(RouteCellCache, NoCellKeptOffTheGridsFastPath) {
    // A spacing of 0.5 m or more: coarser units, looked up in full every time.
    const CacheRoute wide(0.75, 1000.0, 400, 5e-3);
    EXPECT_EQ(expect_cache_is_invisible<Fixed>(wide.route, 1000.0, 1290.0), 0u);
    EXPECT_EQ(expect_cache_is_invisible<float>(wide.route, 1010.0, 1290.0), 0u);
    // The double build has no grid: the cache is not used.
    const CacheRoute five_cm(0.05, 0.0, 2001, 1e-4);
    const auto d = RoadSource<double>::route(&five_cm.route, 0.0, 100.0);
    RoadSource<double>::WheelCache cache{};
    for (double x = -1.0; x < 101.0; x += 0.0173) {
        EXPECT_EQ(d.at(x, cache).elevation_m, d.at(x).elevation_m) << x;
        EXPECT_EQ(cache.width, 0u);
    }
}

struct CacheTally {
    static inline std::uint64_t count = 0;
    static void add() { ++count; }
};
using CountedCacheScalar = FixedScalar<CountSaturations<CacheTally>>;

TEST(RouteCellCache, SaturationsAreCountedAsWithoutIt) {
    // Slopes of +-3 m/m and more every few cells (beyond the slope format's range
    // at 5 mm counts a centimetre): those cells are not kept, so each lookup
    // there saturates and is counted, as without the cache.
    std::vector<std::int16_t> counts;
    for (int i = 0; i < 2000; ++i) counts.push_back(static_cast<std::int16_t>(i % 7 == 3 ? 30000 : 0));
    CompactRoute r{};
    r.counts = counts.data();
    r.count = counts.size();
    r.spacing_m = 0.01;
    r.quantum_m = 5e-3;
    using P = Position<CountedCacheScalar>;
    const auto road = RoadSource<CountedCacheScalar>::route(&r, P(0.0), P(19.0));
    ASSERT_EQ(road.check(), RoadStatus::ok);
    RoadSource<CountedCacheScalar>::WheelCache cache{};
    std::uint64_t with = 0, without = 0;
    for (const RoadPosition x : walk(r, 0.0, 19.0)) {
        CacheTally::count = 0;
        const RoadPoint<CountedCacheScalar> cached = road.at(x, cache);
        with += CacheTally::count;
        CacheTally::count = 0;
        const RoadPoint<CountedCacheScalar> plain = road.at(x);
        without += CacheTally::count;
        ASSERT_EQ(cached.elevation_m.raw(), plain.elevation_m.raw()) << static_cast<double>(x);
        ASSERT_EQ(cached.slope.raw(), plain.slope.raw()) << static_cast<double>(x);
    }
    EXPECT_GT(without, 1000u);
    EXPECT_EQ(with, without);
}

}  // namespace
}  // namespace halftruck
