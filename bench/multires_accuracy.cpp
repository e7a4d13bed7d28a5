// Accuracy and speed of the multi-resolution DP against the exact DP on whole CMU clips
// (issue 10, item 2): every pair of a manifest's clips at full length (the manifest's ranges are
// ignored: whole AMC files), default preset. Prints per-pair lines (with --verbose) and the
// median / 90th percentile / max relative difference of the aligned distance, plus the time of
// both methods. Not run in CI (the exact DP over 595 whole-clip pairs takes many CPU-minutes).
//
//   build/bench/multires_accuracy MANIFEST.tsv [--threads T] [--radius R] [--max-pairs P]
//                                 [--coarsest C] [--slack S] [--exact-below E] [--full-below F] [--margin M]
//                                 [--skip-exact] [--verbose] [--exclude MANIFEST2.tsv]
//                                 [--reference LOG] [--energy squared|sum-of-norms]
//                                 [--samples-per-second R]
//                                 [--pairs-from LOG MIN_REL]
// --energy and --samples-per-second override the default preset's DP energy and resolution; --pairs-from keeps only the pairs whose
// relative difference in LOG (a --verbose run) is at least MIN_REL.
// --reference takes the exact distances from an earlier --verbose run's output (lines
// "a.amc b.amc n1 n2 multires X exact Y ..."), so that trying other band parameters does not
// recompute the exact DP (it is deterministic); pairs not in LOG are computed.
// --exclude drops clips listed in another manifest (e.g. "other subjects" = every AMC file of
// ../shared/data/cmu/MANIFEST.tsv that the thesis manifest does not use: pass MANIFEST.tsv as the
// first argument -- its rows are files -- and thesis_motions.tsv to --exclude).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "align/dp_alignment.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/motion_curve.hpp"
#include "srvt/unit_length.hpp"
#include "study/motion_study.hpp"

