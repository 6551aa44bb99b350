#include "runs/RunNames.h"

#include <algorithm>
#include <string_view>

namespace sa::ui {

namespace {

std::vector<std::string> clausesOf(const std::string& name) {
    std::vector<std::string> out;
    std::string_view rest = name;
    for (;;) {
        const auto at = rest.find(", ");
        out.emplace_back(rest.substr(0, at));
        if (at == std::string_view::npos) return out;
        rest.remove_prefix(at + 2);
    }
}

}  // namespace

std::vector<std::string> distinctNames(const std::vector<std::string>& names) {
    if (names.size() < 2) return names;
    std::vector<std::vector<std::string>> clauses;
    for (const std::string& n : names) clauses.push_back(clausesOf(n));
    const auto everyHas = [&](const std::string& c) {
        return std::all_of(clauses.begin(), clauses.end(), [&](const auto& cs) {
            return std::find(cs.begin() + 1, cs.end(), c) != cs.end();
        });
    };
    std::vector<std::string> out;
    for (const auto& cs : clauses) {
        std::string name = cs.front();  // the controller's, always
        for (auto c = cs.begin() + 1; c != cs.end(); ++c)
            if (!everyHas(*c)) name.append(", ").append(*c);
        out.push_back(std::move(name));
    }
    return out;
}

}  // namespace sa::ui
