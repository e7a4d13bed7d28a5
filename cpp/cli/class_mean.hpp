#pragma once
/// \file class_mean.hpp
/// What `lieshape mean` and `lieshape modes` share: the clips of a manifest (optionally one
/// label), their curves under a motion-study preset, and the elastic mean with progress on stderr.
#include <CLI/CLI.hpp>
#include <set>
#include <string>
#include <vector>

#include "shape/elastic_mean.hpp"
#include "study/motion_study.hpp"

namespace lieshape::cli {

struct ClassMeanFlags {
  std::string manifest, label, preset = "default", joint_map, joints;
  int threads = 0, max_iterations = 20;
  double tolerance = 1e-3;
  double samples_per_second = 0.0;  ///< 0: the preset's
  bool median = false, quiet = false;

  /// Adds --manifest, --label, --preset, --joint-map, --joints, --samples-per-second (as `distances`
  /// has them), --threads, --max-iterations, --tolerance, --quiet
  /// (and --median when `with_median`).
  void add_to(CLI::App& cmd, bool with_median);
};

struct ClassCurves {
  study::StudyOptions options;
  std::vector<study::MotionSource> sources;  ///< the selected rows, in manifest order
  std::vector<curve::DiscreteCurve> curves;  ///< their curves, as the preset uses them
  std::vector<double> seconds;               ///< their durations (the resolution policy's)
};

/// Reads the manifest, keeps the rows with --label (all rows without it) and builds the curves.
/// Throws InvalidArgument naming the labels present when none has --label.
ClassCurves load_class(const ClassMeanFlags& flags);

/// The elastic mean (or median with --median) of the curves, printing progress on stderr.
shape::ElasticMean class_mean(const ClassCurves& set, const ClassMeanFlags& flags);

/// "<amc stem>" of a source ("subjects/16/16_05.amc" -> "16_05"), made unique within the set and
/// different from every `reserved` name: a repeated or reserved stem gets "_<row>" appended (again
/// while that name is taken), so "a.bvh", "a.amc" and "a_1.bvh" are a_0, a_1_1 and a_1, never two
/// alike. Every stem that is unique and not reserved is kept as it is.
std::vector<std::string> member_stems(const std::vector<study::MotionSource>& sources,
                                      const std::set<std::string>& reserved = {});

/// The iteration history as TSV: iteration, frechet, step, warp_deviation, accepted.
std::string history_tsv(const shape::ElasticMean& mean);

/// A number in the shortest form that round-trips (%.17g).
std::string exact_number(double x);

}  // namespace lieshape::cli
