#pragma once
/// \file binding_options.hpp
/// JS options objects -> the core's option structs. Names follow the CLI flags in camelCase;
/// a missing field takes the core's default, a field of the wrong type throws InvalidArgument
/// naming it (js/ rejects unknown names before calling).
///   SRVT:      {normalization: "product"|"per-factor", rotationWeight: number, zeroTolerance: number,
///               normalizationRotationWeight: number|null (null/undefined: = rotationWeight)}
///   Alignment: the SRVT fields plus {depth: int, energy: "squared"|"sum-of-norms", lambda: number,
///              thesisQuirks: boolean, exact: boolean (full DP instead of the multi-resolution
///              one), samplesPerSecond: number, maxSamples: int (align/resolution_policy.hpp)}
///   Log-signature: {level: int, input: "increments"|"thesis", rotationWeight: number}
///   Each may name a study preset, {preset: "default"|"thesis"} (study/motion_study.hpp): the
///   preset's DP (or log-signature) options are then the defaults the other fields override, as
///   `lieshape distances --preset NAME --depth 4` does.
#include "align/dp_alignment.hpp"
#include "binding_support.hpp"
#include "signature/curve_signature.hpp"
#include "srvt/srvt.hpp"
#include "study/motion_study.hpp"

namespace lieshape::wasm {

srvt::SrvtOptions srvt_options_from_js(const val& options);
/// The fields of `options` over `base`.
srvt::SrvtOptions srvt_options_from_js(const val& options, srvt::SrvtOptions base);
align::AlignmentOptions alignment_options_from_js(const val& options);
signature::CurveSignatureOptions signature_options_from_js(const val& options);

/// Joint list of options.joints: absent -> `fallback`; "thesis" -> the thesis's 21 joints;
/// an array of bone names.
std::vector<std::string> joints_option(const val& options, std::vector<std::string> fallback);

/// options.joints with preset `preset` (whose options are `o`): some of the preset's joints, in
/// its order (what `lieshape distances --joints available` keeps for skeletons that lack others);
/// absent: the preset's. A name that is not one of them is refused.
void preset_joints_from_js(study::StudyOptions& o, const val& options, const std::string& preset);

}  // namespace lieshape::wasm
