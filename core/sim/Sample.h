#pragma once
/// @file Sample.h
/// Everything recorded at one control step.

#include <array>

namespace sa {

/// One control step, plain doubles so it copies cheaply across threads.
/// The state is the one the controller saw at time t; tau was then held for dt.
struct Sample {
    double t = 0.0;
    std::array<double, 2> q{}, dq{};    ///< rad, rad/s
    std::array<double, 2> qd{}, dqd{};  ///< reference
    std::array<double, 2> e{}, de{};    ///< e = q − qd
    std::array<double, 2> tau{};        ///< applied control torque (after any limit), N·m
    std::array<double, 2> tauEq{};      ///< equivalent part Γe
    std::array<double, 2> tauSw{};      ///< switching part Γs
    std::array<double, 2> s{};          ///< sliding variable
    std::array<double, 2> dist{};       ///< external disturbance Γ_ext, N·m
    /// Norm of the controller's internal state per joint, as compute() saw it (|v| of
    /// sta, ‖θ‖ of fsmc; 0 for a stateless law).
    std::array<double, 2> stateNorm{};
};

}  // namespace sa
