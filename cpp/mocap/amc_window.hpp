#pragma once
/// \file amc_window.hpp
/// Parsing only the frames of an AMC file that a study uses (a manifest's frame range).
///
/// A light pre-scan finds the frame-number lines (a line whose only token is an integer, see
/// amc_parser.hpp); the header and the frames of [range.start, range.end) are then parsed by
/// parse_amc exactly as in a whole-file parse, with the lines before the window blanked so that
/// line numbers in messages are those of the file. The values are therefore identical to
/// parse_amc(text).frame(range.start + k); frames outside the window are not validated.
#include <string>
#include <string_view>

#include "mocap/amc_parser.hpp"
#include "mocap/motion_curve.hpp"

namespace lieshape::mocap {

/// Number of frame-number lines of an AMC text (= parse_amc(text).frames() for a valid file).
int count_amc_frames(std::string_view text);

/// The motion restricted to frames [range.start, range.end) of the file (frame 0 of the result is
/// the file's frame range.start; first_frame_number is that frame's number). Throws
/// InvalidArgument "frames: ..." when the range is not within the file's frames (after parsing the
/// whole file, so that a malformed file reports its ParseError first; the caller names the clip,
/// core/error_context.hpp), ParseError for malformed lines inside the window or the header.
Motion parse_amc_frames(std::string_view text, const std::string& file, const Skeleton& skeleton,
                        const FrameRange& range, const AmcLimits& limits = {});

}  // namespace lieshape::mocap
