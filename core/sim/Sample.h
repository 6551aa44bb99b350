#pragma once
/// @file Sample.h
/// Everything recorded at one control step.

#include <array>
#include <cstddef>

namespace sa {

/// One control step, plain doubles so it copies cheaply across threads.
/// q, dq and e are the arm's true state at time t; qMeas, dqMeas what the controller saw
/// (the same with the ideal sensor). tau is the command, tauApplied the mean torque the
/// drive then held on the arm for dt (the same with the ideal actuator).
struct Sample {
    std::array<double, 2> q{}, dq{};    ///< rad, rad/s
    std::array<double, 2> qd{}, dqd{};  ///< reference
    std::array<double, 2> e{}, de{};    ///< e = q − qd
    std::array<double, 2> tau{};        ///< commanded torque (after any limit), N·m
    std::array<double, 2> tauEq{};      ///< equivalent part Γe
    std::array<double, 2> tauSw{};      ///< switching part Γs
    std::array<double, 2> s{};          ///< sliding variable
    std::array<double, 2> dist{};       ///< external disturbance Γ_ext, N·m
    /// Norm of the controller's internal state per joint, as compute() saw it (|v| of
    /// sta, ‖θ‖ of fsmc; 0 for a stateless law).
    std::array<double, 2> stateNorm{};
    std::array<double, 2> qMeas{}, dqMeas{};  ///< measured angles and velocities
    std::array<double, 2> tauApplied{};       ///< torque on the arm (after the actuator), N·m
    /// s. Last, so that the pairs lie on 16-byte boundaries: a step writes each pair as one
    /// 16-byte store, and the recording's copy reads the same 16 bytes back at once (with t
    /// first every read straddled two stores, and none could be forwarded).
    double t = 0.0;
};

static_assert(offsetof(Sample, t) == sizeof(Sample) - sizeof(double) && sizeof(Sample) % 16 == 8,
              "Sample: the pairs first and t last (see t)");

}  // namespace sa
