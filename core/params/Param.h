#pragma once
/// @file Param.h
/// The one table of each parameter's name, unit, range and meaning. Sliders,
/// scenario files and validation are all driven from these tables, so a new
/// gain is added in one place: a member of its struct and a row of its table.

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace sa {

/// An interval of admissible values; either end may be open or infinite.
struct Range {
    double min = 0.0;
    double max = 0.0;
    bool minOpen = false;
    bool maxOpen = false;

    /// True when v is finite and inside the interval.
    [[nodiscard]] bool contains(double v) const;
    /// The interval in mathematical notation, e.g. "(1, 2)" or "[0, inf)"; the ends
    /// read back (strtod) to exactly min and max.
    [[nodiscard]] std::string describe() const;
};

/// What a user needs to know about one numeric parameter.
struct ParamInfo {
    std::string_view name{};    ///< key in scenario files and on the command line, e.g. "beta"
    std::string_view symbol{};  ///< the paper's symbol, e.g. "β"
    std::string_view label{};   ///< a short name for people, e.g. "terminal exponent"
    std::string_view unit{};    ///< SI unit, "" for dimensionless
    Range range{};              ///< admissible values
    std::string_view doc{};     ///< meaning, with the paper's equation number where it has one
    bool integer = false;       ///< only whole numbers are admissible
    bool needsReset = false;    ///< changing it live takes effect only at the next reset
};

/// Raised when a value is refused; the message names the field, the value and the rule.
class ValidationError : public std::invalid_argument {
  public:
    ValidationError(std::string field, std::string message);
    [[nodiscard]] const std::string& field() const noexcept { return field_; }

  private:
    std::string field_;
};

/// A row of a struct's table: the info plus how to read and write the member.
/// Build rows with sa::field<&T::member>(info).
/// The identity of a member (a field of a parameter struct): its address stands for
/// it, so a caller names a field by its member rather than by its name.
template <auto Member>
inline constexpr char memberTag = 0;

template <class T>
struct Field {
    ParamInfo info;
    double (*getter)(const T&) = nullptr;
    void (*setter)(T&, double) = nullptr;
    bool flag = false;             ///< a yes/no switch (stored as bool; 0 or 1 in tables)
    const void* member = nullptr;  ///< &memberTag of the member the row reads and writes

    [[nodiscard]] double get(const T& s) const { return getter(s); }
    /// Stores v without checking it; validate() checks.
    void set(T& s, double v) const { setter(s, v); }
    [[nodiscard]] bool isFlag() const { return flag; }
};

namespace detail {
template <class>
struct MemberOf;
template <class T, class M>
struct MemberOf<M T::*> {
    using Struct = T;
    using Type = M;
};
}  // namespace detail

/// A table row for the double, int or bool member `Member`.
template <auto Member>
constexpr Field<typename detail::MemberOf<decltype(Member)>::Struct> field(ParamInfo info) {
    using T = typename detail::MemberOf<decltype(Member)>::Struct;
    using M = typename detail::MemberOf<decltype(Member)>::Type;
    static_assert(std::is_same_v<M, double> || std::is_same_v<M, int> || std::is_same_v<M, bool>);
    if constexpr (std::is_same_v<M, int>) info.integer = true;
    if constexpr (std::is_same_v<M, bool>) {
        info.integer = true;
        info.range = {.min = 0.0, .max = 1.0};
    }
    return Field<T>{info, [](const T& s) { return static_cast<double>(s.*Member); },
                    [](T& s, double v) {
                        if constexpr (std::is_same_v<M, bool>)
                            s.*Member = (v != 0.0);
                        else
                            s.*Member = static_cast<M>(v);
                    },
                    std::is_same_v<M, bool>, &memberTag<Member>};
}

/// A parameter that takes one of a few named values (an enum).
template <class T>
struct ChoiceField {
    std::string_view name;
    std::string_view doc;
    std::span<const std::string_view> options;
    std::string_view (*get)(const T&);
    /// Returns false when the option is unknown; leaves s unchanged then.
    bool (*set)(T&, std::string_view);
    bool needsReset = false;
    std::string_view label{};  ///< a short name for people, e.g. "switching function"
    /// The options' names for people, in the order of `options` (e.g. "Saturation" for
    /// "sat"); empty, or an empty entry, where the option's own name says it.
    std::span<const std::string_view> optionTitles{};

    /// The title of option i, or "" when it has none.
    [[nodiscard]] std::string_view optionTitle(std::size_t i) const {
        return i < optionTitles.size() ? optionTitles[i] : std::string_view{};
    }
};

/// The options of a choice, joined for messages: "sign, sat, tanh".
std::string joinOptions(std::span<const std::string_view> options);

/// Throws ValidationError naming "section.name" when v is outside info's range (or not whole
/// for a whole-number field); the message prints v so that it reads back to exactly v.
void checkRange(std::string_view section, const ParamInfo& info, double v);

/// Checks every field of a parameter struct T against its table, then T's own
/// cross-field rules (T::check, e.g. alpha > beta). A parameter struct provides
///   static std::span<const Field<T>> fields();
///   static std::span<const ChoiceField<T>> choices();   (may be empty)
///   void check(std::string_view section) const;          (cross-field rules)
///   bool operator==(const T&) const = default;           (what a change compares)
/// and may provide
///   bool uses(std::string_view name) const;              (false: the field has no effect now)
template <class T>
void validate(const T& s, std::string_view section) {
    for (const auto& f : T::fields()) {
        checkRange(section, f.info, f.get(s));
    }
    s.check(section);
}

/// "section.name", the full name of a field in messages and files.
std::string qualified(std::string_view section, std::string_view name);

/// Finds a field of T by name, or nullptr.
template <class T>
const Field<T>* findField(std::string_view name) {
    for (const auto& f : T::fields())
        if (f.info.name == name) return &f;
    return nullptr;
}

/// Finds a choice of T by name, or nullptr.
template <class T>
const ChoiceField<T>* findChoice(std::string_view name) {
    for (const auto& c : T::choices())
        if (c.name == name) return &c;
    return nullptr;
}

}  // namespace sa
