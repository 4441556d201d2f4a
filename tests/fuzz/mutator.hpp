// A small deterministic mutator for the fuzz tests of the input readers (issue 15, item 4): text inputs
// (TOML specs, --set strings, LAMMPS data files) and binary files (HDF5 checkpoints), mutated the ways
// real inputs go bad: truncated, bytes flipped, numbers replaced by NaN / 1e308 / negative / 0, a value
// of the wrong type (a string or table where a number is expected), lines duplicated (duplicate keys and
// sections), deleted or swapped, garbage inserted. Seeded dem::Rng (xoshiro256**, the same sequence on
// every compiler), so every case is reproducible from its seed and index; describe() names what was done.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace dem::fuzz {

// Numbers a reader must either refuse or survive.
inline const std::vector<std::string>& odd_numbers() {
  static const std::vector<std::string> v = {
      "nan", "-nan", "inf", "-inf", "NaN", "1e308", "-1e308", "1e309", "1.7976931348623157e308", "0", "-0", "0.0",
      "-0.0", "-1", "-1.0", "-2.5", "1e-308", "4.9e-324", "1e-320", "9223372036854775807", "9223372036854775808",
      "-9223372036854775808", "-9223372036854775809", "99999999999999999999", "2147483647", "2147483648",
      "4294967295", "4294967296", "4294967297", "1e18", "-1e18", "1e300", "0x7fffffffffffffff", "1.5", "0.5",
      "1e5", "3", "1", "2", "+1", "1_000", "1.", ".5", "1e", "--1", "0b101", "0o17"};
  return v;
}

// Values of the wrong type (or shape) where any value is expected, in TOML syntax.
inline const std::vector<std::string>& odd_values() {
  static const std::vector<std::string> v = {
      "\"text\"", "\"\"", "\"nanR_s\"", "\"infR_s\"", "\"-0.4R_s\"", "\"1e308R_s\"", "\"0R_s\"", "\"R_s\"", "\"0.4r_s\"",
      "\"1e400R_s\"", "{ a = 1 }", "{}", "[1, 2]", "[]", "[[1], [2]]", "[\"a\", 1]", "true", "false",
      "1979-05-27", "1979-05-27T07:32:00Z", "07:32:00", "'literal'", "\"\"\"multi\nline\"\"\"", "\"\\u0000\"",
      "\"a\\nb\"", "[nan]", "[inf, -1]", "[0]", "[\"0.4R_s\", \"0.4R_s\"]", "{ 0 = \"mobile\" }", "{ 1 = 2 }",
      "{ x = \"mobile\" }", "{ 1 = \"free\" }", "\"state\"", "\"lammps\"", "\"pack\"", "\"/nonexistent\"", "\".\""};
  return v;
}

