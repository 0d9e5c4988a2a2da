#include "io/run_folder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/hash.h"
#include "io/files.h"
#include "support/test_dir.h"

namespace evoball::io {
namespace {

namespace fs = std::filesystem;

std::vector<GenerationStats> SampleRows() {
  GenerationStats a;
  a.generation = 0;
  a.best = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  a.mean = 1.0 / 3.0;
  a.median = 40.0;
  a.worst = -2.5e-300;
  a.mean_size = 12.75;
  a.mean_depth = 4.0;
  a.evaluations = 500;
  a.seconds = 0.12345;
  GenerationStats b = a;
  b.generation = 1;
  b.best = 64.0;
  b.mean = std::nextafter(1.0, 2.0);
  b.evaluations = 1000;
  b.seconds = 2.0;
  return {a, b};
}

TEST(StatsCsvTest, FormatIsPinned) {
  const std::string csv = FormatStatsCsv(SampleRows());
  EXPECT_EQ(csv,
            "generation,best,mean,median,worst,mean_size,mean_depth,evaluations,seconds\n"
            "0,0.30000000000000004,0.3333333333333333,40,-2.5e-300,12.75,4,500,0.123\n"
            "1,64,1.0000000000000002,40,-2.5e-300,12.75,4,1000,2.000\n");
  Fnv1a h;
  h.Add(csv);
  EXPECT_EQ(h.value(), 0xe0cdc341bb786c60ULL) << std::hex << h.value();
}

TEST(StatsCsvTest, RoundTripsEveryFitnessBitExactly) {
  const auto rows = SampleRows();
  const auto parsed = ParseStatsCsv(FormatStatsCsv(rows), "stats.csv");
  ASSERT_EQ(parsed.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(parsed[i].generation, rows[i].generation);
    EXPECT_EQ(parsed[i].best, rows[i].best);
    EXPECT_EQ(parsed[i].mean, rows[i].mean);
    EXPECT_EQ(parsed[i].median, rows[i].median);
    EXPECT_EQ(parsed[i].worst, rows[i].worst);
    EXPECT_EQ(parsed[i].mean_size, rows[i].mean_size);
    EXPECT_EQ(parsed[i].mean_depth, rows[i].mean_depth);
    EXPECT_EQ(parsed[i].evaluations, rows[i].evaluations);
  }
  EXPECT_TRUE(ParseStatsCsv(FormatStatsCsv({}), "s").empty());
}

TEST(StatsCsvTest, MalformedRowsNameFileLineAndColumn) {
  const std::string header = std::string(kStatsHeader) + "\n";
  try {
    ParseStatsCsv(header + "0,1,2,3,4,5,6,7,0.1\n1,1,x,3,4,5,6,7,0.1\n", "run/stats.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run/stats.csv");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "mean");
  }
  EXPECT_THROW(ParseStatsCsv(header + "0,1,2\n", "s"), InputError);
  EXPECT_THROW(ParseStatsCsv("gen,best\n", "s"), InputError);
  EXPECT_THROW(ParseStatsCsv("", "s"), InputError);
}

TEST(ProvenanceTest, JsonRoundTripsAndHasTheKeys) {
  Provenance p;
  p.version = "0.1.0";
  p.commit = "abc123";
  p.task = "multiplexer6";
  p.seed = 18446744073709551615ULL;
  p.threads = 2;
  p.host = "box";
  p.command_line = {"evoball", "evolve", "c.yaml", "--set", "gp.generations=3"};
  p.start_time = "2026-12-13T09:49:22Z";
  p.status = "running";
  const std::string json = ProvenanceJson(p);
  EXPECT_NE(json.find("\"end_time\": null"), std::string::npos) << json;
  for (const char* key : {"version", "commit", "seed", "threads", "host", "command_line",
                          "start_time", "end_time", "status"})
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
  p.end_time = "2026-12-13T10:00:00Z";
  p.status = "finished";
  p.resumed_at = {"2026-12-13T09:55:00Z"};
  p.resume_command_lines = {{"evoball", "evolve", "--resume", "run"}};
  const Provenance q = ParseProvenance(ProvenanceJson(p), "provenance.json");
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.threads, 2);
  EXPECT_EQ(q.command_line, p.command_line);
  EXPECT_EQ(q.end_time, p.end_time);
  EXPECT_EQ(q.status, "finished");
  EXPECT_EQ(q.resumed_at, p.resumed_at);
  EXPECT_EQ(q.resume_command_lines, p.resume_command_lines);
  EXPECT_THROW(ParseProvenance("{", "provenance.json"), InputError);
  EXPECT_THROW(ParseProvenance("{\"version\": 3}", "provenance.json"), InputError);
}

