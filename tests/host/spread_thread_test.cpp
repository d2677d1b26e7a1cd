// SpreadThread (host-sim/src/threads/spread_thread.hpp): a worker starts on
// another CPU than its creator's, and then runs where the scheduler puts it,
// as any thread; where the process has one CPU it starts there.
#include "threads/spread_thread.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <vector>

namespace halftruck::host {
namespace {

// The calling thread's allowed CPUs.
cpu_set_t allowed_cpus() {
    cpu_set_t set;
    CPU_ZERO(&set);
    EXPECT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
    return set;
}

// Where a worker first ran, and the CPUs it was allowed then.
struct WorkerSeen {
    int first_cpu = -1;
    cpu_set_t mask{};
};

TEST(SpreadThread, RunsItsBodyAndJoins) {
    std::atomic<int> runs{0};
    std::vector<SpreadThread> pool;
    for (unsigned k = 1; k <= 3; ++k) pool.emplace_back(k, [&] { ++runs; });
    for (SpreadThread& t : pool) t.join();
    EXPECT_EQ(runs.load(), 3);
    pool.clear();  // joined threads destroy without joining again
    {
        SpreadThread unjoined(1, [&] { ++runs; });
    }  // the destructor joins
    EXPECT_EQ(runs.load(), 4);
}

TEST(SpreadThread, StartsOnAnotherCpuThenRunsOnEveryAllowedOne) {
    const cpu_set_t allowed = allowed_cpus();
    if (CPU_COUNT(&allowed) < 2) GTEST_SKIP() << "one CPU: nowhere else to start";
    // The creator's CPU before and after making the worker: the same when the
    // creator did not move meanwhile (else try again: it may, the worker's
    // CPU is chosen from where it was).
    // Where it started is taken before it allows itself every CPU again: its
    // body runs after that, when the scheduler may already have moved it (to
    // its creator's CPU, idle in join: seen under ThreadSanitizer). Linux
    // alone sometimes starts a thread on the other CPU too (without the
    // placement this test's first check failed in 4 of 8 runs), so the
    // placement itself is checked as well: one CPU allowed at the start.
    int checked = 0;
    for (int attempt = 0; attempt < 100 && checked < 5; ++attempt) {
        WorkerSeen seen;
        const int before = sched_getcpu();
        SpreadThread worker(1, [&] { sched_getaffinity(0, sizeof seen.mask, &seen.mask); });
        const int after = sched_getcpu();
        worker.join();
        if (before != after) continue;
        ++checked;
        seen.first_cpu = worker.first_cpu();
        EXPECT_NE(seen.first_cpu, before) << "the worker started on its creator's CPU";
        EXPECT_EQ(worker.first_allowed_cpus(), 1) << "the worker was not placed";
        EXPECT_TRUE(CPU_ISSET(seen.first_cpu, &allowed));
        // Not left pinned: once running, every CPU its creator may use.
        EXPECT_TRUE(CPU_EQUAL(&seen.mask, &allowed))
            << CPU_COUNT(&seen.mask) << " CPUs of " << CPU_COUNT(&allowed);
    }
    EXPECT_EQ(checked, 5) << "the creator moved between CPUs in most of 100 attempts";
}

TEST(SpreadThread, WithOneAllowedCpuItStartsThere) {
    const cpu_set_t allowed = allowed_cpus();
    const int here = sched_getcpu();
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(here, &one);
    ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
    WorkerSeen seen;
    {
        SpreadThread worker(1, [&] { sched_getaffinity(0, sizeof seen.mask, &seen.mask); });
        worker.join();
        seen.first_cpu = worker.first_cpu();
    }
    ASSERT_EQ(sched_setaffinity(0, sizeof allowed, &allowed), 0);
    EXPECT_EQ(seen.first_cpu, here);
    EXPECT_TRUE(CPU_EQUAL(&seen.mask, &one)) << "a thread inherits its creator's set";
}

}  // namespace
}  // namespace halftruck::host
