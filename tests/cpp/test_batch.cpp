// batch/: SHA-256 against FIPS 180-4 vectors, the pair numbering, pair_distances against
// distance_matrix, cost-balanced splitting, part files (round trip to the bit, damaged files),
// the pair store (gaps, overlaps, foreign parts), an MPI rank's job against rank 0's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "analysis/distance_matrix.hpp"
#include "analysis/pair_index.hpp"
#include "batch/pair_cost.hpp"
#include "batch/pair_partition.hpp"
#include "batch/pair_store.hpp"
#include "batch/part_file.hpp"
#include "batch/rank_job_check.hpp"
#include "batch/sha256.hpp"
#include "core/error.hpp"

using namespace lieshape;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

batch::JobHeader header(int n, const std::string& options = "--method=dp --preset=default") {
  batch::JobHeader h;
  h.inputs_sha256 = batch::sha256_hex("inputs");
  h.options = options;
  for (int i = 0; i < n; ++i) h.names.push_back("c" + std::to_string(i) + ".amc");
  batch::finish_job_header(h);
  return h;
}

// A deterministic pair value with full-precision bits.
double value(int i, int j) { return std::sqrt(2.0 + i) * std::exp(0.1 * j) / 3.0; }

batch::Part make_part(const batch::JobHeader& h, batch::PairRange r, batch::ShardSpec s = {0, 0}) {
  const analysis::PairIndex index(static_cast<int>(h.names.size()));
  batch::Part p;
  p.header = h;
  p.range = r;
  p.shard = s;
  for (std::size_t k = r.first; k < r.end; ++k) {
    const auto [i, j] = index.pair_at(k);
    p.values.push_back(value(i, j));
  }
  return p;
}

}  // namespace

