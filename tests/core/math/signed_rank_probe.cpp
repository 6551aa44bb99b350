// Reads paired samples, one case a line ("a1 a2 …;b1 b2 …"), and prints the core's
// signed-rank test of each: n W⁺ W⁻ statistic p method, at full precision. For the check
// against scipy (check_signed_rank.py).
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "math/SignedRank.h"

namespace {

std::vector<double> numbers(const std::string& text) {
    std::istringstream in(text);
    std::vector<double> out;
    for (double v; in >> v;) out.push_back(v);
    return out;
}

}  // namespace

int main() {
    for (std::string line; std::getline(std::cin, line);) {
        const auto semicolon = line.find(';');
        if (semicolon == std::string::npos) return 2;
        const std::vector<double> a = numbers(line.substr(0, semicolon));
        const std::vector<double> b = numbers(line.substr(semicolon + 1));
        const sa::SignedRankResult r = sa::signedRankTest(a, b);
        std::printf("%zu %.17g %.17g %.17g %.17g %s\n", r.n, r.wPlus, r.wMinus, r.statistic,
                    r.pValue, r.method == sa::SignedRankMethod::Exact ? "exact" : "normal");
    }
    return 0;
}
