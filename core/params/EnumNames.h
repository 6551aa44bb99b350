#pragma once
/// @file EnumNames.h
/// The names of an enum's values, as scenario files, the command line and the
/// window spell them: one table of {value, name} pairs per enum.

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace sa {

/// One value of an enum, its name and, optionally, its title for people.
template <class E>
struct EnumName {
    E value;
    std::string_view name;
    std::string_view title{};  ///< e.g. "Saturation sat(S/φ)" for "sat"; "" where the name says it
};

/// A constexpr table of an enum's values and names; build it with sa::enumNames<E>().
template <class E, std::size_t N>
class EnumNames {
  public:
    constexpr explicit EnumNames(const EnumName<E> (&pairs)[N]) {
        for (std::size_t i = 0; i < N; ++i) {
            values_[i] = pairs[i].value;
            names_[i] = pairs[i].name;
            titles_[i] = pairs[i].title;
        }
    }

    /// The name of e, or "?" for a value not in the table.
    [[nodiscard]] constexpr std::string_view nameOf(E e) const {
        for (std::size_t i = 0; i < N; ++i)
            if (values_[i] == e) return names_[i];
        return "?";
    }
    /// Sets out to the value named s; returns false and leaves out alone for an unknown name.
    constexpr bool parse(std::string_view s, E& out) const {
        for (std::size_t i = 0; i < N; ++i) {
            if (names_[i] == s) {
                out = values_[i];
                return true;
            }
        }
        return false;
    }
    /// All names in table order: the options of a choice.
    [[nodiscard]] constexpr std::span<const std::string_view> names() const { return names_; }
    /// All titles in table order ("" where a value has none).
    [[nodiscard]] constexpr std::span<const std::string_view> titles() const { return titles_; }
    /// All values in table order.
    [[nodiscard]] constexpr std::span<const E> values() const { return values_; }

  private:
    std::array<E, N> values_{};
    std::array<std::string_view, N> names_{};
    std::array<std::string_view, N> titles_{};
};

/// The table of E's names, e.g.
///   enumNames<SwitchingKind>({{SwitchingKind::Sign, "sign"}, {SwitchingKind::Tanh, "tanh"}})
template <class E, std::size_t N>
constexpr EnumNames<E, N> enumNames(const EnumName<E> (&pairs)[N]) {
    return EnumNames<E, N>(pairs);
}

}  // namespace sa
