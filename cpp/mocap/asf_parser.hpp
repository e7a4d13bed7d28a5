#pragma once
/// \file asf_parser.hpp
/// Parser for Acclaim ASF skeleton files (the format of the CMU motion capture database).
///
/// Accepted structure (keywords case-insensitive; '#' starts a comment; CRLF, tabs and blank
/// lines allowed anywhere):
///   :version V        :name N
///   :units            then lines `mass M`, `length L`, `angle deg|rad` (default 1, 1, deg)
///   :documentation    free text up to the next ':' line (kept verbatim, first 64 KiB)
///   :root             lines `order <dofs>` (tx ty tz rx ry rz, any subset/order), `axis XYZ`,
///                     `position x y z`, `orientation ax ay az`
///   :bonedata         blocks `begin ... end`, each with `id`, `name`, `direction x y z`,
///                     `length l`, `axis ax ay az ORDER`, `dof <dofs>` (rx ry rz tx ty tz l),
///                     `limits (lo hi)` one pair per dof (may continue on following lines;
///                     `inf`/`-inf` allowed), and the ignored `bodymass`, `cofmass`
///   :hierarchy        `begin`, lines `parent child1 child2 ...`, `end`
///   :skin             ignored up to the next section
/// Required: :root and, when there are bones, :hierarchy; in a bone block `name`, `direction`
/// and `length` (`axis` defaults to 0 0 0 XYZ, `id` to the block's 1-based position).
/// Every malformed input throws lieshape::ParseError(file, line, field, message); the parser
/// never reads files (callers pass the text and a name for messages).
#include <string>
#include <string_view>

#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// Upper bounds protecting against absurd inputs.
struct AsfLimits {
  int max_bones = 1000;
  size_t max_text_bytes = size_t(64) << 20;  // 64 MiB
};

/// Parses ASF `text`; `file` names the source in error messages. See skeleton.hpp for the
/// units and frames of the result.
Skeleton parse_asf(std::string_view text, const std::string& file, const AsfLimits& limits = {});

}  // namespace lieshape::mocap
