#pragma once
/// \file manifest_matrix_rows.hpp
/// Which motion of a named distance matrix (analysis/distance_csv.hpp, `lieshape distances`) a
/// manifest row is, when the matrix came from another manifest (a superset: `lieshape analyze
/// D.csv --manifest SUBSET.tsv`). ManifestEntry::name() depends on the other rows of its manifest
/// (a file alone under its file name is named by it, files that share one by their paths), so the
/// subset's own names cannot be looked up as they are: `x/take.bvh` alone in the subset is named
/// `take.bvh`, which in a D.csv that also holds `x/take.bvh` is the other file, `take.bvh`.
///
/// A matrix name is read as the file part and, after its last ':', a window (`all` or
/// `START-END`, manifest.hpp) if there is one. The file part denotes:
///  - a path, when it has a folder (`x/take.bvh`), or when the matrix path-qualifies that file name
///    in another name (then `take.bvh` is the file without folder, as ManifestEntry::name() made it);
///  - otherwise any file of that name (the matrix's manifest had one file of that name).
/// A manifest row (path as written, made lexically normal; its window) matches a matrix name whose
/// file part is its path, or is a file name that does not denote a path and equals the row's file
/// name; the window must be the row's, or absent. Names equal to the row's path take precedence.
#include <string>
#include <vector>

#include "mocap/manifest.hpp"

namespace lieshape::mocap {

/// For each row, the index of its motion in `matrix_names`. Throws ParseError(manifest_file,
/// row line, "amc") when a row matches no name (naming the names of its file name, if any), when
/// it matches several (naming them), or when two rows match one name.
std::vector<size_t> match_matrix_rows(const std::vector<ManifestEntry>& rows,
                                      const std::vector<std::string>& matrix_names,
                                      const std::string& manifest_file, const std::string& matrix_file);

}  // namespace lieshape::mocap
