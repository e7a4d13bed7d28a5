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
#include "align/dp_alignment.hpp"
#include "binding_support.hpp"
#include "srvt/srvt.hpp"

namespace lieshape::wasm {

srvt::SrvtOptions srvt_options_from_js(const val& options);
align::AlignmentOptions alignment_options_from_js(const val& options);

}  // namespace lieshape::wasm
