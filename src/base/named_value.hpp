// The names a case file gives the values of a scheme's choices (shifting law, ghost
// velocities), one table per choice: the reader refuses a name not in it, listing them.
#pragma once

#include <vector>

namespace dsph {

template <class E> struct NamedValue {
  E value;
  const char* name;
};

template <class E> const char* name_of(const std::vector<NamedValue<E>>& table, E value) {
  for (const NamedValue<E>& n : table)
    if (n.value == value)
      return n.name;
  return "?";
}

} // namespace dsph
