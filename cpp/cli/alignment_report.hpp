#pragma once
/// \file alignment_report.hpp
/// Text and JSON renderings of an alignment for the CLI.
#include <string>

#include "align/dp_alignment.hpp"

namespace lieshape::cli {

/// format "text": "distance X" lines then "phi" and one "s phi(s)" pair per line;
/// format "json": {"distance", "unaligned_distance", "energy", "grid", "phi", "path"}.
std::string render_alignment(const align::Alignment& a, const std::string& format);

}  // namespace lieshape::cli
