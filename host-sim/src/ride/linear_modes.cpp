#include "ride/linear_modes.hpp"

#include <algorithm>
#include <cmath>

namespace halftruck::host {

namespace {

using Mat = std::array<std::array<double, 4>, 4>;

// Cyclic Jacobi rotations on a symmetric matrix: eigenvalues left on the
// diagonal of a, eigenvectors in the columns of v.
void symmetric_eigen(Mat& a, Mat& v) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) v[i][j] = i == j ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 100; ++sweep) {
        double off = 0.0;
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
        if (off < 1e-30) break;
        for (int p = 0; p < 4; ++p) {
            for (int q = p + 1; q < 4; ++q) {
                if (a[p][q] == 0.0) continue;
                const double theta = 0.5 * std::atan2(2.0 * a[p][q], a[q][q] - a[p][p]);
                const double c = std::cos(theta), s = std::sin(theta);
                for (int k = 0; k < 4; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 4; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 4; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
}

// Stiffness or damping matrix of the linear half car in [z, theta, zf, zr].
Mat coupling(double front, double rear, double tire_front, double tire_rear, double af, double ar) {
    Mat m{};
    m[0] = {front + rear, front * af + rear * ar, -front, -rear};
    m[1] = {front * af + rear * ar, front * af * af + rear * ar * ar, -front * af, -rear * ar};
    m[2] = {-front, -front * af, front + tire_front, 0.0};
    m[3] = {-rear, -rear * ar, 0.0, rear + tire_rear};
    return m;
}

}  // namespace

LinearModes linear_modes(const VehicleParams& p) {
    const std::array<double, 4> mass = {p.sprung_mass_kg, p.pitch_inertia_kgm2, p.front_unsprung_mass_kg,
                                        p.rear_unsprung_mass_kg};
    const Mat k = coupling(p.front_stiffness_npm, p.rear_stiffness_npm, p.front_tire_stiffness_npm,
                           p.rear_tire_stiffness_npm, p.front_axle_x_m, p.rear_axle_x_m);
    const Mat c = coupling(p.front_damping_nspm, p.rear_damping_nspm, p.front_tire_damping_nspm,
                           p.rear_tire_damping_nspm, p.front_axle_x_m, p.rear_axle_x_m);
    // M^-1/2 K M^-1/2 is symmetric with the same eigenvalues as M^-1 K.
    Mat a{}, v{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) a[i][j] = k[i][j] / std::sqrt(mass[i] * mass[j]);
    symmetric_eigen(a, v);
    std::array<int, 4> order = {0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return a[x][x] < a[y][y]; });
    LinearModes modes;
    for (int n = 0; n < 4; ++n) {
        const int m = order[n];
        const double omega = std::sqrt(std::max(a[m][m], 0.0));
        modes.frequency_hz[n] = omega / (2.0 * M_PI);
        // Mass-normalised mode shape phi = M^-1/2 v; modal damping phi^T C phi = 2 zeta omega.
        std::array<double, 4> phi{};
        for (int i = 0; i < 4; ++i) phi[i] = v[i][m] / std::sqrt(mass[i]);
        double modal_c = 0.0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) modal_c += phi[i] * c[i][j] * phi[j];
        modes.damping_ratio[n] = omega > 0.0 ? modal_c / (2.0 * omega) : 0.0;
        modes.body_share[n] = v[0][m] * v[0][m] + v[1][m] * v[1][m];
    }
    return modes;
}

}  // namespace halftruck::host