using namespace lieshape;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// AMC paths of a manifest: thesis_motions.tsv (label amc asf ...) or MANIFEST.tsv (file ...).
std::vector<std::string> amc_files(const std::string& manifest) {
  std::vector<std::string> out;
  std::istringstream in(slurp(manifest));
  std::string line, header;
  std::getline(in, header);
  const bool files = header.rfind("file", 0) == 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string a, b;
    std::getline(ls, a, '\t');
    std::getline(ls, b, '\t');
    const std::string amc = files ? a : b;
    if (amc.size() > 4 && amc.substr(amc.size() - 4) == ".amc" &&
        std::find(out.begin(), out.end(), amc) == out.end())
      out.push_back(amc);
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the calling thread (the machine is shared: wall time per pair is not meaningful).
double thread_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = static_cast<size_t>(std::ceil(pos));
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MANIFEST.tsv [--threads T] [--radius R] [--max-pairs P] [--skip-exact] [--verbose] [--exclude M2] [--samples-per-second R] ...\n", argv[0]);
    return 2;
  }
  const std::string manifest = argv[1];
  int threads = 2, max_pairs = 0;
  bool skip_exact = false, verbose = false;
  std::string exclude, reference_log, energy, pairs_log;
  double pairs_min_rel = 0, rate = 0;
  align::MultiresOptions mr;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads" && k + 1 < argc) threads = std::stoi(argv[++k]);
    else if (a == "--radius" && k + 1 < argc) mr.radius = std::stoi(argv[++k]);
    else if (a == "--margin" && k + 1 < argc) mr.margin = std::stoi(argv[++k]);
    else if (a == "--coarsest" && k + 1 < argc) mr.coarsest = std::stoi(argv[++k]);
    else if (a == "--slack" && k + 1 < argc) mr.slack = std::stod(argv[++k]);
    else if (a == "--exact-below" && k + 1 < argc) mr.exact_below = std::stoi(argv[++k]);
    else if (a == "--full-below" && k + 1 < argc) mr.full_below = std::stoi(argv[++k]);
    else if (a == "--max-doublings" && k + 1 < argc) mr.max_doublings = std::stoi(argv[++k]);
    else if (a == "--rough-below" && k + 1 < argc) mr.rough_below = std::stod(argv[++k]);
    else if (a == "--reference" && k + 1 < argc) reference_log = argv[++k];
    else if (a == "--energy" && k + 1 < argc) energy = argv[++k];
    else if (a == "--samples-per-second" && k + 1 < argc) rate = std::stod(argv[++k]);
    else if (a == "--pairs-from" && k + 2 < argc) pairs_log = argv[++k], pairs_min_rel = std::stod(argv[++k]);
    else if (a == "--max-pairs" && k + 1 < argc) max_pairs = std::stoi(argv[++k]);
    else if (a == "--exclude" && k + 1 < argc) exclude = argv[++k];
    else if (a == "--skip-exact") skip_exact = true;
    else if (a == "--verbose") verbose = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  const std::filesystem::path folder = std::filesystem::path(manifest).parent_path();
  std::vector<std::string> files = amc_files(manifest);
  if (!exclude.empty()) {
    const std::vector<std::string> drop = amc_files(exclude);
    files.erase(std::remove_if(files.begin(), files.end(),
                               [&](const std::string& f) { return std::find(drop.begin(), drop.end(), f) != drop.end(); }),
                files.end());
  }
  files.erase(std::remove_if(files.begin(), files.end(),
                             [&](const std::string& f) {
                               const bool missing = !std::filesystem::exists(folder / f);
                               if (missing) std::fprintf(stderr, "skipping %s (not present)\n", f.c_str());
                               return missing;
                             }),
              files.end());

  study::StudyOptions o = study::preset("default", study::Method::Dp);
  if (rate > 0) o.dp.resolution.samples_per_second = rate;
  if (energy == "squared") o.dp.dp.energy = align::DpEnergy::SquaredL2;
  else if (energy == "sum-of-norms") o.dp.dp.energy = align::DpEnergy::SumOfNorms;
  else if (!energy.empty()) {
    std::fprintf(stderr, "--energy must be squared or sum-of-norms\n");
    return 2;
  }
  std::map<std::string, mocap::Skeleton> skeletons;
  std::vector<align::PreparedCurve> prepared;
  std::vector<std::string> names;
  int frames = 0;
  for (const std::string& f : files) {
    const std::filesystem::path amc = folder / f;
    const std::string subject = amc.parent_path().filename().string();
    const std::string asf = (amc.parent_path() / (subject + ".asf")).string();
    auto it = skeletons.find(asf);
    if (it == skeletons.end()) it = skeletons.emplace(asf, mocap::parse_asf(slurp(asf), asf)).first;
    const mocap::Motion motion = mocap::parse_amc(slurp(amc.string()), amc.string(), it->second);
    curve::DiscreteCurve c = mocap::joint_rotation_curve(it->second, motion, mocap::all_frames(motion), {o.joints});
    if (o.unit_length) c = srvt::unit_length_curve(c, o.dp.srvt);
    frames += c.size();
    prepared.push_back(align::prepare_curve(c, o.dp.srvt, (c.size() - 1) / 120.0));
    names.push_back(amc.filename().string());
  }
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(prepared.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(prepared.size()); ++j) pairs.push_back({i, j});
  if (!pairs_log.empty()) {
    std::set<std::pair<std::string, std::string>> keep;
    std::istringstream in(slurp(pairs_log));
    for (std::string line; std::getline(in, line);) {
      std::istringstream ls(line);
      std::string a, b, w;
      double rel_in = -1;
      ls >> a >> b;
      while (ls >> w)
        if (w == "rel" && ls >> rel_in) break;
      if (rel_in >= pairs_min_rel) keep.insert({a, b});
    }
    std::vector<std::pair<int, int>> some;
    for (const auto& p : pairs)
      if (keep.count({names[static_cast<size_t>(p.first)], names[static_cast<size_t>(p.second)]})) some.push_back(p);
    pairs = some;
  }
  if (max_pairs > 0 && static_cast<int>(pairs.size()) > max_pairs) {
    // An even spread over the list (deterministic).
    std::vector<std::pair<int, int>> some;
    for (int k = 0; k < max_pairs; ++k) some.push_back(pairs[static_cast<size_t>(k) * pairs.size() / max_pairs]);
    pairs = some;
  }
  // Exact results by pair: the distance d_S* and the DP objective E at the optimum.
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> reference;
  if (!reference_log.empty()) {
    std::istringstream in(slurp(reference_log));
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string a, b, m, e;
      int n1, n2;
      double dm, de;
      if (!(ls >> a >> b >> n1 >> n2 >> m >> dm >> e >> de) || m != "multires" || e != "exact") continue;
      double ee = NAN;
      for (std::string w; ls >> w;)
        if (w == "E" && ls >> w >> ee) break;  // "E <multires> <exact>"
      reference[{a, b}] = {de, ee};
    }
  }
  std::printf("%zu clips, %d frames, %zu pairs, radius %d, coarsest %d, exact below %d, margin %d, %d threads\n",
              prepared.size(), frames, pairs.size(), mr.radius, mr.coarsest, mr.exact_below, mr.margin, threads);

  std::vector<double> rel_energy(pairs.size(), NAN);
  std::vector<double> rel(pairs.size(), NAN), t_multi(pairs.size()), t_exact(pairs.size(), NAN);
  std::vector<int> widenings(pairs.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto work = [&] {
    for (size_t k; (k = next++) < pairs.size();) {
      const auto [i, j] = pairs[k];
      align::AlignmentOptions multi = o.dp, exact = o.dp;
      multi.multires = mr;
      exact.exact = true;
      exact.dp.max_table_bytes = 4e9;
      double t0 = thread_seconds();
      const align::Alignment am = align::align_prepared(prepared[static_cast<size_t>(i)], prepared[static_cast<size_t>(j)], multi);
      const double dm = am.distance;
      t_multi[k] = thread_seconds() - t0;
      widenings[k] = align::last_multires_stats().widenings;
      if (verbose && skip_exact) {
        std::lock_guard<std::mutex> lock(print);
        const auto& st = align::last_multires_stats();
        std::printf("%s %s %d %d levels %d widen %d doublings %d band nodes/row %.1f peak %.0f MiB t %.3f s\n", names[static_cast<size_t>(i)].c_str(),
                    names[static_cast<size_t>(j)].c_str(), prepared[static_cast<size_t>(i)].translated.size(),
                    prepared[static_cast<size_t>(j)].translated.size(), st.levels, st.widenings, st.doublings,
                    st.finest_nodes / std::max(prepared[static_cast<size_t>(i)].translated.size(), prepared[static_cast<size_t>(j)].translated.size()),
                    st.peak_table_bytes / 1048576.0, t_multi[k]);
      }
      if (!skip_exact) {
        t0 = thread_seconds();
        const auto known = reference.find({names[static_cast<size_t>(i)], names[static_cast<size_t>(j)]});
        double de, ee;
        if (known != reference.end()) {
          std::tie(de, ee) = known->second;
        } else {
          const align::Alignment ae = align::align_prepared(prepared[static_cast<size_t>(i)], prepared[static_cast<size_t>(j)], exact);
          de = ae.distance;
          ee = ae.energy;
        }
        // The DP's own objective: E_multires >= E_exact; sqrt(E) is the L2 distance it minimises.
        rel_energy[k] = (std::sqrt(am.energy) - std::sqrt(ee)) / std::sqrt(ee);
        t_exact[k] = known != reference.end() ? NAN : thread_seconds() - t0;
        rel[k] = std::abs(dm - de) / de;
        if (verbose) {
          std::lock_guard<std::mutex> lock(print);
          std::printf("%s %s %d %d multires %.9f exact %.9f rel %.2e widen %d t %.3f / %.3f s E %.15g %.15g\n", names[static_cast<size_t>(i)].c_str(),
                      names[static_cast<size_t>(j)].c_str(), prepared[static_cast<size_t>(i)].translated.size(),
                      prepared[static_cast<size_t>(j)].translated.size(), dm, de, rel[k], widenings[k], t_multi[k], t_exact[k], am.energy, ee);
          std::fflush(stdout);
        }
      }
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  const double wall = seconds_since(t0);
  double sum_multi = 0, sum_exact = 0;
  int widened = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    sum_multi += t_multi[k];
    if (!std::isnan(t_exact[k])) sum_exact += t_exact[k];
    widened += widenings[k] > 0;
  }
  std::printf("multires CPU time %.2f s, exact CPU time %.2f s (ratio %.1f), wall %.1f s; %d pairs widened\n", sum_multi,
              sum_exact, sum_exact / sum_multi, wall, widened);
  if (!skip_exact) {
    std::vector<double> r;
    for (double x : rel) if (!std::isnan(x)) r.push_back(x);
    const auto above = std::count_if(r.begin(), r.end(), [](double x) { return x > 1e-2; });
    std::printf("relative difference multires vs exact: median %.2e, p90 %.2e, max %.2e (%zu pairs; %td above 1e-2)\n",
                quantile(r, 0.5), quantile(r, 0.9), quantile(r, 1.0), r.size(), above);
    std::vector<double> re;
    int below = 0;
    for (double x : rel_energy)
      if (!std::isnan(x)) re.push_back(x), below += x < -1e-12;
    const auto above_e = std::count_if(re.begin(), re.end(), [](double x) { return x > 1e-2; });
    std::printf("DP objective sqrt(E), multires excess over exact: median %.2e, p90 %.2e, max %.2e (%zu pairs; %td above 1e-2; "
                "%d below exact)\n",
                quantile(re, 0.5), quantile(re, 0.9), quantile(re, 1.0), re.size(), above_e, below);
  }
  return 0;
}
