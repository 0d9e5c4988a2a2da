#include "io/run_folder.h"

#include <fmt/core.h>
#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/hash.h"
#include "core/thread_pool.h"
#include "io/files.h"

namespace evoball::io {
namespace {

// splits one CSV line at commas (no quoting: every field is a number).
std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

template <class T>
T ParseNumber(std::string_view field, const std::string& file, int line, const char* column) {
  T value{};
  const auto* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || field.empty())
    throw InputError(file, line, column, fmt::format("expected a number, got '{}'", field));
  return value;
}

std::string FormatUtc(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, format, &tm);
  return buffer;
}

}  // namespace

std::string FormatStatsRow(const GenerationStats& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{:.3f}", r.generation, r.best, r.mean, r.median,
                     r.worst, r.mean_size, r.mean_depth, r.evaluations, r.seconds);
}

std::string FormatStatsCsv(const std::vector<GenerationStats>& rows) {
  std::string out = kStatsHeader;
  out += '\n';
  for (const auto& r : rows) {
    out += FormatStatsRow(r);
    out += '\n';
  }
  return out;
}

std::vector<GenerationStats> ParseStatsCsv(const std::string& text, const std::string& file) {
  static constexpr const char* kColumns[] = {"generation", "best",        "mean",
                                             "median",     "worst",       "mean_size",
                                             "mean_depth", "evaluations", "seconds"};
  std::vector<GenerationStats> rows;
  std::size_t pos = 0;
  int line = 0;
  bool header = false;
  while (pos < text.size()) {
    auto nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view l(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line;
    if (!header) {
      if (l != kStatsHeader)
        throw InputError(file, line, "", fmt::format("expected the header '{}'", kStatsHeader));
      header = true;
      continue;
    }
    const auto f = SplitFields(l);
    if (f.size() != 9)
      throw InputError(file, line, "", fmt::format("expected 9 fields, got {}", f.size()));
    GenerationStats r;
    r.generation = ParseNumber<int>(f[0], file, line, kColumns[0]);
    r.best = ParseNumber<double>(f[1], file, line, kColumns[1]);
    r.mean = ParseNumber<double>(f[2], file, line, kColumns[2]);
    r.median = ParseNumber<double>(f[3], file, line, kColumns[3]);
    r.worst = ParseNumber<double>(f[4], file, line, kColumns[4]);
    r.mean_size = ParseNumber<double>(f[5], file, line, kColumns[5]);
    r.mean_depth = ParseNumber<double>(f[6], file, line, kColumns[6]);
    r.evaluations = ParseNumber<std::int64_t>(f[7], file, line, kColumns[7]);
    r.seconds = ParseNumber<double>(f[8], file, line, kColumns[8]);
    rows.push_back(r);
  }
  if (!header) throw InputError(file, 1, "", "empty statistics (no header)");
  return rows;
}

std::vector<InputRecord> HashInputFiles(
    const std::vector<std::pair<std::string, std::string>>& role_paths) {
  std::vector<InputRecord> out;
  for (const auto& [role, path] : role_paths) out.push_back({role, path, HashHex(ReadFile(path))});
  return out;
}

std::string ProvenanceJson(const Provenance& p) {
  nlohmann::ordered_json j;
  j["version"] = p.version;
  j["commit"] = p.commit;
  j["task"] = p.task;
  j["seed"] = p.seed;
  j["threads"] = p.threads;
  j["host"] = p.host;
  j["command_line"] = p.command_line;
  j["start_time"] = p.start_time;
  j["end_time"] =
      p.end_time.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(p.end_time);
  j["status"] = p.status;
  j["resumed_at"] = p.resumed_at;
  j["resume_command_lines"] = p.resume_command_lines;
  if (!p.randomise.empty()) j["randomise"] = p.randomise;
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const InputRecord& f : p.inputs)
    inputs.push_back({{"role", f.role}, {"path", f.path}, {"fnv1a64", f.hash}});
  j["inputs"] = inputs;
  return j.dump(2) + "\n";
}

