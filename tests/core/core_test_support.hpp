// Helpers shared by the physics tests: our own RK4 over HalfTruckModel::evaluate
// (to start from any state, not only from rest), and the linear half car's mass
// and stiffness matrices with their modes, solved here without any library.
#pragma once

#include <array>
#include <cmath>

#include "halftruck/model/half_truck_model.hpp"
#include "halftruck/model/vehicle_params.hpp"
#include "halftruck/model/vehicle_state.hpp"

namespace halftruck {
namespace test_support {

// One classic RK4 step of the model standing still on a flat road.
inline VehicleState<double> rk4_flat_step(const HalfTruckModel<double>& model, const VehicleState<double>& y,
                                          double h) {
    const RoadPoint<double> flat{0.0, 0.0};
    auto rate = [&](const VehicleState<double>& s) { return model.evaluate(s, flat, flat, 0.0).rate; };
    const StateRate<double> k1 = rate(y);
    const StateRate<double> k2 = rate(advanced(y, k1, 0.5 * h));
    const StateRate<double> k3 = rate(advanced(y, k2, 0.5 * h));
    const StateRate<double> k4 = rate(advanced(y, k3, h));
    const StateRate<double> k{
        k1.z + 2.0 * (k2.z + k3.z) + k4.z,         k1.theta + 2.0 * (k2.theta + k3.theta) + k4.theta,
        k1.zf + 2.0 * (k2.zf + k3.zf) + k4.zf,     k1.zr + 2.0 * (k2.zr + k3.zr) + k4.zr,
        k1.vz + 2.0 * (k2.vz + k3.vz) + k4.vz,     k1.vtheta + 2.0 * (k2.vtheta + k3.vtheta) + k4.vtheta,
        k1.vzf + 2.0 * (k2.vzf + k3.vzf) + k4.vzf, k1.vzr + 2.0 * (k2.vzr + k3.vzr) + k4.vzr};
    return advanced(y, k, h / 6.0);
}

inline VehicleParams undamped(VehicleParams p) {
    p.front_damping_nspm = 0.0;
    p.rear_damping_nspm = 0.0;
    p.front_tire_damping_nspm = 0.0;
    p.rear_tire_damping_nspm = 0.0;
    return p;
}

using Vec4 = std::array<double, 4>;
using Mat4 = std::array<Vec4, 4>;

inline Vec4 positions(const VehicleState<double>& y) {
    return {y.z_m, y.theta_rad, y.zf_m, y.zr_m};
}
inline Vec4 velocities(const VehicleState<double>& y) {
    return {y.vz_mps, y.vtheta_radps, y.vzf_mps, y.vzr_mps};
}

// Diagonal of M for x = [z, theta, z_f, z_r].
inline Vec4 mass_diagonal(const VehicleParams& p) {
    return {p.sprung_mass_kg, p.pitch_inertia_kgm2, p.front_unsprung_mass_kg, p.rear_unsprung_mass_kg};
}

// K of the linear half car: V = 1/2 k_f (z_f - z - a_f th)^2 + 1/2 k_r (z_r - z - a_r th)^2
//                              + 1/2 k_tf z_f^2 + 1/2 k_tr z_r^2.
inline Mat4 stiffness_matrix(const VehicleParams& p) {
    const double kf = p.front_stiffness_npm, kr = p.rear_stiffness_npm;
    const double af = p.front_axle_x_m, ar = p.rear_axle_x_m;
    Mat4 k{};
    k[0] = {kf + kr, kf * af + kr * ar, -kf, -kr};
    k[1] = {kf * af + kr * ar, kf * af * af + kr * ar * ar, -kf * af, -kr * ar};
    k[2] = {-kf, -kf * af, kf + p.front_tire_stiffness_npm, 0.0};
    k[3] = {-kr, -kr * ar, 0.0, kr + p.rear_tire_stiffness_npm};
    return k;
}

// Cyclic Jacobi rotations on a symmetric matrix: eigenvalues on the diagonal of a,
// eigenvectors in the columns of v.
inline void jacobi_eigen(Mat4& a, Mat4& v) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) v[i][j] = i == j ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < 4; ++i) {
            diag += a[i][i] * a[i][i];
            for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
        }
        if (off <= 1e-32 * diag) return;
        for (int p = 0; p < 4; ++p) {
            for (int q = p + 1; q < 4; ++q) {
                if (a[p][q] == 0.0) continue;
                const double tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::fabs(tau) + std::sqrt(1.0 + tau * tau));
                const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
                for (int k = 0; k < 4; ++k) {  // a <- a J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 4; ++k) {  // a <- J^T a
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 4; ++k) {  // v <- v J
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
}

// Undamped modes, sorted by frequency; shape[m] is mass-normalised (phi^T M phi = 1).
struct Modes {
    Vec4 omega_radps;
    Mat4 shape;
    Vec4 mass;
    // Modal coordinate q_m = phi_m^T M x.
    double coordinate(int m, const Vec4& x) const {
        double q = 0.0;
        for (int i = 0; i < 4; ++i) q += shape[m][i] * mass[i] * x[i];
        return q;
    }
};

inline Modes linear_modes(const VehicleParams& p) {
    Modes modes{};
    modes.mass = mass_diagonal(p);
    const Mat4 k = stiffness_matrix(p);
    Mat4 a{}, v{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) a[i][j] = k[i][j] / std::sqrt(modes.mass[i] * modes.mass[j]);
    jacobi_eigen(a, v);
    std::array<int, 4> order{0, 1, 2, 3};
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (a[order[j]][order[j]] < a[order[i]][order[i]]) std::swap(order[i], order[j]);
    for (int m = 0; m < 4; ++m) {
        const int c = order[m];
        modes.omega_radps[m] = std::sqrt(a[c][c]);
        for (int i = 0; i < 4; ++i) modes.shape[m][i] = v[i][c] / std::sqrt(modes.mass[i]);
    }
    return modes;
}

}  // namespace test_support
}  // namespace halftruck
