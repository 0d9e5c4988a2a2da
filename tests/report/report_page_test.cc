#include "report/report_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/files.h"
#include "io/run_folder.h"
#include "io/trajectory.h"
#include "io/trajectory_reader.h"
#include "support/test_dir.h"

namespace evoball::report {
namespace {

std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

std::vector<gp::GenerationStats> Stats(int n) {
  std::vector<gp::GenerationStats> rows;
  for (int g = 0; g < n; ++g) {
    gp::GenerationStats s;
    s.generation = g;
    s.best = 100 + 2 * g;
    s.mean = 60 + g;
    s.median = 55 + g;
    s.worst = 10;
    s.mean_size = 20;
    s.mean_depth = 4;
    s.evaluations = 30;
    s.seconds = 0.1;
    rows.push_back(s);
  }
  return rows;
}

std::string TrajectoryCsv(const std::string& backend) {
  tasks::TrialRecord r;
  for (int s = 0; s <= 5; ++s) {
    tasks::TrajectoryPoint p;
    p.step = s;
    p.robot = {0.1 + 0.01 * s, 0.2, 0.3};
    p.ball = {0.4, 0.35};
    r.points.push_back(p);
  }
  io::TrajectoryMeta m;
  m.task = "ball_homing";
  m.backend = backend;
  m.controller = "best_primitive.txt";
  return io::FormatTrajectoryCsv({r}, m);
}

TEST(ReportPageTest, DetectsTheKindOfFolder) {
  io::TestDir run, study, table_only, empty;
  io::WriteFileAtomic(run / "stats.csv", io::FormatStatsCsv(Stats(3)));
  io::WriteFileAtomic(study / "summary.md", "# s\n");
  io::WriteFileAtomic(table_only / "controllers.csv", "a,b\n1,2\n");
  EXPECT_EQ(DetectReportKind(run.path()), ReportKind::kRun);
  EXPECT_EQ(DetectReportKind(study.path()), ReportKind::kStudy);
  EXPECT_EQ(DetectReportKind(table_only.path()), ReportKind::kStudy);
  try {
    DetectReportKind(empty.path());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), empty.path());
    EXPECT_NE(e.message().find("stats.csv"), std::string::npos);
  }
  EXPECT_THROW(DetectReportKind(empty / "missing"), InputError);
  EXPECT_THROW(DetectReportKind(run / "stats.csv"), InputError);
}

TEST(ReportPageTest, CsvTables) {
  const CsvTable t = ParseCsvTable("# note one\n# note two\na,b,c\n1,\"x, y\",0.123456789\n", "t");
  ASSERT_EQ(t.comments.size(), 2u);
  EXPECT_EQ(t.comments[1], "note two");
  ASSERT_EQ(t.header.size(), 3u);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], "x, y");
  const std::string html = CsvTableHtml(t, 10);
  EXPECT_NE(html.find("<td>0.1235</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"s\">x, y</td>"), std::string::npos);
  try {
    ParseCsvTable("a,b\n1,2\n3\n", "t.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.csv");
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_THROW(ParseCsvTable("", "e.csv"), InputError);
  const CsvTable many = ParseCsvTable("a\n1\n2\n3\n", "m");
  const std::string cut = CsvTableHtml(many, 2);
  EXPECT_EQ(Count(cut, "<tr>"), 3u);
  EXPECT_NE(cut.find("2 of 3 rows"), std::string::npos);
}

TEST(ReportPageTest, FitnessCurvesHaveBestMeanMedian) {
  const std::string svg = FitnessCurvesSvg(Stats(11), "t<1>");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(Count(svg, "<polyline"), 3u);
  for (const char* c : {"curve-best", "curve-mean", "curve-median"}) {
    const std::size_t a = svg.find(c);
    ASSERT_NE(a, std::string::npos) << c;
    const std::size_t p = svg.find("points=\"", a);
    const std::size_t e = svg.find('"', p + 8);
    EXPECT_EQ(Count(svg.substr(p, e - p), ","), 11u) << c;  // one point per generation
  }
  EXPECT_NE(svg.find("t&lt;1&gt;"), std::string::npos);
  EXPECT_THROW(FitnessCurvesSvg({}, "x"), InputError);
}