TEST(Sha256, Fips180Vectors) {
  EXPECT_EQ(batch::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(batch::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(batch::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(batch::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShot) {
  std::string text;
  for (int k = 0; k < 1000; ++k) text += static_cast<char>(k * 37 % 256);
  for (std::size_t cut : {0, 1, 55, 56, 63, 64, 65, 500, 1000}) {
    batch::Sha256 h;
    h.update(std::string_view(text).substr(0, cut));
    h.update(std::string_view(text).substr(cut));
    EXPECT_EQ(h.hex(), batch::sha256_hex(text)) << cut;
  }
}

TEST(PairIndex, RowMajorUpperTriangle) {
  const analysis::PairIndex index(7);
  EXPECT_EQ(index.pairs(), 21u);
  std::size_t p = 0;
  for (int i = 0; i < 7; ++i)
    for (int j = i + 1; j < 7; ++j, ++p) {
      EXPECT_EQ(index.pair_at(p), std::make_pair(i, j));
      EXPECT_EQ(index.index_of(i, j), p);
    }
  EXPECT_THROW(index.pair_at(21), InvalidArgument);
  EXPECT_THROW(index.index_of(3, 3), InvalidArgument);
  EXPECT_EQ(analysis::PairIndex(0).pairs(), 0u);
  EXPECT_EQ(analysis::PairIndex(1).pairs(), 0u);
  EXPECT_THROW(analysis::PairIndex(-1), InvalidArgument);
}

TEST(PairDistances, RangeEqualsTheMatrixEntriesForAnyThreadCount) {
  const int n = 13;
  const RowMatrix D = analysis::distance_matrix(n, value);
  const analysis::PairIndex index(n);
  for (int threads : {1, 3}) {
    analysis::DistanceMatrixOptions o;
    o.threads = threads;
    std::size_t calls = 0;
    o.progress = [&](std::size_t done, std::size_t total) {
      ++calls;
      EXPECT_EQ(total, 40u);
      EXPECT_LE(done, total);
    };
    const std::vector<double> v = analysis::pair_distances(n, value, 17, 57, o);
    ASSERT_EQ(v.size(), 40u);
    EXPECT_EQ(calls, 40u);
    for (std::size_t k = 0; k < v.size(); ++k) {
      const auto [i, j] = index.pair_at(17 + k);
      EXPECT_TRUE(same_bits(v[k], D(i, j)));
    }
  }
  EXPECT_THROW(analysis::pair_distances(n, value, 5, 4), InvalidArgument);
  EXPECT_THROW(analysis::pair_distances(n, value, 0, 79), InvalidArgument);
  EXPECT_TRUE(analysis::pair_distances(n, value, 9, 9).empty());
}

TEST(SplitByCost, ContiguousCoveringAndBalancedByCostNotCount) {
  // Clip lengths differing 40x, as whole CMU clips do.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> len(130, 5200);
  std::vector<int> samples(60);
  for (int& s : samples) s = len(rng);
  study::StudyOptions dp;
  const auto cost = [&](int i, int j) { return batch::estimated_pair_cost(dp, samples[i], samples[j]); };
  const analysis::PairIndex index(60);
  const std::uint64_t total = batch::range_cost(index, {0, index.pairs()}, cost);
  std::uint64_t largest = 0;
  for (int i = 0; i < 60; ++i)
    for (int j = i + 1; j < 60; ++j) largest = std::max(largest, cost(i, j));
  for (int pieces : {1, 2, 7, 64}) {
    const auto parts = batch::split_by_cost(index, {0, index.pairs()}, pieces, cost);
    ASSERT_EQ(parts.size(), static_cast<std::size_t>(pieces));
    EXPECT_EQ(parts.front().first, 0u);
    EXPECT_EQ(parts.back().end, index.pairs());
    std::uint64_t sum = 0;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (k > 0) EXPECT_EQ(parts[k].first, parts[k - 1].end);
      const std::uint64_t c = batch::range_cost(index, parts[k], cost);
      sum += c;
      EXPECT_LE(c, total / static_cast<std::uint64_t>(pieces) + largest) << pieces << " " << k;
    }
    EXPECT_EQ(sum, total);
    EXPECT_EQ(parts, batch::split_by_cost(index, {0, index.pairs()}, pieces, cost));  // deterministic
  }
  // An equal pair count per shard would be far less balanced here: rows of long clips cost more.
  const auto by_cost = batch::split_by_cost(index, {0, index.pairs()}, 7, cost);
  const auto by_count = batch::split_by_cost(index, {0, index.pairs()}, 7, [](int, int) { return std::uint64_t{1}; });
  std::uint64_t worst_cost = 0, worst_count = 0;
  for (int k = 0; k < 7; ++k) {
    worst_cost = std::max(worst_cost, batch::range_cost(index, by_cost[k], cost));
    worst_count = std::max(worst_count, batch::range_cost(index, by_count[k], cost));
  }
  EXPECT_LT(worst_cost, worst_count);
  // More pieces than pairs: the extra pieces are empty.
  const analysis::PairIndex small(3);
  const auto many = batch::split_by_cost(small, {0, 3}, 5, [](int, int) { return std::uint64_t{1}; });
  std::size_t covered = 0;
  for (const auto& r : many) covered += r.size();
  EXPECT_EQ(covered, 3u);
  EXPECT_EQ(many.back().end, 3u);
}

TEST(SplitIntoBlocks, TargetCostAndMinimumPairs) {
  const analysis::PairIndex index(30);
  const auto unit = [](int, int) { return std::uint64_t{1}; };
  const auto blocks = batch::split_into_blocks(index, {{0, 100}, {200, 435}}, 10, 1, unit);
  std::size_t covered = 0;
  for (const auto& b : blocks) {
    EXPECT_FALSE(b.empty());
    EXPECT_LE(b.size(), 10u);
    covered += b.size();
  }
  EXPECT_EQ(covered, 335u);
  for (const auto& b : batch::split_into_blocks(index, {{0, 100}}, 1, 25, unit)) EXPECT_GE(b.size(), 25u);
}

TEST(ParseShard, AcceptsIOverNAndExplainsErrors) {
  const batch::ShardSpec s = batch::parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"0/4", "5/4", "3", "a/4", "1/0", "-1/4", "1/4/5", ""}) {
    try {
      batch::parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("expected I/N"), std::string::npos) << e.what();
    }
  }
}

// 1-based number of the first line starting with `prefix`.
static int line_of(const std::string& text, const std::string& prefix) {
  int line = 1;
  for (std::size_t p = 0; p < text.size(); p = text.find('\n', p) + 1, ++line)
    if (text.compare(p, prefix.size(), prefix) == 0) return line;
  return 0;
}

