// Prints the fuzzy nominal model's approximation error over [−π/2, π/2]² and the
// cost of one evaluation (inertia + gravity). Figures for the README; asserts nothing.
#include <array>
#include <chrono>
#include <cstdio>

#include "fuzzy/FuzzyNominalModel.h"

namespace {

constexpr double kHalfPi = 1.5707963267948966;

void printError(const sa::FuzzyModelParams& p) {
    const sa::ArmParams arm;
    const sa::ModelError e = sa::approximationError(sa::FuzzyNominalModel(arm, p), arm, kHalfPi);
    std::printf(
        "%d sets  fou %.2f  %-8s  M: max %.4e (%.3f%%) rms %.4e (%.3f%%)   "
        "G: max %.4e N·m (%.3f%%) rms %.4e N·m (%.3f%%)\n",
        p.setsPerJoint, p.footprint, sa::toString(p.reducer).data(), e.maxInertia,
        100 * e.maxRelInertia, e.rmsInertia, 100 * e.rmsRelInertia, e.maxGravity,
        100 * e.maxRelGravity, e.rmsGravity, 100 * e.rmsRelGravity);
}

void printCost(int sets, sa::TypeReducerKind k) {
    sa::FuzzyModelParams p;
    p.setsPerJoint = sets;
    p.reducer = k;
    const sa::FuzzyNominalModel model(sa::ArmParams{}, p);
    const int n = 200000;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
        const double s = -kHalfPi + 2 * kHalfPi * (i % 997) / 996.0;
        const sa::Vec2 q(s, 0.7 * s + 0.1);
        sink += model.inertia(q)(0, 1) + model.gravity(q)(1);
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / n;
    std::printf("%2d rules  %-8s  %.3f us per inertia+gravity  (checksum %.6g)\n", sets * sets,
                sa::toString(k).data(), us, sink);
}

}  // namespace

int main() {
    constexpr std::array<sa::TypeReducerKind, 6> kinds{
        sa::TypeReducerKind::Paper,      sa::TypeReducerKind::KarnikMendel,
        sa::TypeReducerKind::EnhancedKM, sa::TypeReducerKind::Eiasc,
        sa::TypeReducerKind::NieTan,     sa::TypeReducerKind::Type1};
    std::printf(
        "Approximation error over [-pi/2, pi/2]^2, 61 x 61 grid (relative to max |entry|)\n");
    for (int sets : {3, 5, 7}) {
        sa::FuzzyModelParams p;
        p.setsPerJoint = sets;
        printError(p);
    }
    for (int sets : {3, 5, 7}) {
        for (sa::TypeReducerKind k : kinds) {
            sa::FuzzyModelParams p;
            p.setsPerJoint = sets;
            p.reducer = k;
            printError(p);
        }
    }
    for (double fou : {0.0, 0.5, 0.9}) {
        sa::FuzzyModelParams p;
        p.footprint = fou;
        printError(p);
    }
    std::printf("\nCost of one evaluation\n");
    for (int sets : {3, 7})
        for (sa::TypeReducerKind k : kinds) printCost(sets, k);
    return 0;
}