class Mutator {
 public:
  // `dictionary`: lines typical of the format (section keywords, headers, keys), inserted as mutations.
  explicit Mutator(std::uint64_t seed, std::vector<std::string> dictionary = {})
      : rng_(seed), dictionary_(std::move(dictionary)) {}

  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_.next_u64() % n; }
  bool chance(int percent) { return below(100) < static_cast<std::uint64_t>(percent); }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }

  // 1 to 3 text mutations stacked (most cases one).
  std::string text(const std::string& in) {
    log_.clear();
    std::string s = in;
    const int n = chance(70) ? 1 : chance(70) ? 2 : 3;
    for (int k = 0; k < n; ++k) s = text_once(s);
    return s;
  }

  // 1 to 3 byte-level mutations stacked, for binary files.
  std::string bytes(const std::string& in) {
    log_.clear();
    std::string s = in;
    const int n = chance(70) ? 1 : chance(70) ? 2 : 3;
    for (int k = 0; k < n; ++k) s = bytes_once(s);
    return s;
  }

  // What the last text() or bytes() did, e.g. "replace_number@120 '0.5'->'nan'; delete_line 7".
  const std::string& describe() const { return log_; }

 private:
  void note(const std::string& what) { log_ += (log_.empty() ? "" : "; ") + what; }

  static std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t nl = s.find('\n', start);
      if (nl == std::string::npos) {
        if (start < s.size()) out.push_back(s.substr(start));
        break;
      }
      out.push_back(s.substr(start, nl - start));
      start = nl + 1;
    }
    return out;
  }
  static std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  }

  // Positions [begin, end) of number-like tokens: a digit (or sign or dot before a digit) not inside a word.
  static std::vector<std::pair<std::size_t, std::size_t>> numbers_in(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool digit = std::isdigit(static_cast<unsigned char>(s[i]));
      const bool lead = (s[i] == '-' || s[i] == '+' || s[i] == '.') && i + 1 < s.size() &&
                        std::isdigit(static_cast<unsigned char>(s[i + 1]));
      if (!(digit || lead) || (i > 0 && (word(s[i - 1]) || s[i - 1] == '.'))) continue;
      std::size_t j = i + 1;
      while (j < s.size() && std::strchr("0123456789.eE+-_", s[j]) != nullptr) ++j;
      out.push_back({i, j});
      i = j - 1;
    }
    return out;
  }

  // Whitespace-separated tokens.
  static std::vector<std::pair<std::size_t, std::size_t>> tokens_in(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      const std::size_t b = i;
      while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i > b) out.push_back({b, i});
    }
    return out;
  }

  std::string text_once(const std::string& s) {
    switch (below(12)) {
      case 0: {  // truncated
        const std::size_t at = below(s.size() + 1);
        note("truncate@" + std::to_string(at));
        return s.substr(0, at);
      }
      case 1: {  // a byte flipped (one bit, or any value)
        if (s.empty()) break;
        std::string t = s;
        const std::size_t at = below(s.size());
        t[at] = static_cast<char>(chance(50) ? t[at] ^ static_cast<char>(1u << below(8)) : static_cast<char>(below(256)));
        note("flip_byte@" + std::to_string(at));
        return t;
      }
      case 2:
      case 3:
      case 4: {  // a number replaced by an odd one, or negated
        const auto nums = numbers_in(s);
        if (nums.empty()) break;
        const auto [b, e] = pick(nums);
        const std::string old = s.substr(b, e - b);
        const std::string repl = chance(15) ? (old[0] == '-' ? old.substr(1) : "-" + old) : pick(odd_numbers());
        note("replace_number@" + std::to_string(b) + " '" + old + "'->'" + repl + "'");
        return s.substr(0, b) + repl + s.substr(e);
      }
      case 5:
      case 6: {  // a value of the wrong type: after '=' (TOML), else a whitespace token
        auto lines = lines_of(s);
        std::vector<std::size_t> with_eq;
        for (std::size_t k = 0; k < lines.size(); ++k)
          if (const auto eq = lines[k].find('='); eq != std::string::npos && lines[k].find('#') > eq) with_eq.push_back(k);
        const std::string repl = chance(30) ? pick(odd_numbers()) : pick(odd_values());
        if (!with_eq.empty()) {
          const std::size_t k = pick(with_eq);
          const std::size_t eq = lines[k].find('=');
          note("replace_value line " + std::to_string(k + 1) + " -> " + repl);
          lines[k] = lines[k].substr(0, eq + 1) + " " + repl;
          return join(lines);
        }
        const auto toks = tokens_in(s);
        if (toks.empty()) break;
        const auto [b, e] = pick(toks);
        note("replace_token@" + std::to_string(b) + " -> " + repl);
        return s.substr(0, b) + repl + s.substr(e);
      }
      case 7: {  // a line deleted
        auto lines = lines_of(s);
        if (lines.empty()) break;
        const std::size_t k = below(lines.size());
        lines.erase(lines.begin() + static_cast<long>(k));
        note("delete_line " + std::to_string(k + 1));
        return join(lines);
      }
      case 8: {  // a line duplicated elsewhere (duplicate keys, sections, atoms)
        auto lines = lines_of(s);
        if (lines.empty()) break;
        const std::size_t k = below(lines.size()), to = below(lines.size() + 1);
        lines.insert(lines.begin() + static_cast<long>(to), lines[k]);
        note("duplicate_line " + std::to_string(k + 1) + " at " + std::to_string(to + 1));
        return join(lines);
      }
      case 9: {  // two lines swapped
        auto lines = lines_of(s);
        if (lines.size() < 2) break;
        const std::size_t a = below(lines.size()), b = below(lines.size());
        std::swap(lines[a], lines[b]);
        note("swap_lines " + std::to_string(a + 1) + " " + std::to_string(b + 1));
        return join(lines);
      }
      case 10: {  // a line of the format inserted (a section keyword, a header, a key)
        if (dictionary_.empty()) break;
        auto lines = lines_of(s);
        const std::size_t to = below(lines.size() + 1);
        const std::string& l = pick(dictionary_);
        lines.insert(lines.begin() + static_cast<long>(to), l);
        note("insert_line at " + std::to_string(to + 1) + ": " + l);
        return join(lines);
      }
      case 11: {  // garbage inserted, or a range of bytes deleted
        std::string t = s;
        const std::size_t at = below(s.size() + 1);
        if (chance(50) && !s.empty()) {
          const std::size_t len = 1 + below(std::min<std::size_t>(16, s.size() - std::min(at, s.size() - 1)));
          const std::size_t from = std::min(at, s.size() - 1);
          t.erase(from, len);
          note("delete_bytes@" + std::to_string(from) + "+" + std::to_string(len));
          return t;
        }
        static const std::vector<std::string> junk = {"=", "[", "]", "\"", "'", "#", "\n", "\r", "\t", "{", "}", ",", "\\",
                                                      "[[x]]", "\xff", "\xc3", "\x00", " = 1", "\n[]\n", "\n=\n", ".", "e9"};
        const std::string& j = pick(junk);
        t.insert(at, j.empty() ? std::string(1, '\0') : j);
        note("insert_junk@" + std::to_string(at));
        return t;
      }
    }
    // Nothing applicable (an empty input, no numbers): truncate by one byte, or leave it empty.
    note("noop");
    return s.empty() ? s : s.substr(0, s.size() - 1);
  }

  std::string bytes_once(const std::string& s) {
    if (s.empty()) return s;
    std::string t = s;
    switch (below(6)) {
      case 0: {
        const std::size_t at = below(s.size());
        note("truncate@" + std::to_string(at));
        return s.substr(0, at);
      }
      case 1: {
        const std::size_t at = below(s.size());
        t[at] = static_cast<char>(t[at] ^ static_cast<char>(1u << below(8)));
        note("flip_bit@" + std::to_string(at));
        return t;
      }
      case 2: {
        const std::size_t at = below(s.size());
        t[at] = static_cast<char>(pick(std::vector<int>{0x00, 0xff, 0x7f, 0x80, static_cast<int>(below(256))}));
        note("set_byte@" + std::to_string(at));
        return t;
      }
      case 3: {
        const std::size_t at = below(s.size()), len = std::min<std::size_t>(1 + below(64), s.size() - at);
        std::memset(t.data() + at, chance(50) ? 0x00 : 0xff, len);
        note("fill@" + std::to_string(at) + "+" + std::to_string(len));
        return t;
      }
      case 4: {  // an odd double (or int64) over 8 aligned bytes: raw data of datasets
        if (s.size() < 8) break;
        const std::size_t at = below(s.size() / 8) * 8;
        static const std::vector<double> odd = {std::numeric_limits<double>::quiet_NaN(), 1e308, -1e308,
                                                std::numeric_limits<double>::infinity(), -1.0, 0.0, 1e-320, 4e9};
        static const std::vector<std::int64_t> odd_int = {-1, 0, 1LL << 40, INT64_MAX, INT64_MIN, 4294967296LL, 7};
        if (chance(50)) {
          const double x = pick(odd);
          std::memcpy(t.data() + at, &x, 8);
        } else {
          const std::int64_t x = pick(odd_int);
          std::memcpy(t.data() + at, &x, 8);
        }
        note("odd_word@" + std::to_string(at));
        return t;
      }
      case 5: {  // a block copied over another place
        const std::size_t len = 1 + below(std::min<std::size_t>(256, s.size()));
        const std::size_t from = below(s.size() - len + 1), to = below(s.size() - len + 1);
        std::memmove(t.data() + to, s.data() + from, len);
        note("copy@" + std::to_string(from) + "->" + std::to_string(to) + "+" + std::to_string(len));
        return t;
      }
    }
    const std::size_t at = below(s.size());
    t[at] = static_cast<char>(~t[at]);
    note("invert@" + std::to_string(at));
    return t;
  }

  Rng rng_;
  std::vector<std::string> dictionary_;
  std::string log_;
};

}  // namespace dem::fuzz
