#include "threads/spread_thread.hpp"

#include <pthread.h>
#include <sched.h>

#include <cerrno>
#include <exception>
#include <system_error>
#include <utility>

namespace halftruck::host {

struct SpreadThread::State {
    std::function<void()> body;
    cpu_set_t allowed{};
    bool restore = false;  // started on one CPU: let it run on every allowed one again
    pthread_t thread{};
    bool joinable = false;
    int first_cpu = -1;
    int first_allowed_cpus = 0;
};

namespace {

void* run(void* arg) {
    auto* s = static_cast<SpreadThread::State*>(arg);
    s->first_cpu = sched_getcpu();
    cpu_set_t start;
    CPU_ZERO(&start);
    if (sched_getaffinity(0, sizeof start, &start) == 0) s->first_allowed_cpus = CPU_COUNT(&start);
    if (s->restore) sched_setaffinity(0, sizeof s->allowed, &s->allowed);
    try {
        s->body();
    } catch (...) {
        std::terminate();  // as std::thread: an exception must not leave a thread's body
    }
    return nullptr;
}

// The k-th allowed CPU after `from` (k >= 1), counting upward round the set
// and past the end again; -1 when no CPU but `from` is allowed.
int kth_after(const cpu_set_t& allowed, int from, unsigned k) {
    const int others = CPU_COUNT(&allowed) - (CPU_ISSET(from, &allowed) ? 1 : 0);
    if (others <= 0) return -1;
    unsigned want = (k - 1) % static_cast<unsigned>(others);
    for (int step = 1; step < CPU_SETSIZE; ++step) {
        const int cpu = (from + step) % CPU_SETSIZE;
        if (!CPU_ISSET(cpu, &allowed)) continue;
        if (want == 0) return cpu;
        --want;
    }
    return -1;
}

}  // namespace

SpreadThread::SpreadThread(unsigned k, std::function<void()> body) : state_(std::make_unique<State>()) {
    state_->body = std::move(body);
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0)
        throw std::system_error(EAGAIN, std::generic_category(), "pthread_attr_init");
    bool placed = false;
    const int here = sched_getcpu();
    if (k > 0 && here >= 0 && sched_getaffinity(0, sizeof state_->allowed, &state_->allowed) == 0) {
        const int cpu = kth_after(state_->allowed, here, k);
        if (cpu >= 0) {
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(cpu, &one);
            placed = pthread_attr_setaffinity_np(&attr, sizeof one, &one) == 0;
        }
    }
    state_->restore = placed;
    int made = pthread_create(&state_->thread, &attr, run, state_.get());
    if (made != 0 && placed) {  // that CPU refused (a cpuset changed under us): anywhere will do
        state_->restore = false;
        made = pthread_create(&state_->thread, nullptr, run, state_.get());
    }
    pthread_attr_destroy(&attr);
    if (made != 0) throw std::system_error(made, std::generic_category(), "pthread_create");
    state_->joinable = true;
}

SpreadThread::SpreadThread(SpreadThread&& other) noexcept = default;

SpreadThread::~SpreadThread() {
    join();
}

int SpreadThread::first_cpu() const {
    return state_ ? state_->first_cpu : -1;
}

int SpreadThread::first_allowed_cpus() const {
    return state_ ? state_->first_allowed_cpus : 0;
}

void SpreadThread::join() {
    if (state_ && state_->joinable) {
        pthread_join(state_->thread, nullptr);
        state_->joinable = false;
    }
}

}  // namespace halftruck::host