TEST(ProvenanceTest, NumbersMustBeWholeAndInRange) {
  Provenance p;
  p.seed = 7;
  p.threads = 2;
  const std::string json = ProvenanceJson(p);
  auto with = [&](const std::string& key, const std::string& value) {
    std::string t = json;
    const std::size_t at = t.find("\"" + key + "\": ");
    const std::size_t begin = at + key.size() + 4, end = t.find(',', begin);
    return t.replace(begin, end - begin, value);
  };
  auto key_of_error = [](const std::string& text) {
    try {
      ParseProvenance(text, "provenance.json");
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(ParseProvenance(with("seed", "18446744073709551615"), "p").seed,
            18446744073709551615ULL);
  // a seed the run could not have had, and a thread count outside 1..256, are refused (were
  // wrapped, truncated or, for 1e300, undefined behaviour)
  for (const char* seed : {"-1", "2.5", "1e300", "\"3\"", "true"})
    EXPECT_EQ(key_of_error(with("seed", seed)), "seed") << seed;
  for (const char* threads : {"0", "-2", "2.5", "1e300", "257", "4294967297"})
    EXPECT_EQ(key_of_error(with("threads", threads)), "threads") << threads;
}

TEST(TimeTest, IsoUtcHasTheShape) {
  const std::string t = IsoUtcNow();
  ASSERT_EQ(t.size(), 20u) << t;
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], 'T');
  EXPECT_EQ(t.back(), 'Z');
  EXPECT_EQ(CompactUtcNow().size(), 15u);
  const std::string folder = DefaultRunFolder("multiplexer6", 7);
  EXPECT_EQ(folder.rfind("runs/multiplexer6-", 0), 0u) << folder;
  EXPECT_EQ(folder.substr(folder.size() - 3), "-s7");
}

TEST(RunFolderTest, CreateRefusesNonEmptyFolderWithoutForce) {
  TestDir dir;
  const std::string run = dir / "run";
  {
    RunFolder folder = RunFolder::Create(run, false);
    folder.Write(kBestFile, "(best)\n");
    folder.Write("extra.txt", "user file");
  }
  try {
    RunFolder::Create(run, false);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), run);
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos);
  }
  EXPECT_EQ(ReadFile(run + "/" + kBestFile), "(best)\n") << "a refused create touches nothing";
  RunFolder forced = RunFolder::Create(run, true);
  EXPECT_FALSE(forced.Has(kBestFile)) << "--force removes the old run's files";
  EXPECT_TRUE(forced.Has("extra.txt")) << "--force never removes files it does not own";
  // an existing empty directory is fine without --force
  fs::create_directory(dir / "empty");
  EXPECT_NO_THROW(RunFolder::Create(dir / "empty", false));
  WriteFileAtomic(dir / "plain", "x");
  EXPECT_THROW(RunFolder::Create(dir / "plain", true), InputError);
}

TEST(RunFolderTest, WritesStatsAndContinuesTheLogOnOpen) {
  TestDir dir;
  const std::string run = dir / "nested/run";
  {
    RunFolder folder = RunFolder::Create(run, false);
    folder.Write(kConfigFile, "seed: 1\n");
    folder.Write(kCheckpointFile, "state");
    folder.WriteStats(SampleRows());
    folder.AppendLog("first");
    folder.AppendLog("second");
  }
  EXPECT_EQ(ReadFile(run + "/" + kStatsFile), FormatStatsCsv(SampleRows()));
  RunFolder reopened = RunFolder::Open(run);
  reopened.AppendLog("third");
  EXPECT_EQ(reopened.Read(kLogFile), "first\nsecond\nthird\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(run)) ++entries;
  EXPECT_EQ(entries, 5) << "config, checkpoint, stats, log, .lock; no temporaries";
  EXPECT_TRUE(FileExists(run + "/" + kLockFile));
}

TEST(RunFolderTest, OpenRejectsFoldersThatCannotBeResumed) {
  TestDir dir;
  EXPECT_THROW(RunFolder::Open(dir / "missing"), InputError);
  EXPECT_THROW(RunFolder::Open(dir.path()), InputError);  // empty
  WriteFileAtomic(dir / kConfigFile, "seed: 1\n");
  try {
    RunFolder::Open(dir.path());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir / kCheckpointFile);
    EXPECT_EQ(e.key(), "--resume");
  }
}

}  // namespace
}  // namespace evoball::io
