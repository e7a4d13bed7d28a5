#include "signature/lyndon_words.hpp"

#include <string>

#include "core/error.hpp"

namespace lieshape::signature {

namespace {

void require_dim_level(int dim, int level, const char* what) {
  if (dim < 1) throw InvalidArgument(std::string(what) + ": dimension must be >= 1, got " + std::to_string(dim));
  if (level < 1)
    throw InvalidArgument(std::string(what) + ": level must be >= 1, got " + std::to_string(level));
}

std::string word_text(const Word& w) {
  std::string s;
  for (size_t i = 0; i < w.size(); ++i) s += (i ? "," : "") + std::to_string(w[i] + 1);
  return "(" + s + ")";
}

void append_label(const Word& w, size_t begin, size_t end, LetterStyle style, std::string& out) {
  if (end - begin == 1) {
    const int letter = w[begin] + 1;
    if (style == LetterStyle::IISignature && letter > 9) out += '?';
    else out += std::to_string(letter);
    return;
  }
  const Word part(w.begin() + static_cast<long>(begin), w.begin() + static_cast<long>(end));
  const size_t split = begin + standard_factorization(part);
  out += '[';
  append_label(w, begin, split, style, out);
  out += ',';
  append_label(w, split, end, style, out);
  out += ']';
}

}  // namespace

bool is_lyndon(const Word& w) {
  const size_t n = w.size();
  if (n == 0) return false;
  for (size_t i = 1; i < n; ++i) {
    // compare w with its rotation starting at i; a Lyndon word is strictly smaller.
    size_t k = 0;
    while (k < n && w[(i + k) % n] == w[k]) ++k;
    if (k == n || w[(i + k) % n] < w[k]) return false;
  }
  return true;
}

std::vector<Word> lyndon_words(int dim, int level, std::size_t max_words) {
  require_dim_level(dim, level, "Lyndon words");
  if (witt_dimension(dim, level) > max_words)
    throw ResourceLimit("there are " + std::to_string(witt_dimension(dim, level)) +
                        " Lyndon words over " + std::to_string(dim) + " letters up to length " +
                        std::to_string(level) + "; the limit is " + std::to_string(max_words));
  if (dim == 1) return {Word{0}};
  // Duval's algorithm yields all Lyndon words of length <= level in lexicographic order;
  // a stable split by length gives iisignature's order.
  std::vector<std::vector<Word>> by_length(static_cast<size_t>(level));
  Word w{0};
  while (!w.empty()) {
    by_length[w.size() - 1].push_back(w);
    const size_t m = w.size();
    while (w.size() < static_cast<size_t>(level)) w.push_back(w[w.size() - m]);
    while (!w.empty() && w.back() == dim - 1) w.pop_back();
    if (!w.empty()) ++w.back();
  }
  std::vector<Word> out;
  out.reserve(static_cast<size_t>(witt_dimension(dim, level)));
  for (auto& level_words : by_length)
    for (auto& word : level_words) out.push_back(std::move(word));
  return out;
}

std::size_t standard_factorization(const Word& w) {
  if (w.size() < 2 || !is_lyndon(w))
    throw InvalidArgument("standard factorisation needs a Lyndon word of length >= 2, got " + word_text(w));
  for (size_t i = 1; i < w.size(); ++i)
    if (is_lyndon(Word(w.begin() + static_cast<long>(i), w.end()))) return i;
  return w.size() - 1;  // unreachable: the last letter is always a Lyndon suffix
}

std::string bracket_label(const Word& w, LetterStyle style) {
  if (!is_lyndon(w)) throw InvalidArgument("bracket label needs a Lyndon word, got " + word_text(w));
  std::string out;
  append_label(w, 0, w.size(), style, out);
  return out;
}

int mobius(int n) {
  if (n < 1) throw InvalidArgument("Moebius function needs n >= 1, got " + std::to_string(n));
  int result = 1;
  for (int p = 2; static_cast<long long>(p) * p <= n; ++p) {
    if (n % p != 0) continue;
    n /= p;
    if (n % p == 0) return 0;  // squared prime factor
    result = -result;
  }
  if (n > 1) result = -result;
  return result;
}

std::uint64_t lyndon_word_count(int dim, int m) {
  require_dim_level(dim, m, "Lyndon word count");
  if (dim == 1) return m == 1 ? 1 : 0;  // the single letter is the only Lyndon word
  const std::uint64_t limit = std::uint64_t(1) << 62;
  long long sum = 0;  // |sum| <= 2 d^m < 2^63
  for (int x = 1; x <= m; ++x) {
    if (m % x != 0) continue;
    std::uint64_t power = 1;
    for (int k = 0; k < x; ++k) {
      if (power > limit / static_cast<std::uint64_t>(dim))
        throw ResourceLimit("Witt's formula (4.29): " + std::to_string(dim) + "^" + std::to_string(m) +
                            " does not fit in 62 bits");
      power *= static_cast<std::uint64_t>(dim);
    }
    sum += mobius(m / x) * static_cast<long long>(power);
  }
  return static_cast<std::uint64_t>(sum / m);
}

std::uint64_t witt_dimension(int dim, int level) {
  require_dim_level(dim, level, "Witt's formula (4.29)");
  if (dim == 1) return 1;
  std::uint64_t total = 0;
  for (int l = 1; l <= level; ++l) total += lyndon_word_count(dim, l);
  return total;
}

}  // namespace lieshape::signature
