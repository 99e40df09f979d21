// o4a isomap | o4a persistence: the analysis building blocks on any point cloud.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "analysis_figures.h"
#include "app_context.h"
#include "commands.h"
#include "o4a/analysis/alpha_persistence.h"
#include "o4a/analysis/isomap.h"
#include "o4a/core/errors.h"
#include "o4a/core/point_table.h"
#include "o4a/viz/image_io.h"
#include "option_checks.h"
#include "report_files.h"

namespace o4a::app {

namespace {
struct PointsArgs {
  std::string points, out, png;
  analysis::IsomapOptions isomap;
  double min_persistence = 0.0;
};
// The analyses name themselves in their errors ("isomap: ..."); the user needs the file too.
template <typename Analysis>
auto NamingTheFile(const std::string& path, Analysis analysis) {
  try {
    return analysis();
  } catch (const InputError& e) {
    throw InputError(path, "", e.what());
  }
}

constexpr const char* kPointsHelp = "Points: CSV (one point a row, no header), .npy, or file.h5:/dataset";
}  // namespace

void AddPointsCommands(CLI::App& app) {
  auto args = std::make_shared<PointsArgs>();
  auto* iso = app.add_subcommand(
      "isomap", "Isomap of a point cloud: kNN geodesics + classical MDS (landmarks for large N)");
  iso->add_option("--points", args->points, kPointsHelp)->required();
  iso->add_option("--k", args->isomap.k, "Neighbours of the kNN graph")
      ->check(PositiveCount())
      ->capture_default_str();
  iso->add_option("--dims", args->isomap.dims, "Output dimensions")
      ->check(PositiveCount())
      ->capture_default_str();
  iso->add_option("--landmarks", args->isomap.landmarks,
                  "Landmark count (-1: all points up to 4,000, else 1,000; 0: always all)")
      ->check(CLI::Range(-1, 1 << 30))
      ->capture_default_str();
  iso->add_option("--seed", args->isomap.seed, "Landmark choice")->capture_default_str();
  iso->add_option("--threads", args->isomap.threads, "Threads (0: all cores)")->check(NonNegativeCount());
  iso->add_option("--out", args->out, "Output CSV (rows of the largest component, in input order)")
      ->required();
  iso->callback([args] {
    const PointTable points = ReadPointTable(args->points);
    ProgressBar bar("isomap", std::cerr, IsTerminal(std::cerr));
    const auto result = NamingTheFile(
        args->points, [&] { return analysis::IsomapFromPoints(points, args->isomap, bar.AsCallback()); });
    bar.Finish();
    EnsureParentDir(args->out);
    WritePointTableCsv(result.embedding, args->out);
    if (result.dropped > 0) {  // say which rows were kept
      PointTable rows;
      rows.rows = static_cast<std::int64_t>(result.nodes.size());
      rows.cols = 1;
      rows.values.assign(result.nodes.begin(), result.nodes.end());
      WritePointTableCsv(rows, args->out + ".rows.csv");
      std::cout << "the input was disconnected: rows kept are listed in " << args->out << ".rows.csv\n";
    }
    std::cout << result.BriefReport() << "\nwrote " << args->out << "\n";
  });

  auto* pers =
      app.add_subcommand("persistence", "Persistent H0/H1 of the 2-D alpha filtration of a point cloud");
  pers->add_option("--points", args->points, std::string(kPointsHelp) + "; 2 columns")->required();
  pers->add_option("--min-persistence", args->min_persistence, "Drop bars shorter than this (alpha radius)")
      ->check(NonNegativeAmount());
  pers->add_option("--out", args->out,
                   "Output CSV: dim,birth,death in alpha radius units (inf for the essential bar)")
      ->required();
  pers->add_option("--png", args->png, "Also draw the persistence diagram");
  pers->callback([args] {
    const PointTable points = ReadPointTable(args->points);
    analysis::PersistenceOptions options;
    options.min_persistence = args->min_persistence;
    const auto diagram =
        NamingTheFile(args->points, [&] { return analysis::AlphaPersistence2D(points, options); });
    std::string csv = "dim,birth,death\n";
    for (const auto& b : diagram.bars)
      csv += std::to_string(b.dim) + "," + Fmt(b.birth, 10) + "," +
             (std::isinf(b.death) ? std::string("inf") : Fmt(b.death, 10)) + "\n";
    WriteTextAtomically(args->out, csv);
    if (!args->png.empty()) {
      EnsureParentDir(args->png);
      viz::WritePng(PersistenceFigure(diagram, "Alpha persistence of " + args->points, -1.0), args->png);
    }
    std::cout << diagram.BriefReport() << "\nwrote " << args->out << "\n";
  });
}

}  // namespace o4a::app
