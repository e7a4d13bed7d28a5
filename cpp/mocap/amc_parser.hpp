#pragma once
/// \file amc_parser.hpp
/// Parser for Acclaim AMC motion files, validated against the skeleton (ASF) they belong to.
///
/// Accepted structure ('#' starts a comment; CRLF, tabs, blank lines allowed):
///   header lines `:FULLY-SPECIFIED`, `:DEGREES` or `:RADIANS` (case-insensitive), then frames:
///   a line holding only the frame number, followed by one line `bone v1 v2 ...` per bone that
///   has dofs, in any order, values in the bone's dof order (ASF `dof`, root `order`).
/// Angle unit: :DEGREES -> degrees, :RADIANS -> radians, neither -> the ASF's `:units angle`.
/// Frame numbers must increase by exactly one from the first (any non-negative number).
/// Errors (lieshape::ParseError with file, line, field): an unknown bone, a bone given twice in
/// a frame, a frame missing a bone of the skeleton, a wrong number of values, a non-numeric or
/// non-finite value, a missing/repeated/out-of-order frame number, bone data before the first
/// frame number, a file without frames, and inputs beyond `AmcLimits`.
#include <string>
#include <string_view>

#include "core/frame_rate.hpp"

#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

struct AmcLimits {
  int max_frames = kMaxRecordingFrames;  // core/frame_rate.hpp
  size_t max_text_bytes = size_t(1) << 30;  // 1 GiB
};

/// Parses AMC `text` (`file` names it in messages) for `skeleton`. See motion.hpp for the layout
/// and units of the result.
Motion parse_amc(std::string_view text, const std::string& file, const Skeleton& skeleton,
                 const AmcLimits& limits = {});

}  // namespace lieshape::mocap
