#pragma once
// Config key names built at compile time from parts ("rig.x." + "counts_per_mm", a Z speed
// setting's number), so that a key's name is a std::string_view into a constant: the key table
// names the X and Z stages' keys from one list and allocates nothing when it is walked.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace lf::app {

/// A piece of a key name that can be a template argument: a string literal, or number_text's.
template <std::size_t N>
struct KeyText {
  char chars[N]{};  ///< the text and its terminating '\0'

  constexpr KeyText() = default;
  // Implicit, so that a string literal is written as the template argument itself.
  constexpr KeyText(const char (&text)[N]) { std::copy_n(text, N, chars); }  // NOLINT: implicit
  constexpr std::size_t size() const { return N - 1; }
};

/// The decimal digits of N >= 0 as a KeyText.
template <std::int64_t N>
constexpr auto number_text() {
  static_assert(N >= 0, "key names hold non-negative numbers only");
  constexpr std::size_t digits = [] {
    std::size_t d = 1;
    for (auto n = N; n >= 10; n /= 10) ++d;
    return d;
  }();
  KeyText<digits + 1> text;
  auto n = N;
  for (std::size_t i = digits; i-- > 0; n /= 10) text.chars[i] = static_cast<char>('0' + n % 10);
  return text;
}

/// The parts one after another, stored once per distinct name for the whole program.
template <KeyText... Parts>
struct JoinedKey {
  static constexpr auto chars = [] {
    std::array<char, (Parts.size() + ... + 0) + 1> out{};
    std::size_t at = 0;
    ((std::copy_n(Parts.chars, Parts.size(), out.begin() + at), at += Parts.size()), ...);
    return out;
  }();
  static constexpr std::string_view value{chars.data(), chars.size() - 1};
};

template <KeyText... Parts>
inline constexpr std::string_view joined_key = JoinedKey<Parts...>::value;

}  // namespace lf::app
