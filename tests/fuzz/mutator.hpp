#pragma once
// The mutations of capkit's reader fuzzer (tests/fuzz/fuzz_main.cpp): deterministic from a seed, on
// text files (YAML, URDF/XML, JSON, .osim, .mot/.sto). One call to mutate() applies 1 to 3 of:
//   bit_flip        flips 1–8 random bits of one byte
//   byte_replace    sets one byte to a syntax character of some format (: - [ ] { } < > " / = \n \t NUL …)
//   truncate        cuts the text at a random position
//   delete_lines    removes 1–3 consecutive lines
//   duplicate_line  repeats a line (duplicate keys, elements, rows)
//   swap_lines      exchanges two lines
//   number          replaces a numeric token by NaN or ±inf in several spellings, a huge, tiny,
//                   negative or zero value, an integer beyond 32/64 bits, or its negation
//   splice          copies a random chunk of the text to another place
//   delete_element  removes one XML element, its start tag to its matching end tag (or an empty one)
//   duplicate_element  repeats one XML element after itself (duplicate bodies, joints, properties)
// Inputs stay text-sized (a mutation never more than doubles the text).

#include <cstdint>
#include <random>
#include <string>

namespace capkit::fuzz {

enum class Mutation {
  bit_flip,
  byte_replace,
  truncate,
  delete_lines,
  duplicate_line,
  swap_lines,
  number,
  splice,
  delete_element,
  duplicate_element
};
constexpr int kMutationKinds = 10;

[[nodiscard]] const char* to_string(Mutation m);

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}
  /// 1–3 random mutations of `text`.
  [[nodiscard]] std::string mutate(const std::string& text);
  /// One mutation of the given kind (the text unchanged when it has nothing to mutate, e.g. no
  /// number, no XML element).
  [[nodiscard]] std::string apply(Mutation kind, const std::string& text);

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  std::mt19937_64 rng_;
};

}  // namespace capkit::fuzz
