#include "experiments/report/paper.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "experiments/report/external_program.h"
#include "experiments/report/figures.h"
#include "experiments/report/report.h"
#include "experiments/runner/experiment.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
using replan::test_support::contents;
using replan::test_support::fresh_folder;
using replan::test_support::source;

namespace {

bool tools_present() {
  if (replan::experiments::find_program("pdflatex") && replan::experiments::find_program("gnuplot")) return true;
  WARN("pdflatex or gnuplot is not installed: the paper is not built");
  return false;
}

}  // namespace

// runs-small.csv has dynamic-map1, one of the thesis's settings, so the paper gets its
// table, box plot and rankings from the report; the other settings' places say they are
// not in this folder.
TEST_CASE("replan paper sets the paper around a report's tables and figures", "[paper]") {
  if (!tools_present()) return;
  const fs::path folder = fresh_folder("paper");
  fs::copy_file(source("tests/data/experiments/runs-small.csv"), folder / "runs.csv");
  replan::experiments::ReportOptions report;
  report.folder = folder;
  report.thesis_reference = source("data/reference");
  replan::experiments::write_report(report);
  replan::experiments::write_figures({folder, source("experiments/report/plots"), source("data/reference")});

  const fs::path pdf = replan::experiments::build_paper({folder, source("paper")});
  CHECK(pdf == folder / "paper.pdf");
  CHECK_THAT(contents(pdf), Catch::StartsWith("%PDF"));
  CHECK_THAT(contents(folder / "paper/facts.tex"), Catch::Contains("\\newcommand\\resultsruns{16}"));
  const std::string log = contents(folder / "paper/replan.log");
  CHECK_THAT(log, Catch::Contains("tables/dynamic-map1.tex") && Catch::Contains("figures/times-dynamic-map1.pdf") &&
                      Catch::Contains("rankings.tex"));
  // Every reference resolved on the second run, and no table is wider than the text.
  CHECK_THAT(log, !Catch::Contains("There were undefined references") && !Catch::Contains("Overfull \\hbox"));
  if (replan::experiments::find_program("pdftotext")) {
    replan::experiments::run_program({"pdftotext", "paper.pdf", "paper.txt"}, folder, folder / "pdftotext.log");
    const std::string text = contents(folder / "paper.txt");
    CHECK_THAT(text, Catch::Contains("Results in dynamic-map1"));
    CHECK_THAT(text, Catch::Contains("partially-known-map2.tex is not in this results folder"));
  }
  fs::remove_all(folder);
}

// tiny.toml's scenarios (tiny-speeds a sweep of the robot's speed over 100 and 200) are
// none of the thesis's: the paper describes them, with their settings, planner, tables,
// box plots and sweep figures, and sets none of the thesis's sections.
TEST_CASE("replan paper describes an experiment other than the thesis's", "[paper]") {
  if (!tools_present()) return;
  const fs::path folder = fresh_folder("paper-custom");
  replan::experiments::ExperimentOptions experiment;
  experiment.files = {source("tests/data/experiments/tiny.toml")};
  experiment.out = folder;
  experiment.jobs = 1;
  std::ostringstream experiment_log;
  replan::experiments::run_experiment(experiment, experiment_log, replan::experiments::ProgressLine::Style::log_lines);
  replan::experiments::ReportOptions report;
  report.folder = folder;
  report.thesis_reference = source("data/reference");
  replan::experiments::write_report(report);
  replan::experiments::write_figures({folder, source("experiments/report/plots"), source("data/reference")});

  replan::experiments::build_paper({folder, source("paper")});
  // Two scenarios and the sweep's two, of one planner, three runs each.
  CHECK_THAT(contents(folder / "paper/facts.tex"), Catch::Contains("\\thesisfalse") &&
                                                       Catch::Contains("\\newcommand\\resultsscenarios{4}") &&
                                                       Catch::Contains("\\newcommand\\resultsplanners{1}") &&
                                                       Catch::Contains("\\newcommand\\resultsruns{12}"));
  CHECK_THAT(contents(folder / "paper/experiment.tex"), Catch::Contains("\\item[\\texttt{tiny-speeds-200}] ") &&
                                                            Catch::Contains("\\texttt{robot\\_speed = 200.0}") &&
                                                            Catch::Contains("\\item[\\texttt{rrt-connect}]"));
  const std::string log = contents(folder / "paper/replan.log");
  CHECK_THAT(log, Catch::Contains("tables/tiny-speeds-100.tex") && Catch::Contains("tables/tiny-walled-goal.tex") &&
                      Catch::Contains("figures/times-tiny-corridor.pdf") &&
                      Catch::Contains("figures/tiny-speeds-success.pdf"));
  CHECK_THAT(log, !Catch::Contains("is not in this results folder") && !Catch::Contains("rankings.tex"));
  CHECK_THAT(log, !Catch::Contains("There were undefined references") && !Catch::Contains("Overfull \\hbox"));
  if (replan::experiments::find_program("pdftotext")) {
    replan::experiments::run_program({"pdftotext", "paper.pdf", "paper.txt"}, folder, folder / "pdftotext.log");
    const std::string text = contents(folder / "paper.txt");
    CHECK_THAT(text, Catch::Contains("the replan experiment tiny"));
    for (const char* scenario : {"tiny-corridor", "tiny-walled-goal", "tiny-speeds-100", "tiny-speeds-200"}) {
      CHECK_THAT(text, Catch::Contains(std::string("Results in ") + scenario));
    }
    CHECK_THAT(text, !Catch::Contains("Comparison with the thesis") && !Catch::Contains("Limitations") &&
                         !Catch::Contains("not in this results folder") && !Catch::Contains("Barriga"));
  }
  fs::remove_all(folder);
}

TEST_CASE("replan paper refuses a folder without a report, and names TeX's error", "[paper]") {
  if (!tools_present()) return;
  const fs::path folder = fresh_folder("paper-refused");
  CHECK_THROWS_WITH(replan::experiments::build_paper({folder, source("paper")}),
                    Catch::Contains("tables does not exist: run `replan report"));

  fs::create_directories(folder / "tables");
  fs::copy_file(source("tests/data/experiments/runs-small.csv"), folder / "runs.csv");
  const fs::path broken = folder / "broken-source";
  fs::create_directories(broken);
  std::ofstream(broken / "replan.tex")
      << "\\documentclass{article}\n\\begin{document}\n\\nosuchmacro\n\\end{document}\n";
  CHECK_THROWS_WITH(replan::experiments::build_paper({folder, broken}),
                    Catch::Contains("the paper does not compile: ./replan.tex:3: Undefined control sequence") &&
                        Catch::Contains("pdflatex.log"));
  fs::remove_all(folder);
}
