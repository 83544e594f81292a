// An enum's spellings in one table, for parsing and naming: configuration words (pressure
// solver, dissolution model, rock shape) and the names messages give values.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "error.h"  // relative: the particle core (cuda/) includes this without src/ on its path

namespace strata {

/// One spelling of an enumerator.
template <class E>
struct Choice {
    const char* name;
    E value;
};

/// The spellings of `choices`, in order: "wcsph, dfsph".
template <class E, size_t N>
std::string ChoiceList(const Choice<E> (&choices)[N]) {
    std::string list;
    for (const Choice<E>& c : choices) {
        if (!list.empty()) list += ", ";
        list += c.name;
    }
    return list;
}

/// The value spelled `name`; anything else throws strata::UsageError naming `where`, `what` and
/// the known spellings: "unknown pressure solver 'x' (known: wcsph, dfsph)".
template <class E, size_t N>
E ParseChoice(const Choice<E> (&choices)[N], std::string_view name, const std::string& where,
              std::string_view what) {
    for (const Choice<E>& c : choices)
        if (name == c.name) return c.value;
    throw UsageError(where, "unknown " + std::string(what) + " '" + std::string(name) +
                                "' (known: " + ChoiceList(choices) + ")");
}

/// The spelling of `value` (its first, where it has several), or `otherwise` where it has none.
template <class E, size_t N>
constexpr const char* ChoiceName(const Choice<E> (&choices)[N], E value, const char* otherwise) {
    for (const Choice<E>& c : choices)
        if (c.value == value) return c.name;
    return otherwise;
}

}  // namespace strata
