#include "batch/part_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "batch/sha256.hpp"
#include "core/error.hpp"
#include "io/decimal.hpp"

namespace lieshape::batch {

namespace {

constexpr const char* kMagic = "lieshape-pairs 2";
// Format 1 had no checksum of its pairs (the `end` line held only the count).
constexpr const char* kMagicFormat1 = "lieshape-pairs 1";

bool has_line_break(const std::string& s) { return s.find_first_of("\r\n") != std::string::npos; }

std::string format_value(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Line-by-line reader with 1-based numbers.
class Lines {
 public:
  Lines(std::string_view text, const std::string& file) : text_(text), file_(file) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t e = text_.find('\n', pos_);
    if (e == std::string_view::npos) e = text_.size();
    line = text_.substr(pos_, e - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = e + 1;
    ++number_;
    return true;
  }
  // The next line, which must start with "<key> "; returns the rest.
  std::string_view expect(const std::string& key) {
    std::string_view line;
    if (!next(line)) throw error(number_ + 1, key, "missing (the file ends early: truncated?)");
    if (line.substr(0, key.size() + 1) != key + " ")
      throw error(number_, key, "expected a line '" + key + " ...', found '" + std::string(line.substr(0, 60)) + "'");
    return line.substr(key.size() + 1);
  }
  ParseError error(int line, const std::string& field, const std::string& message) const {
    return ParseError(file_, line, field, message);
  }
  int number() const { return number_; }
  /// Where the next line starts in the text.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

std::vector<std::string_view> split_spaces(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t p = 0;
  while (p < s.size()) {
    const std::size_t e = std::min(s.find(' ', p), s.size());
    out.push_back(s.substr(p, e - p));
    p = e + 1;
  }
  return out;
}

std::size_t parse_count(std::string_view s, const Lines& in, const std::string& field) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string_view::npos)
    throw in.error(in.number(), field, "'" + std::string(s) + "' is not a whole number");
  return static_cast<std::size_t>(std::strtoull(std::string(s).c_str(), nullptr, 10));
}

bool is_hex64(std::string_view s) {
  return s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

std::string job_hash(const JobHeader& h) {
  Sha256 sha;
  sha.update("inputs ");
  sha.update(h.inputs_sha256);
  sha.update("\noptions ");
  sha.update(h.options);
  sha.update("\nobjects " + std::to_string(h.names.size()) + "\n");
  for (const std::string& name : h.names) {
    sha.update(name);
    sha.update("\n");
  }
  return sha.hex();
}

}  // namespace

void finish_job_header(JobHeader& header) {
  if (has_line_break(header.options)) throw InvalidArgument("job options contain a line break");
  for (const std::string& name : header.names)
    if (name.empty() || has_line_break(name)) throw InvalidArgument("job object name '" + name + "' is empty or has a line break");
  header.job = job_hash(header);
}

std::string write_part(const Part& part) {
  const analysis::PairIndex index(static_cast<int>(part.header.names.size()));
  if (part.range.first > part.range.end || part.range.end > index.pairs())
    throw InvalidArgument("part range [" + std::to_string(part.range.first) + ", " + std::to_string(part.range.end) +
                          ") is not within the " + std::to_string(index.pairs()) + " pairs");
  if (part.values.size() != part.range.size())
    throw InvalidArgument("part has " + std::to_string(part.values.size()) + " values for " +
                          std::to_string(part.range.size()) + " pairs");
  const JobHeader& h = part.header;
  std::string out;
  out.reserve(256 + 32 * h.names.size() + 40 * part.values.size());
  out += std::string(kMagic) + "\n";
  out += "job " + h.job + "\n";
  out += "inputs " + h.inputs_sha256 + "\n";
  out += "options " + h.options + "\n";
  out += "objects " + std::to_string(h.names.size()) + "\n";
  for (const std::string& name : h.names) out += "name " + name + "\n";
  out += "range " + std::to_string(part.range.first) + " " + std::to_string(part.range.end) + "\n";
  out += "shard " + std::to_string(part.shard.index) + " " + std::to_string(part.shard.count) + "\n";
  if (!part.range.empty()) {
    auto [i, j] = index.pair_at(part.range.first);
    for (double v : part.values) {
      out += "pair " + std::to_string(i) + " " + std::to_string(j) + " " + format_value(v) + "\n";
      if (++j == index.objects()) {
        ++i;
        j = i + 1;
      }
    }
  }
  out += "end " + std::to_string(part.values.size()) + " " + sha256_hex(out) + "\n";
  return out;
}

Part parse_part(std::string_view text, const std::string& file) {
  Lines in(text, file);
  std::string_view line;
  if (!in.next(line) || line != kMagic) {
    if (line == kMagicFormat1)
      throw in.error(1, "header", "written by an older lieshape (part format 1, without a checksum of its pairs): "
                                  "compute this part again (for a checkpoint folder, start with an empty folder)");
    throw in.error(1, "header", "not a lieshape part file (expected the first line '" + std::string(kMagic) + "')");
  }
  Part part;
  JobHeader& h = part.header;
  const std::string job(in.expect("job"));
  if (!is_hex64(job)) throw in.error(in.number(), "job", "expected 64 hex digits");
  h.inputs_sha256 = std::string(in.expect("inputs"));
  if (!is_hex64(h.inputs_sha256)) throw in.error(in.number(), "inputs", "expected 64 hex digits");
  h.options = std::string(in.expect("options"));
  const std::size_t n = parse_count(in.expect("objects"), in, "objects");
  if (n > 10000000) throw in.error(in.number(), "objects", "more than 10^7 objects");
  h.names.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string_view name = in.expect("name");
    if (name.empty()) throw in.error(in.number(), "name", "empty name");
    h.names.emplace_back(name);
  }
  h.job = job_hash(h);
  if (h.job != job)
    throw in.error(2, "job", "does not match the inputs, options and names below it (the file was edited or damaged)");

