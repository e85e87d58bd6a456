#include "mutator.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>
#include <vector>

namespace capkit::fuzz {
namespace {

// [begin, end) of every line, the newline included.
std::vector<std::pair<std::size_t, std::size_t>> lines_of(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t nl = text.find('\n', begin);
    const std::size_t end = nl == std::string::npos ? text.size() : nl + 1;
    out.emplace_back(begin, end);
    begin = end;
  }
  return out;
}

// [begin, end) of every numeric token: an optional sign, digits with an optional fraction, an
// optional exponent; not inside a word (so names like "link2" are left alone).
std::vector<std::pair<std::size_t, std::size_t>> numbers_of(const std::string& t) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const auto digit = [&](std::size_t i) { return i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])); };
  std::size_t i = 0;
  while (i < t.size()) {
    const bool starts = digit(i) || (t[i] == '.' && digit(i + 1));
    const bool in_word = i > 0 && (std::isalnum(static_cast<unsigned char>(t[i - 1])) || t[i - 1] == '_');
    if (!starts || in_word) {
      ++i;
      continue;
    }
    std::size_t b = i > 0 && (t[i - 1] == '-' || t[i - 1] == '+') ? i - 1 : i, e = i;
    while (digit(e)) ++e;
    if (e < t.size() && t[e] == '.') {
      ++e;
      while (digit(e)) ++e;
    }
    if (e < t.size() && (t[e] == 'e' || t[e] == 'E')) {
      std::size_t k = e + 1;
      if (k < t.size() && (t[k] == '-' || t[k] == '+')) ++k;
      if (digit(k)) {
        e = k;
        while (digit(e)) ++e;
      }
    }
    out.emplace_back(b, e);
    i = e;
  }
  return out;
}

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
}

// The start of every XML start tag ("<name", not "</", "<?" or "<!").
std::vector<std::size_t> start_tags_of(const std::string& t) {
  std::vector<std::size_t> out;
  for (std::size_t i = t.find('<'); i != std::string::npos && i + 1 < t.size(); i = t.find('<', i + 1))
    if (std::isalpha(static_cast<unsigned char>(t[i + 1])) || t[i + 1] == '_') out.push_back(i);
  return out;
}

// [begin, end) of the element whose start tag is at `begin`: up to its "/>" or the end tag that
// matches it (same-named elements nested inside counted); end = begin when the text ends first.
std::pair<std::size_t, std::size_t> element_at(const std::string& t, std::size_t begin) {
  std::size_t e = begin + 1;
  while (e < t.size() && name_char(t[e])) ++e;
  const std::string name = t.substr(begin + 1, e - begin - 1);
  const auto tag_end = [&](std::size_t from) { return t.find('>', from); };
  std::size_t gt = tag_end(e);
  if (gt == std::string::npos) return {begin, begin};
  if (t[gt - 1] == '/') return {begin, gt + 1};
  int depth = 1;
  for (std::size_t i = t.find('<', gt); i != std::string::npos; i = t.find('<', i + 1)) {
    const bool closing = i + 1 < t.size() && t[i + 1] == '/';
    const std::size_t n = i + (closing ? 2 : 1);
    if (t.compare(n, name.size(), name) != 0 || (n + name.size() < t.size() && name_char(t[n + name.size()])))
      continue;
    gt = tag_end(n);
    if (gt == std::string::npos) break;
    if (closing && --depth == 0) return {begin, gt + 1};
    if (!closing && t[gt - 1] != '/') ++depth;
  }
  return {begin, begin};
}

constexpr std::array<const char*, 24> kNumbers = {
    "nan", "NaN", ".nan", "-nan", "inf", "-inf", ".inf", "-.inf", "Infinity", "1e308", "-1e308", "1e309",
    "-1e309", "1e-320", "0", "-0", "-1", "-1e-9", "1e18", "9223372036854775808", "-2147483649", "4294967296",
    "0.5", "1e-300"};
