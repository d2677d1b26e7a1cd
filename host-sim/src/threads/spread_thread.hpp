// A worker thread that starts on another core than the thread creating it.
//
// Linux puts a new thread on its creator's CPU and moves it only when it next
// balances the load: on the 2-vCPU VM the benchmarks run on, a limit search's
// second thread shared its creator's core for up to 4 ms of a 10 ms search
// (docs/performance.md, "Threads that start on a core of their own"). This one
// starts on a CPU of its own (glibc sets the affinity before the thread first
// runs), then lets itself run on every CPU it was allowed again, so from its
// first instruction on the scheduler treats it as any other thread.
#pragma once

#include <functional>
#include <memory>

namespace halftruck::host {

class SpreadThread {
public:
    // The k-th worker (k >= 1) of the calling thread: started on the k-th CPU
    // of the process's allowed ones after the caller's (round the set), or
    // where the system puts it when that cannot be had. Throws
    // std::system_error when no thread can be made, as std::thread does.
    SpreadThread(unsigned k, std::function<void()> body);
    SpreadThread(SpreadThread&&) noexcept;
    SpreadThread& operator=(SpreadThread&&) = delete;
    SpreadThread(const SpreadThread&) = delete;
    SpreadThread& operator=(const SpreadThread&) = delete;
    ~SpreadThread();  // joins

    void join();
    // The CPU the thread's first instruction ran on (before it allowed itself
    // every CPU again, after which the scheduler may move it at once); -1
    // until it has run. Read after join().
    int first_cpu() const;
    // How many CPUs it was allowed at its first instruction: 1 when it was
    // placed, before it allowed itself every CPU again. Read after join().
    int first_allowed_cpus() const;

    struct State;

private:
    std::unique_ptr<State> state_;
};

}  // namespace halftruck::host