  const analysis::PairIndex index(static_cast<int>(n));
  const auto range = split_spaces(in.expect("range"));
  if (range.size() != 2) throw in.error(in.number(), "range", "expected two numbers 'first end'");
  part.range = {parse_count(range[0], in, "range"), parse_count(range[1], in, "range")};
  if (part.range.first > part.range.end || part.range.end > index.pairs())
    throw in.error(in.number(), "range",
                   "[" + std::to_string(part.range.first) + ", " + std::to_string(part.range.end) +
                       ") is not within the " + std::to_string(index.pairs()) + " pairs of " + std::to_string(n) +
                       " objects");
  const auto shard = split_spaces(in.expect("shard"));
  if (shard.size() != 2) throw in.error(in.number(), "shard", "expected two numbers 'I N'");
  part.shard = {static_cast<int>(parse_count(shard[0], in, "shard")), static_cast<int>(parse_count(shard[1], in, "shard"))};
  if (!(part.shard.index == 0 && part.shard.count == 0) &&
      !(part.shard.index >= 1 && part.shard.index <= part.shard.count))
    throw in.error(in.number(), "shard", "expected '0 0' or I N with 1 <= I <= N");

  part.values.reserve(part.range.size());
  int i = 0, j = 1;
  if (!part.range.empty()) std::tie(i, j) = index.pair_at(part.range.first);
  for (std::size_t p = part.range.first; p < part.range.end; ++p) {
    const auto fields = split_spaces(in.expect("pair"));
    if (fields.size() != 3) throw in.error(in.number(), "pair", "expected 'i j distance'");
    if (parse_count(fields[0], in, "pair") != static_cast<std::size_t>(i) ||
        parse_count(fields[1], in, "pair") != static_cast<std::size_t>(j))
      throw in.error(in.number(), "pair",
                     "expected pair " + std::to_string(i) + " " + std::to_string(j) + " (pair number " +
                         std::to_string(p) + "), found " + std::string(fields[0]) + " " + std::string(fields[1]));
    const std::string v(fields[2]);
    double d = 0.0;
    if (io::parse_decimal(v, d) != io::DecimalStatus::Ok || d < 0.0)
      throw in.error(in.number(), "distance", "'" + v + "' is not a finite number >= 0");
    part.values.push_back(d);
    if (++j == static_cast<int>(n)) {
      ++i;
      j = i + 1;
    }
  }
  const std::size_t body = in.offset();
  const auto end = split_spaces(in.expect("end"));
  if (end.size() != 2) throw in.error(in.number(), "end", "expected 'end <pairs> <sha256 of the lines above>'");
  const std::size_t count = parse_count(end[0], in, "end");
  if (count != part.range.size())
    throw in.error(in.number(), "end", "says " + std::to_string(count) + " pairs, the range has " +
                                           std::to_string(part.range.size()));
  if (!is_hex64(end[1])) throw in.error(in.number(), "end", "expected 64 hex digits after the count");
  if (end[1] != sha256_hex(text.substr(0, body)))
    throw in.error(in.number(), "end", "the checksum does not match the lines above it (the file was edited or damaged)");
  while (in.next(line))
    if (!line.empty()) throw in.error(in.number(), "end", "text after the 'end' line");
  return part;
}

void check_same_job(const JobHeader& expected, const JobHeader& header, const std::string& file,
                    const std::string& expected_from) {
  if (expected.job == header.job) return;
  std::string why;
  if (expected.inputs_sha256 != header.inputs_sha256) {
    why = "its inputs (manifest, clip files or joint map) differ (inputs " + header.inputs_sha256.substr(0, 12) + "... vs " +
          expected.inputs_sha256.substr(0, 12) + "...)";
  } else if (expected.options != header.options) {
    // Name the options only one side has ("key=value" items separated by spaces).
    const auto a = split_spaces(expected.options), b = split_spaces(header.options);
    const auto only = [](const std::vector<std::string_view>& x, const std::vector<std::string_view>& y) {
      std::string out;
      for (std::string_view item : x)
        if (std::find(y.begin(), y.end(), item) == y.end()) out += (out.empty() ? "" : " ") + std::string(item);
      return out.empty() ? std::string("nothing else") : out;
    };
    why = "its options differ: it has " + only(b, a) + " where " + expected_from + " has " + only(a, b);
  } else {
    why = "its clips differ (" + std::to_string(header.names.size()) + " vs " + std::to_string(expected.names.size()) +
          " names, or another order)";
  }
  throw InvalidArgument(file + ": belongs to another job than " + expected_from + ": " + why);
}

}  // namespace lieshape::batch
