#pragma once
// Names of enumerations for the edges where they are parsed (config files, the CLI) and printed
// (summaries, events). An enum E opts in with a function found by argument-dependent lookup:
//   std::span<const EnumName<E>> names_of(E);
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace gridnbv {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of v ("?" for a value without one).
template <class E>
const char* enum_name(E v) {
  for (const auto& n : names_of(v))
    if (n.value == v) return n.name;
  return "?";
}

// The value named s, if any.
template <class E>
std::optional<E> parse_enum(std::string_view s) {
  for (const auto& n : names_of(E{}))
    if (s == n.name) return n.value;
  return std::nullopt;
}

// "a, b or c": the names, for error messages and help texts.
template <class E>
std::string enum_choices() {
  const auto names = names_of(E{});
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i].name);
  return out;
}

}  // namespace gridnbv