Provenance ParseProvenance(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, "", std::string("malformed JSON: ") + e.what());
  }
  Provenance p;
  const auto get = [&](const char* key, auto* value) {
    if (!j.contains(key)) throw InputError(file, 0, key, "is required");
    try {
      if (j[key].is_null()) return;
      j[key].get_to(*value);
    } catch (const nlohmann::json::exception&) {
      throw InputError(file, 0, key, "has the wrong type");
    }
  };
  if (!j.is_object()) throw InputError(file, 0, "", "expected a JSON object");
  get("version", &p.version);
  get("commit", &p.commit);
  get("task", &p.task);
  // nlohmann converts any number to the field's type (wrapping -1, truncating 2.5, undefined for
  // 1e300): the seed must be an unsigned integer and threads one a run can have.
  if (j.contains("seed") && !j["seed"].is_number_unsigned())
    throw InputError(file, 0, "seed", "must be an unsigned 64-bit integer");
  if (j.contains("threads") &&
      !(j["threads"].is_number_integer() && j["threads"].get<std::int64_t>() >= 1 &&
        j["threads"].get<std::int64_t>() <= kMaxThreads))
    throw InputError(
        file, 0, "threads",
        "must be a whole number of threads in [1, " + std::to_string(kMaxThreads) + "]");
  get("seed", &p.seed);
  get("threads", &p.threads);
  get("host", &p.host);
  get("command_line", &p.command_line);
  get("start_time", &p.start_time);
  get("end_time", &p.end_time);
  get("status", &p.status);
  get("resumed_at", &p.resumed_at);
  get("resume_command_lines", &p.resume_command_lines);
  if (j.contains("randomise")) get("randomise", &p.randomise);
  if (j.contains("inputs")) {  // absent in files written before inputs were recorded
    if (!j["inputs"].is_array()) throw InputError(file, 0, "inputs", "expected an array");
    for (const auto& f : j["inputs"]) {
      if (!f.is_object() || !f.contains("role") || !f.contains("path") || !f.contains("fnv1a64") ||
          !f["role"].is_string() || !f["path"].is_string() || !f["fnv1a64"].is_string())
        throw InputError(file, 0, "inputs", "expected objects with role, path and fnv1a64");
      p.inputs.push_back({f["role"].get<std::string>(), f["path"].get<std::string>(),
                          f["fnv1a64"].get<std::string>()});
    }
  }
  return p;
}

std::string IsoUtcNow() { return FormatUtc("%Y-%m-%dT%H:%M:%SZ"); }

std::string CompactUtcNow() { return FormatUtc("%Y%m%d-%H%M%S"); }

std::string HostName() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "unknown";
  return buffer;
}

std::string DefaultRunFolder(const std::string& task, std::uint64_t seed) {
  return fmt::format("runs/{}-{}-s{}", task, CompactUtcNow(), seed);
}

RunFolder RunFolder::Create(const std::string& path, bool force) {
  const PathState state = InspectPath(path);
  switch (state) {
    case PathState::kNotADirectory:
      throw InputError(path, 0, "--out", "exists and is not a directory");
    case PathState::kNonEmptyDirectory:
      if (FolderLock::IsHeld(path)) FolderLock::Acquire(path, "--out");  // names the holder
      if (!force) {
        // a folder killed before its first checkpoint cannot be resumed: do not suggest it.
        const bool resumable =
            FileExists(path + "/" + kCheckpointFile) && FileExists(path + "/" + kConfigFile);
        throw InputError(path, 0, "--out",
                         resumable ? "run folder exists and is not empty (use --force to "
                                     "overwrite it, or --resume to continue it)"
                                   : "folder exists and is not empty, and holds no checkpoint to "
                                     "resume (use --force to overwrite it, or another --out)");
      }
      break;
    case PathState::kAbsent:
    case PathState::kEmptyDirectory:
      break;
  }
  EnsureDirectory(path);
  FolderLock lock = FolderLock::Acquire(path, "--out");
  RemoveTemporaryFiles(path);
  if (state == PathState::kNonEmptyDirectory)
    for (const char* name :
         {kConfigFile, kProvenanceFile, kStatsFile, kBestFile, kCheckpointFile, kLogFile})
      RemoveFileIfExists(path + "/" + name);
  return RunFolder(path, std::move(lock));
}

RunFolder RunFolder::Open(const std::string& path) {
  if (InspectPath(path) != PathState::kNonEmptyDirectory)
    throw InputError(path, 0, "--resume", "is not a run folder (missing or empty)");
  for (const char* name : {kConfigFile, kCheckpointFile})
    if (!FileExists(path + "/" + name))
      throw InputError(path + "/" + name, 0, "--resume",
                       "missing: the folder is not a resumable run folder (killed before its "
                       "first checkpoint? start it again with --force)");
  RunFolder folder(path, FolderLock::Acquire(path, "--resume"));
  RemoveTemporaryFiles(path);  // of a writer killed mid-write
  if (folder.Has(kLogFile)) folder.log_ = folder.Read(kLogFile);
  return folder;
}

std::string RunFolder::PathOf(std::string_view name) const {
  return path_ + "/" + std::string(name);
}

void RunFolder::Write(std::string_view name, std::string_view content,
                      Durability durability) const {
  EVOBALL_CHECK(
      !name.empty() && name.find('/') == std::string_view::npos && name != "." && name != "..",
      "run-folder file names are plain names");
  WriteFileAtomic(PathOf(name), content, durability);
}

std::string RunFolder::Read(std::string_view name) const { return ReadFile(PathOf(name)); }

bool RunFolder::Has(std::string_view name) const { return FileExists(PathOf(name)); }

void RunFolder::AppendLog(std::string_view line) {
  if (!log_.empty() && log_.back() != '\n') log_ += '\n';
  log_ += line;
  log_ += '\n';
  Write(kLogFile, log_, Durability::kRename);
}

void RunFolder::WriteStats(const std::vector<GenerationStats>& rows) const {
  Write(kStatsFile, FormatStatsCsv(rows), Durability::kRename);
}

}  // namespace evoball::io