constexpr std::array<char, 20> kSyntax = {':', '-', '[', ']', '{', '}', '<', '>', '"', '\'', '/', '=',
                                          ',', '#', '\n', '\t', ' ', '\0', '&', '\\'};

}  // namespace

const char* to_string(Mutation m) {
  switch (m) {
    case Mutation::bit_flip: return "bit_flip";
    case Mutation::byte_replace: return "byte_replace";
    case Mutation::truncate: return "truncate";
    case Mutation::delete_lines: return "delete_lines";
    case Mutation::duplicate_line: return "duplicate_line";
    case Mutation::swap_lines: return "swap_lines";
    case Mutation::number: return "number";
    case Mutation::splice: return "splice";
    case Mutation::delete_element: return "delete_element";
    case Mutation::duplicate_element: return "duplicate_element";
  }
  return "?";
}

std::string Mutator::mutate(const std::string& text) {
  std::string out = text;
  const std::size_t count = 1 + below(3);
  for (std::size_t k = 0; k < count; ++k) out = apply(static_cast<Mutation>(below(kMutationKinds)), out);
  return out;
}

std::string Mutator::apply(Mutation kind, const std::string& text) {
  std::string t = text;
  if (t.empty()) return t;
  switch (kind) {
    case Mutation::bit_flip: {
      const std::size_t at = below(t.size());
      const std::size_t flips = 1 + below(8);
      for (std::size_t k = 0; k < flips; ++k) t[at] = static_cast<char>(t[at] ^ (1 << below(8)));
      return t;
    }
    case Mutation::byte_replace: t[below(t.size())] = kSyntax[below(kSyntax.size())]; return t;
    case Mutation::truncate: return t.substr(0, below(t.size()));
    case Mutation::delete_lines: {
      const auto lines = lines_of(t);
      const std::size_t first = below(lines.size());
      const std::size_t last = std::min(lines.size() - 1, first + below(3));
      return t.erase(lines[first].first, lines[last].second - lines[first].first);
    }
    case Mutation::duplicate_line: {
      const auto lines = lines_of(t);
      const auto [b, e] = lines[below(lines.size())];
      return t.insert(e, t.substr(b, e - b));
    }
    case Mutation::swap_lines: {
      const auto lines = lines_of(t);
      std::size_t i = below(lines.size()), j = below(lines.size());
      if (i == j) return t;
      if (i > j) std::swap(i, j);
      const std::string a = t.substr(lines[i].first, lines[i].second - lines[i].first);
      const std::string b = t.substr(lines[j].first, lines[j].second - lines[j].first);
      t.replace(lines[j].first, b.size(), a);  // the later one first: offsets before it stay valid
      return t.replace(lines[i].first, a.size(), b);
    }
    case Mutation::number: {
      const auto numbers = numbers_of(t);
      if (numbers.empty()) return t;
      const auto [b, e] = numbers[below(numbers.size())];
      const std::string old = t.substr(b, e - b);
      const std::size_t choice = below(kNumbers.size() + 1);
      const std::string value = choice < kNumbers.size() ? std::string(kNumbers[choice])
                                : old[0] == '-'          ? old.substr(1)
                                                         : "-" + old;
      return t.replace(b, e - b, value);
    }
    case Mutation::splice: {
      const std::size_t from = below(t.size());
      const std::size_t length = 1 + below(std::min<std::size_t>(t.size() - from, 256));
      return t.insert(below(t.size() + 1), t.substr(from, length));
    }
    case Mutation::delete_element:
    case Mutation::duplicate_element: {
      const auto starts = start_tags_of(t);
      if (starts.empty()) return t;
      const auto [b, e] = element_at(t, starts[below(starts.size())]);
      if (kind == Mutation::delete_element) return t.erase(b, e - b);
      return t.insert(e, t.substr(b, e - b));
    }
  }
  return t;
}

}  // namespace capkit::fuzz
