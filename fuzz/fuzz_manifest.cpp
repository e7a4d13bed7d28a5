// libFuzzer target: parse_manifest on arbitrary bytes; every row must come back with a non-empty
// label/amc/asf, 0 <= start < end or the whole file ({0, 0}), and no control byte or NUL in a path.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.hpp"
#include "mocap/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& e : lieshape::mocap::parse_manifest(text, "fuzz.tsv")) {
      if (e.label.empty() || e.amc.empty() || e.asf.empty()) std::abort();
      // A whole-file row ('-' '-' or a 3-column header) is {0, 0}.
      if (!e.range.whole_file() && !(0 <= e.range.start && e.range.start < e.range.end)) std::abort();
      for (const std::string* s : {&e.amc, &e.asf, &e.label})
        for (char c : *s)
          if (c == '\0' || c == '\n' || c == '\r' || c == '\t') std::abort();
    }
  } catch (const lieshape::ParseError&) {
  }
  return 0;
}
