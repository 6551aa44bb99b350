#include "study/Envelope.h"

#include <algorithm>
#include <cmath>

#include "math/Random.h"
#include "params/Number.h"
#include "sim/FieldValue.h"
#include "sim/Reference.h"

namespace sa {

namespace {

constexpr std::size_t kMaxFactors = 8;

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> split(std::string_view s, std::string_view sep) {
    std::vector<std::string_view> parts;
    while (true) {
        const std::size_t at = s.find(sep);
        parts.push_back(trimmed(s.substr(0, at)));
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + sep.size());
    }
}

ScenarioField fieldAt(std::string_view path) {
    std::optional<ScenarioField> f = findScenarioField(path);
    return *f;  // the default envelope names fields that exist
}

double clampToRange(const ScenarioField& f, double v) {
    const Range& r = f.info.range;
    // An open end is kept out by a relative 10⁻⁹, as the tuner's boxes do.
    const double lo = r.minOpen ? r.min + 1e-9 * std::max(1.0, std::abs(r.min)) : r.min;
    const double hi = r.maxOpen ? r.max - 1e-9 * std::max(1.0, std::abs(r.max)) : r.max;
    return std::clamp(v, lo, hi);
}

}  // namespace

std::string Envelope::text() const {
    std::string out;
    for (const EnvelopeFactor& f : factors) {
        if (!out.empty()) out += ';';
        for (std::size_t i = 0; i < f.fields.size(); ++i) {
            if (i > 0) out += '&';
            out += f.fields[i].field.path;
            out += '=';
            out += number(f.fields[i].lo);
            out += "..";
            out += number(f.fields[i].hi);
        }
    }
    return out;
}

SetPoint Envelope::at(const std::vector<double>& u) const {
    SetPoint p;
    for (std::size_t k = 0; k < factors.size(); ++k)
        for (const FieldSegment& s : factors[k].fields)
            p.changes.emplace_back(s.field, clampToRange(s.field, s.at(u[k])));
    return p;
}

std::optional<Envelope> parseEnvelope(std::string_view text, std::string* error) {
    const auto fail = [&](std::string_view part, const std::string& why) {
        if (error) {
            error->assign(1, '\'');
            error->append(part);
            error->append("': ");
            error->append(why);
        }
        return std::nullopt;
    };
    Envelope e;
    FieldsNamed named;
    for (std::string_view factor : split(text, ";")) {
        if (factor.empty()) return fail(text, "an empty factor (between two ';' or at an end)");
        EnvelopeFactor f;
        for (std::string_view part : split(factor, "&")) {
            const std::size_t eq = part.find('=');
            const std::size_t dots = part.find("..");
            if (eq == std::string_view::npos || dots == std::string_view::npos || dots < eq)
                return fail(part, "must read FIELD=LO..HI");
            const std::string_view path = trimmed(part.substr(0, eq));
            FieldLookup kind{};
            const std::optional<ScenarioField> field = findScenarioField(path, &kind);
            if (!field || field->flag)
                return fail(part,
                            std::string(field || kind == FieldLookup::Choice ? "not a numeric field"
                                                                             : "unknown field ")
                                .append(field || kind == FieldLookup::Choice ? "" : path));
            if (!named.add(field->path)) return fail(part, field->path + " is named twice");
            FieldSegment s{.field = *field, .lo = 0.0, .hi = 0.0};
            std::string why;
            const auto lo =
                parseFieldValue(*field, trimmed(part.substr(eq + 1, dots - eq - 1)), &why);
            if (!lo) return fail(part, why);
            const auto hi = parseFieldValue(*field, trimmed(part.substr(dots + 2)), &why);
            if (!hi) return fail(part, why);
            s.lo = *lo;
            s.hi = *hi;
            f.fields.push_back(std::move(s));
        }
        e.factors.push_back(std::move(f));
        if (e.factors.size() > kMaxFactors)
            return fail(text, "more than 8 factors (2^8 training corners)");
    }
    return e;
}

Envelope defaultEnvelope(const Scenario& base) {
    Envelope e;
    const auto segment = [](std::string_view path, double lo, double hi) {
        return FieldSegment{.field = fieldAt(path), .lo = lo, .hi = hi};
    };
    const double u = std::abs(base.uncertainty.percent);
    const double m = u > 0.0 ? u : 10.0;
    e.factors.push_back({{segment("uncertainty.percent", -m, m)}});

    const Vec2 q0{base.initial.q1, base.initial.q2};
    const ReferenceSample r = evaluateReference(base.reference, 0.0, q0);
    const double e1 = base.initial.q1 - r.q[0], e2 = base.initial.q2 - r.q[1];
    if (e1 != 0.0 || e2 != 0.0)
        e.factors.push_back({{segment("initial.q1", r.q[0] - e1, r.q[0] + e1),
                              segment("initial.q2", r.q[1] - e2, r.q[1] + e2)}});

    const double a = base.disturbance.amplitude;
    e.factors.push_back({{segment("disturbance.amplitude", 0.0, a > 0.0 ? 2.0 * a : 1.0)}});

    EnvelopeFactor arm;
    for (const std::string_view path : {"sensor.noise", "actuator.timeConstant", "friction.viscous",
                                        "friction.coulomb", "event.payload"}) {
        const ScenarioField f = fieldAt(path);
        const double v = f.get(base);
        if (v != 0.0) arm.fields.push_back(segment(path, 0.5 * v, 1.5 * v));
    }
    if (!arm.fields.empty()) e.factors.push_back(std::move(arm));
    return e;
}

std::vector<SetPoint> envelopeCorners(const Envelope& e) {
    const std::size_t k = e.factors.size();
    std::vector<SetPoint> points;
    for (std::size_t c = 0; c < (std::size_t{1} << k); ++c) {
        std::vector<double> u(k);
        for (std::size_t i = 0; i < k; ++i) u[i] = static_cast<double>((c >> (k - 1 - i)) & 1u);
        points.push_back(e.at(u));
    }
    points.push_back(e.at(std::vector<double>(k, 0.5)));
    return points;
}

std::vector<SetPoint> drawInside(const Envelope& e, std::size_t n, std::uint64_t seed) {
    Random random(seed, 0x51D1);
    std::vector<SetPoint> points;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> u(e.factors.size());
        for (double& x : u) x = random.uniform();
        points.push_back(e.at(u));
    }
    return points;
}

std::vector<SetPoint> drawOutside(const Envelope& e, std::size_t n, std::uint64_t seed) {
    Random random(seed, 0x57E5);
    std::vector<SetPoint> points;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> u(e.factors.size());
        for (double& x : u) {
            const double d = 0.5 * random.uniform();  // (0, ½) beyond one end
            x = random.bits() & 1u ? 1.0 + d : -d;
        }
        points.push_back(e.at(u));
    }
    return points;
}

}  // namespace sa
