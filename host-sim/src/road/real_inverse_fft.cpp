#include "road/real_inverse_fft.hpp"

#include <fftw3.h>

#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>

namespace halftruck::host {

namespace {

// FFTW's planner is not thread-safe; only fftw_execute is.
std::mutex planner_mutex;

struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
};

}  // namespace

RealInverseFft::RealInverseFft(std::size_t size)
    : size_(size), re_(size / 2 + 1, 0.0), im_(size / 2 + 1, 0.0) {
    if (size < 1) throw std::invalid_argument("RealInverseFft: at least one sample");
}

RealInverseFft::~RealInverseFft() = default;

void RealInverseFft::set(std::size_t k, double re, double im) {
    if (k == 0 || 2 * k >= size_) throw std::out_of_range("RealInverseFft: line outside 0 < k < size / 2");
    re_[k] = re;
    im_[k] = im;
}

std::vector<double> RealInverseFft::inverse() const {
    const std::size_t lines = size_ / 2 + 1;
    // In place: the complex lines, then the real samples over the same memory
    // (FFTW's padded layout, 2 * lines doubles).
    std::unique_ptr<fftw_complex, FftwFree> buffer(fftw_alloc_complex(lines));
    if (!buffer) throw std::bad_alloc();
    fftw_complex* c = buffer.get();
    double* x = reinterpret_cast<double*>(c);
    // FFTW_ESTIMATE: the plan is chosen without timing runs, so it does not
    // depend on the machine's load; it may overwrite the buffer, which is filled after.
    fftw_plan plan = nullptr;
    {
        const std::lock_guard<std::mutex> lock(planner_mutex);
        plan = fftw_plan_dft_c2r_1d(static_cast<int>(size_), c, x, FFTW_ESTIMATE);
    }
    if (!plan) throw std::runtime_error("RealInverseFft: FFTW could not plan the transform");
    for (std::size_t k = 0; k < lines; ++k) {
        c[k][0] = re_[k];
        c[k][1] = im_[k];
    }
    // FFTW's c2r computes x_i = X_0 + 2 Re sum_{0<k<n/2} X_k e^(+2 pi i k i / n) (+ the Nyquist line).
    fftw_execute(plan);
    {
        const std::lock_guard<std::mutex> lock(planner_mutex);
        fftw_destroy_plan(plan);
    }
    return std::vector<double>(x, x + size_);
}

}  // namespace halftruck::host
