#pragma once
/// \file frame_rate.hpp
/// The frame intervals a recording may have. Outside them a frame time or a duration is taken to
/// be a mistake (a BVH `Frame Time: 100`, a duration given in milliseconds) and refused, instead of
/// silently changing how many samples a clip is compared at (align/resolution_policy.hpp).
/// The same bounds limit the resolution policy's samples per second. kMaxRecordingFrames is how
/// many frames a motion file may have: the parsers stop there (before reading more), and the
/// resolution policy takes that many samples of a recording of known duration.
namespace lieshape {

/// 100 kHz: above any motion-capture system's frame rate.
inline constexpr double kMinFrameSeconds = 1e-5;
/// One frame a minute: below any recording of motion.
inline constexpr double kMaxFrameSeconds = 60.0;
/// About 2.3 hours at 120 Hz.
inline constexpr int kMaxRecordingFrames = 1000000;

}  // namespace lieshape
