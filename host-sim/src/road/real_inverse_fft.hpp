// A real signal from its one-sided spectrum by one inverse FFT (FFTW): the
// O(N log N) way to sum many sinusoids on a regular grid.
#pragma once

#include <cstddef>
#include <vector>

namespace halftruck::host {

class RealInverseFft {
public:
    // A spectrum for a signal of `size` samples (size >= 1), all lines zero.
    explicit RealInverseFft(std::size_t size);
    ~RealInverseFft();
    RealInverseFft(const RealInverseFft&) = delete;
    RealInverseFft& operator=(const RealInverseFft&) = delete;

    // Line k (0 < k < size / 2): the coefficient X_k = re + i im.
    void set(std::size_t k, double re, double im);

    // x_i = 2 Re sum_k X_k e^(+2 pi i k i / size), i = 0 .. size - 1: with
    // X_k = A_k e^(i phi_k) / 2, the sum of A_k cos(2 pi k i / size + phi_k).
    std::vector<double> inverse() const;

private:
    std::size_t size_;
    std::vector<double> re_, im_;  // lines 0 .. size / 2
};

}  // namespace halftruck::host
