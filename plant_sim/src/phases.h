#pragma once
// Three-phase geometry: phase k's current is the projection of the space vector on its direction,
// i_k = U[k] . i_alphabeta (amplitude-invariant Clarke, docs/equations.md section 0).
namespace afo::plant {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kU[3][2] = {{1.0, 0.0}, {-0.5, 0.5 * kSqrt3}, {-0.5, -0.5 * kSqrt3}};

inline double phase_component(int k, double alpha, double beta) { return kU[k][0] * alpha + kU[k][1] * beta; }

}  // namespace afo::plant
