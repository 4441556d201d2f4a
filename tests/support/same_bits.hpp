// Bitwise equality of two arrays (NaN-safe, unlike ==): what determinism and resume tests assert.
#pragma once

#include <cstring>
#include <vector>

namespace dem::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);  // no memcmp of null
}

}  // namespace dem::test
