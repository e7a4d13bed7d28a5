#pragma once
/// \file manifest.hpp
/// Motion manifests: tab-separated text with the header `label amc asf start end`, one motion
/// per line (e.g. ../shared/data/cmu/thesis_motions.tsv). Paths are relative to the manifest's
/// folder (resolving them and reading files is the caller's job); start/end are a zero-based,
/// end-exclusive frame range (motion_curve.hpp). Whole files: `-` in both start and end, or the
/// header `label amc asf` without those columns; their range is {0, 0} (study::MotionSource's
/// "the whole file"), resolved when the clip is read. Lines that are blank or start with '#' are
/// skipped; CRLF accepted; fields are separated by TABS only (labels may contain spaces) and
/// trimmed of surrounding spaces. A BVH clip is a row whose `amc` column names a `.bvh` file and
/// whose `asf` column is `-` (the BVH holds its own skeleton); frames as for AMC.
#include <string>
#include <string_view>
#include <vector>

#include "mocap/motion_curve.hpp"

namespace lieshape::mocap {

struct ManifestEntry {
  std::string label;
  std::string amc;     ///< path as written
  std::string asf;     ///< path as written; "-" for a BVH row
  FrameRange range;
  int line = 0;        ///< 1-based source line, for later messages (e.g. range beyond the clip)
  /// The motion's name in distance-matrix CSVs: the AMC file name without folders
  /// ("subjects/16/16_05.amc" -> "16_05.amc"); when different files share that name, their paths
  /// as written ("x/take.bvh", "y/take.bvh"); when rows take several windows of one file, that name
  /// with the window ("14_all.amc:200-330"; a whole file: "14_all.amc:all").
  std::string name() const;
  /// Set by parse_manifest where the name is not the file's name alone (see name()).
  std::string window_name;
};

/// The parts of a row's path that name it (ManifestEntry::name): its file name without folders
/// ("x/take.bvh" -> "take.bvh"), and its path as written, made lexically normal ("./x//take.bvh"
/// -> "x/take.bvh"), which names it when another file shares the file name.
std::string manifest_file_name(const std::string& path);
std::string manifest_path_name(const std::string& path);

/// Parses manifest `text` (`file` names it in messages). Throws ParseError(file, line, field)
/// for: a missing or wrong header, a row without exactly the header's 5 (or 3) fields, an empty
/// field, one of start/end `-` and not the other, a start/end that is not an integer or `-`,
/// start < 0, start >= end, the same window of one file twice, a name with a comma or a quote (the
/// distance CSV cannot hold it), a BVH row whose asf is not `-`,
/// an AMC row whose asf is `-`, no rows, or more than `max_rows` rows.
std::vector<ManifestEntry> parse_manifest(std::string_view text, const std::string& file,
                                          size_t max_rows = 100000);

}  // namespace lieshape::mocap
