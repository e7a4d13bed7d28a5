#include "signature/lyndon_basis.hpp"

#include <algorithm>
#include <limits>
#include <list>
#include <map>
#include <mutex>
#include <string>

#include "core/error.hpp"

namespace lieshape::signature {

LyndonBasis::LyndonBasis(int dim, int level, std::size_t max_coefficients)
    : shape_(dim, level, max_coefficients) {
  const std::vector<Word> words = lyndon_words(dim, level, max_coefficients);
  if (words.size() >= std::numeric_limits<std::uint32_t>::max())
    throw ResourceLimit("Lyndon basis: too many words (" + std::to_string(words.size()) + ")");
  const std::size_t n = words.size();
  flat_index_.resize(n);
  level_of_.resize(n);
  left_.assign(n, 0);
  right_.assign(n, 0);
  level_begin_.assign(static_cast<std::size_t>(level) + 2, n);
  const auto d = static_cast<std::uint64_t>(dim);
  for (std::size_t i = 0; i < n; ++i) {
    const int m = static_cast<int>(words[i].size());
    std::uint64_t index = 0;
    for (int letter : words[i]) index = index * d + static_cast<std::uint64_t>(letter);
    flat_index_[i] = shape_.level_offset(m) + index;
    level_of_[i] = m;
    if (i == 0 || level_of_[i - 1] != m) level_begin_[static_cast<std::size_t>(m)] = i;
  }
  level_begin_[0] = 0;
  for (int m = level; m >= 1; --m)  // levels without words (only for d = 1) start where the next does
    if (level_begin_[static_cast<std::size_t>(m)] == n && m < level)
      level_begin_[static_cast<std::size_t>(m)] = level_begin_[static_cast<std::size_t>(m) + 1];

  // Standard factorisation w = u v (v the longest proper Lyndon suffix), found by lookup.
  for (std::size_t i = 0; i < n; ++i) {
    const int m = level_of_[i];
    if (m < 2) continue;
    const std::uint64_t index = flat_index_[i] - shape_.level_offset(m);
    std::uint64_t tail_size = shape_.level_size(m - 1);
    for (int split = 1; split < m; ++split, tail_size /= d) {
      const long right = find(m - split, index % tail_size);
      if (right < 0) continue;
      left_[i] = static_cast<std::uint32_t>(find(split, index / tail_size));
      right_[i] = static_cast<std::uint32_t>(right);
      break;
    }
  }

  // Expand every P_w once; cache levels < L (they are factors of longer words) and record the
  // off-diagonal entries <P_u, w> of the triangular system for Lyndon words w != u.
  expansions_.resize(level_begin_[static_cast<std::size_t>(level)]);
  std::size_t terms = 0;  // held in expansions_ and corrections_: the basis's memory, and its time
  for (std::size_t i = 0; i < n; ++i) {
    Expansion e = expansion_in_level(i);
    terms += e.size();
    if (terms > max_coefficients)
      throw ResourceLimit("the Lyndon basis of dimension " + std::to_string(dim) + " at level " + std::to_string(level) +
                          " needs more than " + std::to_string(max_coefficients) +
                          " terms of its brackets' expansions (the limit; they grow about as 2^level per word); "
                          "use a lower level");
    const int m = level_of_[i];
    const std::uint64_t own = flat_index_[i] - shape_.level_offset(m);
    for (const auto& [index, coefficient] : e) {
      if (index == own) continue;
      const long target = find(m, index);
      if (target < 0) continue;
      corrections_.push_back({static_cast<std::uint32_t>(target), static_cast<std::uint32_t>(i), coefficient});
    }
    if (i < expansions_.size()) expansions_[i] = std::move(e);
  }
}

long LyndonBasis::find(int m, std::uint64_t index) const {
  const std::size_t begin = level_begin_[static_cast<std::size_t>(m)];
  const std::size_t end = level_begin_[static_cast<std::size_t>(m) + 1];
  const std::size_t flat = shape_.level_offset(m) + index;
  const auto first = flat_index_.begin() + static_cast<long>(begin);
  const auto last = flat_index_.begin() + static_cast<long>(end);
  const auto it = std::lower_bound(first, last, flat);
  return (it != last && *it == flat) ? static_cast<long>(it - flat_index_.begin()) : -1;
}

LyndonBasis::Expansion LyndonBasis::expansion_in_level(std::size_t i) const {
  const int m = level_of_[i];
  if (m == 1) return {{flat_index_[i] - shape_.level_offset(1), 1.0}};
  const std::size_t u = left_[i], v = right_[i];
  const Expansion& a = u < expansions_.size() && !expansions_[u].empty() ? expansions_[u] : expansion_in_level(u);
  const Expansion b = v < expansions_.size() && !expansions_[v].empty() ? expansions_[v] : expansion_in_level(v);
  const std::uint64_t size_u = shape_.level_size(level_of_[u]);
  const std::uint64_t size_v = shape_.level_size(level_of_[v]);
  Expansion out;
  out.reserve(2 * a.size() * b.size());
  for (const auto& [ia, ca] : a)
    for (const auto& [ib, cb] : b) {
      out.emplace_back(ia * size_v + ib, ca * cb);   // P_u P_v
      out.emplace_back(ib * size_u + ia, -ca * cb);  // - P_v P_u
    }
  std::sort(out.begin(), out.end());
  Expansion merged;
  merged.reserve(out.size());
  for (const auto& term : out) {
    if (!merged.empty() && merged.back().first == term.first) merged.back().second += term.second;
    else merged.push_back(term);
  }
  merged.erase(std::remove_if(merged.begin(), merged.end(), [](const auto& t) { return t.second == 0.0; }),
               merged.end());
  return merged;
}

std::size_t LyndonBasis::bytes() const {
  std::size_t n = sizeof(*this) + flat_index_.capacity() * sizeof(std::size_t) + level_of_.capacity() * sizeof(int) +
                  (left_.capacity() + right_.capacity()) * sizeof(std::uint32_t) +
                  level_begin_.capacity() * sizeof(std::size_t) + corrections_.capacity() * sizeof(Correction) +
                  expansions_.capacity() * sizeof(Expansion);
  for (const Expansion& e : expansions_) n += e.capacity() * sizeof(Expansion::value_type);
  return n;
}

namespace {
struct CacheEntry {
  std::pair<int, int> key;
  std::shared_ptr<const LyndonBasis> basis;
  std::size_t bytes;
};
std::mutex cache_mutex;
std::list<CacheEntry> cache;  // most recently used first
std::size_t cache_budget = std::size_t(256) << 20;

void trim_cache(std::size_t total) {  // total: the cached bytes (plus one about to enter); lock held
  while (total > cache_budget && !cache.empty()) {
    total -= cache.back().bytes;
    cache.pop_back();
  }
}
}  // namespace

void LyndonBasis::set_cache_budget(std::size_t bytes) {
  std::lock_guard<std::mutex> lock(cache_mutex);
  cache_budget = bytes;
  std::size_t total = 0;
  for (const CacheEntry& e : cache) total += e.bytes;
  trim_cache(total);
}

std::shared_ptr<const LyndonBasis> LyndonBasis::cached(int dim, int level) {
  // The most recently used bases, at most cache_budget bytes together: a module that met many shapes
  // kept every basis (1.6 GiB after d = 2..58 at level 4, and then ran out of memory for d = 59,
  // which alone needs 184 MiB). A basis larger than the budget is returned but not kept.
  const std::pair<int, int> key{dim, level};
  {
    std::lock_guard<std::mutex> lock(cache_mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it)
      if (it->key == key) {
        cache.splice(cache.begin(), cache, it);
        return it->basis;
      }
  }
  auto basis = std::make_shared<const LyndonBasis>(dim, level);  // built outside the lock
  const std::size_t bytes = basis->bytes();
  std::lock_guard<std::mutex> lock(cache_mutex);
  for (const CacheEntry& e : cache)
    if (e.key == key) return e.basis;  // another thread built it meanwhile
  if (bytes > cache_budget) return basis;
  std::size_t total = bytes;
  for (const CacheEntry& e : cache) total += e.bytes;
  trim_cache(total);
  cache.push_front({key, basis, bytes});
  return basis;
}

Word LyndonBasis::word(std::size_t i) const {
  const int m = level_of_.at(i);
  std::uint64_t index = flat_index_[i] - shape_.level_offset(m);
  Word w(static_cast<std::size_t>(m));
  for (int k = m - 1; k >= 0; --k) {
    w[static_cast<std::size_t>(k)] = static_cast<int>(index % static_cast<std::uint64_t>(dim()));
    index /= static_cast<std::uint64_t>(dim());
  }
  return w;
}

std::string LyndonBasis::label(std::size_t i, LetterStyle style) const {
  return bracket_label(word(i), style);
}

std::vector<std::string> LyndonBasis::labels(LetterStyle style) const {
  std::vector<std::string> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(label(i, style));
  return out;
}

std::vector<std::pair<std::size_t, double>> LyndonBasis::bracket_expansion(std::size_t i) const {
  if (i >= size())
    throw InvalidArgument("Lyndon basis element " + std::to_string(i) + " out of range (size " +
                          std::to_string(size()) + ")");
  const std::size_t offset = shape_.level_offset(level_of_[i]);
  std::vector<std::pair<std::size_t, double>> out;
  for (const auto& [index, c] : expansion_in_level(i)) out.emplace_back(offset + index, c);
  return out;
}

VectorXd LyndonBasis::coordinates(const TruncatedTensor& x) const {
  if (x.shape() != shape_)
    throw DimensionMismatch("Lyndon coordinates: tensor of dimension " + std::to_string(x.shape().dim()) +
                            " level " + std::to_string(x.shape().level()) + ", basis has dimension " +
                            std::to_string(dim()) + " level " + std::to_string(level()));
  const double* c = x.coefficients().data();
  VectorXd out(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) out[static_cast<Eigen::Index>(i)] = c[flat_index_[i]];
  // Forward substitution, corrections sorted by source: out[source] is final when used.
  for (const Correction& k : corrections_) out[k.target] -= k.coefficient * out[k.source];
  return out;
}

TruncatedTensor LyndonBasis::expand(const VectorXd& coords) const {
  if (static_cast<std::size_t>(coords.size()) != size())
    throw DimensionMismatch("Lyndon expansion: " + std::to_string(coords.size()) +
                            " coordinates, basis has " + std::to_string(size()));
  TruncatedTensor out(shape_);
  for (std::size_t i = 0; i < size(); ++i) {
    const double ci = coords[static_cast<Eigen::Index>(i)];
    if (ci == 0.0) continue;
    const std::size_t offset = shape_.level_offset(level_of_[i]);
    for (const auto& [index, c] : expansion_in_level(i))
      out.coefficients()[static_cast<Eigen::Index>(offset + index)] += ci * c;
  }
  return out;
}

}  // namespace lieshape::signature