TEST(PartFile, RoundTripIsExactToTheBit) {
  const batch::JobHeader h = header(9);
  batch::Part p = make_part(h, {5, 23}, {2, 3});
  p.values[0] = 0.0;
  p.values[1] = 5e-324;  // smallest subnormal
  p.values[2] = 1.7976931348623157e308;
  const std::string text = batch::write_part(p);
  const batch::Part q = batch::parse_part(text, "p.part");
  EXPECT_EQ(q.header.job, h.job);
  EXPECT_EQ(q.header.names, h.names);
  EXPECT_EQ(q.range, p.range);
  EXPECT_EQ(q.shard.index, 2);
  EXPECT_EQ(q.shard.count, 3);
  ASSERT_EQ(q.values.size(), p.values.size());
  for (std::size_t k = 0; k < p.values.size(); ++k) EXPECT_TRUE(same_bits(p.values[k], q.values[k])) << k;
  EXPECT_EQ(batch::write_part(q), text);
}

TEST(PartFile, DamagedFilesAreClearErrors) {
  const std::string text = batch::write_part(make_part(header(6), {0, 15}));
  const auto error_of = [](const std::string& t) {
    try {
      batch::parse_part(t, "x.part");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Truncated: the end line (or more) is missing.
  EXPECT_NE(error_of(text.substr(0, text.rfind("end "))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(text.substr(0, text.size() / 2)).find("x.part:"), std::string::npos);
  // A name edited: the job line no longer matches.
  std::string renamed = text;
  renamed.replace(renamed.find("name c2.amc"), 11, "name zz.amc");
  EXPECT_NE(error_of(renamed).find("does not match"), std::string::npos);
  // A pair line out of place, a bad number, not a part at all.
  std::string swapped = text;
  swapped.replace(swapped.find("pair 0 2 "), 9, "pair 0 3 ");
  EXPECT_NE(error_of(swapped).find("expected pair 0 2"), std::string::npos);
  std::string negative = text;
  negative.replace(negative.find("pair 0 1 ") + 9, 1, "-");
  EXPECT_NE(error_of(negative).find("finite number >= 0"), std::string::npos);
  EXPECT_NE(error_of("motion,a,b\n").find("not a lieshape part file"), std::string::npos);
  // A distance or the shard line changed to other valid values: only the end line's checksum
  // over the lines above it notices.
  std::string edited = text;
  const std::size_t at = edited.find("pair 0 1 ") + 9;
  edited.replace(at, edited.find('\n', at) - at, "9.99");
  EXPECT_NE(error_of(edited).find("x.part:" + std::to_string(line_of(edited, "end ")) + ": end: the checksum does not match"),
            std::string::npos)
      << error_of(edited);
  std::string reshard = text;
  reshard.replace(reshard.find("shard 0 0"), 9, "shard 1 1");
  EXPECT_NE(error_of(reshard).find("checksum does not match"), std::string::npos);
  std::string no_sum = text.substr(0, text.rfind(' ')) + "\n";
  EXPECT_NE(error_of(no_sum).find("expected 'end <pairs> <sha256"), std::string::npos);
  // Format 1 (no checksum) is named, not just refused.
  std::string v1 = text;
  v1.replace(0, 16, "lieshape-pairs 1");
  EXPECT_NE(error_of(v1).find("older lieshape (part format 1"), std::string::npos) << error_of(v1);
}

TEST(PairStore, MergesPartsAndFindsGapsOverlapsAndForeignParts) {
  const batch::JobHeader h = header(8);  // 28 pairs
  batch::PairStore store(h, {0, 28});
  store.add(make_part(h, {0, 10}), "a.part");
  store.add(make_part(h, {20, 28}), "c.part");
  EXPECT_FALSE(store.complete());
  ASSERT_EQ(store.missing().size(), 1u);
  EXPECT_EQ(store.missing()[0], (batch::PairRange{10, 20}));
  try {
    store.values();
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("10 of 28 pairs are missing: pairs 10..19 (c1.amc, c5.amc)..(c3.amc, c5.amc)"),
              std::string::npos)
        << e.what();
  }
  // Overlap: refused when strict (merge), accepted with identical values (checkpoints).
  EXPECT_THROW(store.add(make_part(h, {8, 12}), "b.part"), InvalidArgument);
  batch::PairStore lenient(h, {0, 28});
  lenient.add(make_part(h, {0, 12}), "a.part", true);
  lenient.add(make_part(h, {8, 28}), "b.part", true);
  EXPECT_TRUE(lenient.complete());
  batch::Part changed = make_part(h, {5, 6});
  changed.values[0] += 1e-15;
  EXPECT_THROW(lenient.add(changed, "d.part", true), InvalidArgument);
  // The full matrix.
  const analysis::NamedDistanceMatrix m = lenient.matrix();
  EXPECT_EQ(m.names, h.names);
  EXPECT_TRUE(same_bits(m.values(2, 5), value(2, 5)));
  EXPECT_TRUE(same_bits(m.values(5, 2), value(2, 5)));
  EXPECT_EQ(m.values(3, 3), 0.0);
  // A part of another job: the differing option is named.
  try {
    store.add(make_part(header(8, "--depth=4 --method=dp --preset=default"), {10, 20}), "other.part");
    ADD_FAILURE();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("other.part: belongs to another job"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("it has --depth=4 where a.part has nothing else"), std::string::npos)
        << e.what();
  }
}

// lieshape-mpi: a rank that loaded other inputs, another manifest or other options than rank 0
// is named with its host and told what differs; the same job is no error. Rank 0's header
// travels as a job.part's text, so it is compared after that round trip.
TEST(RankJobCheck, ARankWithAnotherJobIsNamedWithItsHostAndTheDifference) {
  const batch::JobHeader root = header(8);
  batch::Part sent;
  sent.header = root;
  const batch::JobHeader received = batch::parse_part(batch::write_part(sent), "rank 0's job").header;
  EXPECT_EQ(batch::rank_job_mismatch(received, "node01", header(8), 3, "node07"), "");

  batch::JobHeader other_clip = root;
  other_clip.inputs_sha256 = batch::sha256_hex("other inputs");
  batch::finish_job_header(other_clip);
  std::string why = batch::rank_job_mismatch(received, "node01", other_clip, 3, "node07");
  EXPECT_NE(why.find("rank 3 (host node07): belongs to another job than rank 0 (host node01)"), std::string::npos) << why;
  EXPECT_NE(why.find("its inputs (manifest, clip files or joint map) differ"), std::string::npos) << why;
  EXPECT_NE(why.find("the copies that host node07 reads"), std::string::npos) << why;
  EXPECT_NE(why.find("Nothing was computed"), std::string::npos) << why;

  why = batch::rank_job_mismatch(received, "node01", header(9), 1, "node02");  // a clip more: other pair numbers
  EXPECT_NE(why.find("rank 1 (host node02): belongs to another job"), std::string::npos) << why;
  EXPECT_NE(why.find("its clips differ (9 vs 8 names"), std::string::npos) << why;

  why = batch::rank_job_mismatch(received, "node01", header(8, "--depth=4 --method=dp --preset=default"), 1, "node01");
  EXPECT_NE(why.find("its options differ: it has --depth=4 where rank 0 (host node01) has nothing else"),
            std::string::npos)
      << why;
}

TEST(PairCost, ModelFollowsTheDpGridAndIsFlatForLogSignatures) {
  study::StudyOptions dp;
  // The pair is compared at the finer count (resolution policy): exactly up to 257 samples ...
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 201), 200u * 200u);
  EXPECT_EQ(batch::estimated_pair_cost(dp, 201, 131), batch::estimated_pair_cost(dp, 131, 201));
  // ... by one full-band single-precision search up to 2049 (half the exact cost) ...
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 401), 400u * 400u / 2);
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 2049), 2048u * 2048u / 2);
  // ... by the multi-resolution DP's band above, unless the exact DP is asked for.
  // 5000 segments coarsen to 2500, 1250 <= 2048: full-band single-precision searches of 1250^2,
  // forward and reversed (the corridor) ...
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 5001), 2u * 5000u * (2u * 16u + 1u) + 1250u * 1250u);
  // ... or forward only without it.
  dp.dp.multires.slack = 0.0;
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 5001), 2u * 5000u * (2u * 16u + 1u) + 1250u * 1250u / 2);
  dp.dp.exact = true;
  EXPECT_EQ(batch::estimated_pair_cost(dp, 131, 5001), 5000u * 5000u);
  study::StudyOptions logsig;
  logsig.method = study::Method::LogSignature;
  EXPECT_EQ(batch::estimated_pair_cost(logsig, 131, 5000), 1u);
}