TEST(ReportPageTest, MarkdownSubset) {
  const std::string html = MarkdownToHtml(
      "# Title `x`\n\n- config: `a<b`\n- **bold**\n\n| h1 | h2 |\n|---|---|\n| 1 | 2 |\n\ntext "
      "line\nmore\n");
  EXPECT_NE(html.find("<h2>Title <code>x</code></h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<li>config: <code>a&lt;b</code></li>"), std::string::npos);
  EXPECT_NE(html.find("<li><b>bold</b></li>"), std::string::npos);
  EXPECT_NE(html.find("<th>h1</th><th>h2</th>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"s\">1</td>"), std::string::npos);
  EXPECT_EQ(html.find("---"), std::string::npos);
  EXPECT_NE(html.find("<p>text line more</p>"), std::string::npos);
}

TEST(ReportPageTest, RunReport) {
  io::TestDir run;
  io::WriteFileAtomic(run / "stats.csv", io::FormatStatsCsv(Stats(5)));
  io::WriteFileAtomic(run / "best.sexpr", "; best\n(ROOT (MOVE a0))\n");
  io::WriteFileAtomic(run / "best_trials.csv",
                      "# evoball_trials_csv 1\n# task ball_homing\ntrial,fitness\n0,170\n1,165\n");
  io::WriteFileAtomic(run / "best_trajectory.csv", TrajectoryCsv("lut"));
  io::WriteFileAtomic(run / "config.yaml", "task: ball_homing\n");
  io::WriteFileAtomic(run / "provenance.json", "{\"task\": \"ball_homing\", \"seed\": 4}");
  const ReportKind kind = DetectReportKind(run.path());
  const std::vector<std::string> files = ReportTrajectoryFiles(run.path(), kind);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(ReportConfigPath(run.path(), kind), run / "config.yaml");
  ReplayTrack track;
  track.trajectory = io::LoadTrajectory(files[0]);
  const std::string html = FormatReportPage(run.path(), kind, {track}, world::WorldParams{}, true);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Count(html, "<polyline"), 3u);
  EXPECT_NE(html.find("(ROOT (MOVE a0))"), std::string::npos);
  EXPECT_NE(html.find("<td>165</td>"), std::string::npos);
  EXPECT_NE(html.find("evoball-replay-data"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"s\">ball_homing</td>"), std::string::npos);
  EXPECT_EQ(Count(html, "<script"), Count(html, "</script>"));
}

TEST(ReportPageTest, StudyReport) {
  io::TestDir study;
  io::WriteFileAtomic(
      study / "summary.md",
      "# Transfer study\n\n- config: `configs/ball_homing.yaml`, seed 7\n\n| a | b |\n"
      "|---|---|\n| 1 | 2 |\n");
  io::WriteFileAtomic(study / "controllers.csv", "controller,from_mean\nx.sexpr,150.5\n");
  io::WriteFileAtomic(study / "trials.csv",
                      "controller,backend,fitness\nx.sexpr,lut,150\nx.sexpr,bullet,140\n");
  io::EnsureDirectory(study / "trajectories");
  io::WriteFileAtomic(study / "trajectories/a-lut.csv", TrajectoryCsv("lut"));
  io::WriteFileAtomic(study / "trajectories/a-bullet.csv", TrajectoryCsv("bullet"));
  io::WriteFileAtomic(study / "trajectories/b-lut.csv", TrajectoryCsv("lut"));
  const ReportKind kind = DetectReportKind(study.path());
  ASSERT_EQ(kind, ReportKind::kStudy);
  const std::vector<std::string> files = ReportTrajectoryFiles(study.path(), kind);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], study / "trajectories/a-lut.csv");  // trials.csv lists lut first
  EXPECT_EQ(files[1], study / "trajectories/a-bullet.csv");
  EXPECT_EQ(ReportConfigPath(study.path(), kind), "configs/ball_homing.yaml");
  std::vector<ReplayTrack> tracks(2);
  for (int i = 0; i < 2; ++i) tracks[i].trajectory = io::LoadTrajectory(files[i]);
  const std::string html = FormatReportPage(study.path(), kind, tracks, world::WorldParams{}, true);
  EXPECT_NE(html.find("<h2>Transfer study</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>controllers.csv</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>trials.csv</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td>150.5</td>"), std::string::npos);
  EXPECT_NE(html.find("evoball-replay-data"), std::string::npos);
  // A broken table is an error naming the file and line.
  io::WriteFileAtomic(study / "trials.csv", "a,b\n1\n");
  try {
    FormatReportPage(study.path(), kind, {}, world::WorldParams{}, true);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.file().find("trials.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace evoball::report
