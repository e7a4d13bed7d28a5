// `lieshape mean --manifest M.tsv [--label L] [--median] --out MEAN.csv [--aligned DIR]`: the
// elastic (Karcher) mean or median of a class of motions (shape/elastic_mean.hpp) under a
// motion-study preset. MEAN.csv is a curve CSV (io/curve_csv.hpp) that `lieshape align` reads.
// --aligned DIR writes every input's curve as the mean used it (DIR/<amc stem>.csv), so that
// `lieshape align --preset P MEAN.csv DIR/<stem>.csv` reproduces its distance, and the multiple
// alignment: DIR/warps.csv (s, then phi_i per input), DIR/warps.svg, DIR/distances.tsv,
// DIR/history.tsv. The report on stdout gives the iteration history and each input's distance.
#include <filesystem>
#include <memory>

#include "cli/class_mean.hpp"
#include "cli/command_registry.hpp"
#include "cli/file_io.hpp"
#include "cli/warp_plot.hpp"
#include "core/error.hpp"
#include "core/user_text.hpp"
#include "io/curve_csv.hpp"

namespace {

using namespace lieshape;

struct MeanArgs {
  cli::ClassMeanFlags flags;
  std::string out, aligned;
};

std::string describe(const cli::ClassMeanFlags& f, const shape::ElasticMean& m, std::size_t n) {
  const std::size_t updates = m.history.size() - 1;
  return std::string(f.median ? "elastic median" : "elastic mean") + " of " + std::to_string(n) + " curves (preset " +
         f.preset + (f.label.empty() ? "" : ", label " + f.label) + "): Frechet function " +
         cli::exact_number(m.frechet) + " (" + std::to_string(updates) + " candidate update" +
         (updates == 1 ? "" : "s") + ", " + (m.converged ? "converged" : "stopped at --max-iterations") +
         "; started at input " + std::to_string(m.initial) + ")";
}

const cli::RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<MeanArgs>();
  CLI::App* cmd = app.add_subcommand("mean", "elastic (Karcher) mean or median of the motions of a manifest");
  args->flags.add_to(*cmd, true);
  cmd->add_option("--out", args->out, "the mean curve (curve CSV, as `lieshape align` reads)")->required();
  cmd->add_option("--aligned", args->aligned,
                  "folder for each input's curve as used (<amc stem>.csv), warps.csv/.svg, distances.tsv, history.tsv");
  cmd->callback([args, cmd] {
    cli::check_output_path(args->out);
    if (cmd->get_option("--aligned")->count() > 0) cli::check_output_folder(args->aligned, "--aligned");
    const cli::ClassCurves set = cli::load_class(args->flags);
    // The folder's own files are reserved: a clip named warps.* gets a numbered stem.
    const std::vector<std::string> stems = cli::member_stems(set.sources, {"warps"});
    // Every output is checked before the work (not one of the inputs just read; --out not one of
    // the folder's files, which would replace the mean by a clip's curve or a table).
    std::vector<std::string> outputs{args->out};
    if (!args->aligned.empty()) {
      namespace fs = std::filesystem;
      const fs::path dir(args->aligned);
      std::vector<std::string> names{"warps.csv", "warps.svg", "distances.tsv", "history.tsv"};
      for (const auto& s : stems) names.push_back(s + ".csv");
      std::error_code ec;
      const fs::path out = fs::weakly_canonical(fs::absolute(args->out), ec);
      for (const auto& name : names) {
        const fs::path file = dir / name;
        if (!ec && fs::weakly_canonical(fs::absolute(file)) == out)
          throw InvalidArgument("--out " + escape(args->out, 200) + " is the file " + escape(file.string(), 200) +
                                " that --aligned writes; give another file name or folder");
        outputs.push_back(file.string());
      }
    }
    for (const auto& o : outputs) cli::refuse_input_as_output(o);
    const shape::ElasticMean m = cli::class_mean(set, args->flags);
    const std::string summary = describe(args->flags, m, set.curves.size());
    cli::write_file(args->out, "# lieshape " + summary + "\n" + io::write_curve_csv(m.curve));

    std::string distances = "amc\tlabel\tdistance\n";
    for (std::size_t i = 0; i < set.sources.size(); ++i)
      distances += stems[i] + "\t" + set.sources[i].label + "\t" + cli::exact_number(m.alignment.curves[i].distance) + "\n";
    if (!args->aligned.empty()) {
      const std::filesystem::path dir(args->aligned);
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw Error(args->aligned + ": cannot create the folder (" + ec.message() + ")");
      std::vector<VectorXd> warps;
      std::string table = "s";
      for (const auto& s : stems) table += "," + s;
      table += "\n";
      for (Eigen::Index k = 0; k < m.alignment.grid.size(); ++k) {
        table += cli::exact_number(m.alignment.grid[k]);
        for (const auto& a : m.alignment.curves) table += "," + cli::exact_number(a.phi[k]);
        table += "\n";
      }
      for (const auto& a : m.alignment.curves) warps.push_back(a.phi);
      // As the mean used them: at the set's common sample count (shape/elastic_mean.hpp).
      const int samples = m.curve.size();
      for (std::size_t i = 0; i < set.curves.size(); ++i)
        cli::write_file((dir / (stems[i] + ".csv")).string(),
                        io::write_curve_csv(curve::at_sample_count(set.curves[i], samples)));
      cli::write_file((dir / "warps.csv").string(), table);
      cli::write_file((dir / "warps.svg").string(),
                      cli::warp_plot_svg(m.alignment.grid, warps, stems, "warps aligning each input to the mean"));
      cli::write_file((dir / "distances.tsv").string(), distances);
      cli::write_file((dir / "history.tsv").string(), cli::history_tsv(m));
    }
    std::printf("%s\n\n%s\n%s", summary.c_str(), cli::history_tsv(m).c_str(), distances.c_str());
  });
});

}  // namespace
