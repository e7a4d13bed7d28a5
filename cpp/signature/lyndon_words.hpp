#pragma once
/// \file lyndon_words.hpp
/// Lyndon words, their standard bracketing, and Witt's dimension formula (thesis 4.3.2,
/// Table 4.1, (4.29)-(4.30)).
///
/// Conventions (tested in tests/cpp/test_lyndon_words.cpp):
///  - A word is a sequence of 0-based letters 0..d-1; labels print letter i as i + 1 like
///    iisignature, which prints letters 10, 11, ... as '?' (LetterStyle::IISignature);
///    LetterStyle::Numbers prints them as numbers instead.
///  - Words are ordered by length, then lexicographically (iisignature's basis order).
///  - The standard factorisation of a Lyndon word w (|w| >= 2) is w = u v with v the longest
///    proper suffix of w that is a Lyndon word; the standard bracketing is
///    sigma(w) = [sigma(u), sigma(v)], sigma(letter) = letter (Table 4.1: 122 -> [[1,2],2]).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lieshape::signature {

using Word = std::vector<int>;

enum class LetterStyle { IISignature, Numbers };

/// True if w is non-empty and strictly smaller than each of its proper suffixes (rotations).
bool is_lyndon(const Word& w);

/// All Lyndon words over d letters of length 1..level, ordered by length then lexicographically.
/// Refuses (ResourceLimit) when there would be more than `max_words`, InvalidArgument for
/// dim < 1 or level < 1.
std::vector<Word> lyndon_words(int dim, int level, std::size_t max_words = std::size_t(1) << 24);

/// Length of u in the standard factorisation w = u v. Throws InvalidArgument unless w is a
/// Lyndon word of length >= 2.
std::size_t standard_factorization(const Word& w);

/// The standard bracketing sigma(w) as text, e.g. "[1,[1,2]]" (iisignature's `basis` labels).
/// Throws InvalidArgument unless w is a Lyndon word.
std::string bracket_label(const Word& w, LetterStyle style = LetterStyle::IISignature);

/// The Moebius function (4.30), n >= 1.
int mobius(int n);

/// Number of Lyndon words of length exactly m over d letters: (1/m) sum_{x | m} mu(m/x) d^x,
/// the level-m term of (4.29). Throws ResourceLimit if d^m does not fit in 62 bits.
std::uint64_t lyndon_word_count(int dim, int m);

/// Witt's formula (4.29): the dimension of the free Lie algebra on d generators truncated at
/// `level`, i.e. the length of the log-signature (d = 3: 3, 6, 14, 32, 80, 196, 508).
std::uint64_t witt_dimension(int dim, int level);

}  // namespace lieshape::signature
