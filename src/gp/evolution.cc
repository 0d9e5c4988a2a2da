#include "gp/evolution.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "core/statistics.h"
#include "gp/operators.h"
#include "gp/sexpr.h"

namespace evoball::gp {
namespace {

// Purposes of random streams: Rng::Derive(seed, {purpose, generation, island, event, ...}).
enum Purpose : std::uint64_t { kInit = 1, kBreed = 2, kReplace = 3, kCell = 4 };

constexpr const char* kStateMagic = "evoball-gp-state 1";

std::string Hex(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::hex);
  return std::string(buf, r.ptr);
}

bool ParseHex(std::string_view s, double* v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v, std::chars_format::hex);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string OneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

struct Evolution::Pending {
  Individual individual;
  int island = 0;
  int home_cell = 0;   // cellular: the cell whose member it replaces
  int slot = -1;       // generational: the slot it fills
  int eval_index = 0;  // EvalContext::individual
};

Evolution::Evolution(GpParams params, std::shared_ptr<const PrimitiveSet> primitives,
                     FitnessFn fitness, ThreadPool* pool, std::uint64_t seed)
    : params_(std::move(params)),
      primitives_(std::move(primitives)),
      fitness_(std::move(fitness)),
      pool_(pool),
      seed_(seed),
      target_fitness_(std::numeric_limits<double>::infinity()) {
  EVOBALL_CHECK(primitives_ && primitives_->finalised(), "a finalised primitive set is required");
  EVOBALL_CHECK(static_cast<bool>(fitness_), "a fitness function is required");
  params_.Validate();
  for (int t = 0; t < primitives_->num_trees(); ++t) {
    const int need = primitives_->MinDepth(primitives_->root_type(t));
    if (params_.max_depth_new < need)
      throw InputError("", 0, "max_depth_new",
                       "this language's trees need at least " + std::to_string(need) +
                           " levels, max_depth_new is " + std::to_string(params_.max_depth_new));
  }
  islands_.resize(params_.islands.count);
}

Evolution::~Evolution() = default;

int Evolution::num_cells() const {
  return params_.cellular.enabled ? params_.cellular.width * params_.cellular.height : 1;
}

int Evolution::CellOf(int member) const {
  if (!params_.cellular.enabled) return 0;
  return member / (params_.population / num_cells());
}

std::vector<int> Evolution::MatingArea(int cell) const {
  std::vector<int> members;
  if (!params_.cellular.enabled) {
    members.resize(params_.population);
    std::iota(members.begin(), members.end(), 0);
    return members;
  }
  const CellularParams& c = params_.cellular;
  const int capacity = params_.population / num_cells();
  const int cx = cell % c.width, cy = cell / c.width;
  std::vector<char> in(num_cells(), 0);
  for (int dy = -c.neighbourhood; dy <= c.neighbourhood; ++dy)
    for (int dx = -c.neighbourhood; dx <= c.neighbourhood; ++dx) {
      const int x = ((cx + dx) % c.width + c.width) % c.width;
      const int y = ((cy + dy) % c.height + c.height) % c.height;
      in[y * c.width + x] = 1;
    }
  for (int k = 0; k < num_cells(); ++k)
    if (in[k])
      for (int m = 0; m < capacity; ++m) members.push_back(k * capacity + m);
  return members;
}

std::vector<double> Evolution::Scores(int island) const {
  const auto& pop = islands_[island];
  std::vector<double> score(pop.size());
  for (std::size_t k = 0; k < pop.size(); ++k)
    score[k] = pop[k].fitness - params_.parsimony * pop[k].Size();
  return score;
}

void Evolution::Evaluate(std::vector<Pending>& batch, int generation) {
  std::vector<Pending*> todo;
  for (Pending& p : batch)
    if (!p.individual.evaluated) todo.push_back(&p);
  auto run = [&](std::size_t i, int worker) {
    Pending& p = *todo[i];
    EvalContext ctx;
    ctx.seed = seed_;
    ctx.generation = generation;
    ctx.individual = p.eval_index;
    ctx.worker = worker;
    p.individual.fitness = fitness_(p.individual, ctx);
    p.individual.evaluated = true;
  };
  if (pool_)
    pool_->ParallelFor(todo.size(), run);
  else
    for (std::size_t i = 0; i < todo.size(); ++i) run(i, 0);
  evaluations_ += static_cast<std::int64_t>(todo.size());
  // Best of run, scanning in batch order so ties resolve the same way for any thread count.
  for (const Pending& p : batch)
    if (!best_.evaluated || p.individual.fitness > best_.fitness) best_ = p.individual;
}

void Evolution::Initialise() {
  const auto start = std::chrono::steady_clock::now();
  const int pop = params_.population;
  std::vector<Pending> batch;
  batch.reserve(static_cast<std::size_t>(pop) * islands_.size());
  for (int isl = 0; isl < num_islands(); ++isl)
    for (int k = 0; k < pop; ++k) {
      Rng rng = Rng::Derive(
          seed_, {kInit, static_cast<std::uint64_t>(isl), static_cast<std::uint64_t>(k)});
      Pending p;
      p.individual = InitialIndividual(*primitives_, params_, k, rng);
      p.island = isl;
      p.slot = k;
      p.eval_index = isl * pop + k;
      batch.push_back(std::move(p));
    }
  const std::int64_t before = evaluations_;
  Evaluate(batch, 0);
  for (auto& isl : islands_) isl.assign(pop, Individual{});
  for (Pending& p : batch) islands_[p.island][p.slot] = std::move(p.individual);
  generation_ = 0;
  RecordStats(0, evaluations_ - before, Seconds(start));
}

void Evolution::Breed(int island, int generation, int event, int home_cell, int budget,
                      const std::vector<double>& score, std::vector<Pending>& out) const {
  Rng rng =
      Rng::Derive(seed_, {kBreed, static_cast<std::uint64_t>(generation),
                          static_cast<std::uint64_t>(island), static_cast<std::uint64_t>(event)});
  const auto& pop = islands_[island];
  const std::vector<int> area = MatingArea(home_cell);
  const double r = rng.Uniform();
  const double any = params_.crossover_any, fn = params_.crossover_function;
  auto emit = [&](Individual ind) {
    Pending p;
    p.individual = std::move(ind);
    p.island = island;
    p.home_cell = home_cell;
    out.push_back(std::move(p));
  };
  if (r < any + fn) {
    const int a = Tournament(area, score, params_.tournament, rng);
    const int b = Tournament(area, score, params_.tournament, rng);
    auto children = Crossover(pop[a], pop[b], r >= any, params_.max_depth_crossover, rng);
    emit(std::move(children.first));
    if (budget >= 2) emit(std::move(children.second));
  } else if (r < any + fn + params_.copy) {
    emit(pop[Tournament(area, score, params_.tournament, rng)]);
  } else {
    const int a = Tournament(area, score, params_.tournament, rng);
    emit(
        Mutate(pop[a], *primitives_, params_.max_mutation_depth, params_.max_depth_crossover, rng));
  }
}

void Evolution::StepGenerational(int generation) {
  const int pop = params_.population;
  std::vector<Pending> batch;
  for (int isl = 0; isl < num_islands(); ++isl) {
    const std::vector<double> score = Scores(isl);
    std::vector<int> order(pop);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] > score[b]; });
    std::vector<char> elite(pop, 0);
    for (int e = 0; e < params_.elitism; ++e) elite[order[e]] = 1;
    for (int k = 0; k < pop; ++k) {
      const std::size_t first = batch.size();
      if (elite[k]) {
        Pending p;
        p.individual = islands_[isl][k];
        p.island = isl;
        batch.push_back(std::move(p));
      } else {
        Breed(isl, generation, k, CellOf(k), 1, score, batch);
      }
      batch[first].slot = k;
      batch[first].eval_index = isl * pop + k;
    }
  }
  Evaluate(batch, generation);
  for (Pending& p : batch) islands_[p.island][p.slot] = std::move(p.individual);
}

void Evolution::StepSteadyState(int generation) {
  const int pop = params_.population;
  const int nisl = num_islands();
  std::vector<int> produced(nisl, 0), events(nisl, 0);
  while (produced[0] < pop) {
    std::vector<Pending> batch;
    for (int isl = 0; isl < nisl; ++isl) {
      const std::vector<double> score = Scores(isl);
      const int budget = std::min(params_.steady_state_batch, pop - produced[isl]);
      const std::size_t first = batch.size();
      while (static_cast<int>(batch.size() - first) < budget) {
        int cell = 0;
        if (params_.cellular.enabled) {
          Rng rng = Rng::Derive(
              seed_, {kCell, static_cast<std::uint64_t>(generation),
                      static_cast<std::uint64_t>(isl), static_cast<std::uint64_t>(events[isl])});
          cell = static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(num_cells())));
        }
        Breed(isl, generation, events[isl]++, cell, budget - static_cast<int>(batch.size() - first),
              score, batch);
      }
      for (std::size_t j = first; j < batch.size(); ++j)
        batch[j].eval_index = isl * pop + produced[isl] + static_cast<int>(j - first);
    }
    Evaluate(batch, generation);
    // Insertion in batch order: each offspring replaces the loser of an inverse tournament in
    // its home cell (the whole island when not cellular).
    std::vector<std::vector<double>> scores(nisl);
    for (int isl = 0; isl < nisl; ++isl) scores[isl] = Scores(isl);
    for (Pending& p : batch) {
      const int ordinal = p.eval_index - p.island * pop;
      Rng rng = Rng::Derive(
          seed_, {kReplace, static_cast<std::uint64_t>(generation),
                  static_cast<std::uint64_t>(p.island), static_cast<std::uint64_t>(ordinal)});
      std::vector<int> cell_members;
      if (params_.cellular.enabled) {
        const int capacity = pop / num_cells();
        for (int m = 0; m < capacity; ++m) cell_members.push_back(p.home_cell * capacity + m);
      } else {
        cell_members.resize(pop);
        std::iota(cell_members.begin(), cell_members.end(), 0);
      }
      std::vector<double>& score = scores[p.island];
      const int victim =
          InverseTournament(cell_members, score, params_.replacement_tournament, rng);
      score[victim] = p.individual.fitness - params_.parsimony * p.individual.Size();
      islands_[p.island][victim] = std::move(p.individual);
      ++produced[p.island];
    }
  }
}

void Evolution::RunGeneration() {
  EVOBALL_CHECK(generation_ >= 0, "Initialise() or LoadState() first");
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t before = evaluations_;
  const int generation = generation_ + 1;
  if (params_.loop == Loop::kGenerational)
    StepGenerational(generation);
  else
    StepSteadyState(generation);
  generation_ = generation;
  if (internal_migration_ && MigrationDue()) Migrate();
  RecordStats(generation, evaluations_ - before, Seconds(start));
}

bool Evolution::Done() const {
  if (generation_ >= params_.generations) return true;
  return best_.evaluated && best_.fitness >= target_fitness_;
}

bool Evolution::MigrationDue() const {
  return num_islands() > 1 && params_.islands.migrants > 0 && generation_ > 0 &&
         generation_ % params_.islands.migration_interval == 0;
}

std::vector<Individual> Evolution::Emigrants(int island) const {
  const std::vector<double> score = Scores(island);
  std::vector<int> order(score.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] > score[b]; });
  std::vector<Individual> out;
  for (int m = 0; m < params_.islands.migrants && m < static_cast<int>(order.size()); ++m)
    out.push_back(islands_[island][order[m]]);
  return out;
}

void Evolution::Immigrate(int island, std::vector<Individual> immigrants) {
  const std::vector<double> score = Scores(island);
  std::vector<int> order(score.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] < score[b]; });
  for (std::size_t m = 0; m < immigrants.size() && m < order.size(); ++m) {
    EVOBALL_CHECK(immigrants[m].evaluated, "immigrants must be evaluated");
    if (immigrants[m].fitness > best_.fitness || !best_.evaluated) best_ = immigrants[m];
    islands_[island][order[m]] = std::move(immigrants[m]);
  }
}

void Evolution::Migrate() {
  const int n = num_islands();
  std::vector<std::vector<Individual>> outgoing(n);
  for (int i = 0; i < n; ++i) outgoing[i] = Emigrants(i);
  for (int i = 0; i < n; ++i) Immigrate((i + 1) % n, std::move(outgoing[i]));
}

void Evolution::RecordStats(int generation, std::int64_t evaluations, double seconds) {
  std::vector<double> f;
  double size = 0.0, depth = 0.0;
  for (const auto& isl : islands_)
    for (const Individual& ind : isl) {
      f.push_back(ind.fitness);
      size += ind.Size();
      depth += ind.Depth();
    }
  GenerationStats s;
  s.generation = generation;
  s.evaluations = evaluations;
  s.seconds = seconds;
  if (!f.empty()) {
    std::vector<double> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    s.best = sorted.back();
    s.worst = sorted.front();
    s.median = SortedMedian(sorted);
    double sum = 0.0;
    for (double v : f) sum += v;  // population order: deterministic
    s.mean = sum / static_cast<double>(n);
    s.mean_size = size / static_cast<double>(n);
    s.mean_depth = depth / static_cast<double>(n);
  }
  stats_.push_back(s);
}

std::string Evolution::ParamsSignature() const {
  const GpParams& p = params_;
  std::ostringstream o;
  // `generations` is left out on purpose: a resumed run may be extended.
  o << "population=" << p.population << " loop=" << ToString(p.loop)
    << " steady_state_batch=" << p.steady_state_batch << " init=" << ToString(p.init)
    << " min_depth_new=" << p.min_depth_new << " max_depth_new=" << p.max_depth_new
    << " max_depth_crossover=" << p.max_depth_crossover
    << " max_mutation_depth=" << p.max_mutation_depth << " tournament=" << p.tournament
    << " replacement_tournament=" << p.replacement_tournament
    << " crossover_any=" << Hex(p.crossover_any)
    << " crossover_function=" << Hex(p.crossover_function) << " copy=" << Hex(p.copy)
    << " mutation=" << Hex(p.mutation) << " parsimony=" << Hex(p.parsimony)
    << " elitism=" << p.elitism << " cellular=" << p.cellular.enabled << "," << p.cellular.width
    << "," << p.cellular.height << "," << p.cellular.cell_capacity << ","
    << p.cellular.neighbourhood << " islands=" << p.islands.count << ","
    << p.islands.migration_interval << "," << p.islands.migrants << ","
    << ToString(p.islands.topology);
  return o.str();
}

std::string Evolution::SaveState() const {
  EVOBALL_CHECK(generation_ >= 0, "nothing to save before Initialise()");
  const PrimitiveSet& ps = *primitives_;
  std::string out;
  out += std::string(kStateMagic) + "\n";
  out += "params " + ParamsSignature() + "\n";
  out += "primitives " + ps.Signature() + "\n";
  out += "seed " + std::to_string(seed_) + "\n";
  out += "generation " + std::to_string(generation_) + "\n";
  out += "evaluations " + std::to_string(evaluations_) + "\n";
  out += "stats " + std::to_string(stats_.size()) + "\n";
  for (const GenerationStats& s : stats_) {
    out += std::to_string(s.generation) + " " + Hex(s.best) + " " + Hex(s.mean) + " " +
           Hex(s.median) + " " + Hex(s.worst) + " " + Hex(s.mean_size) + " " + Hex(s.mean_depth) +
           " " + std::to_string(s.evaluations) + " " + Hex(s.seconds) + "\n";
  }
  auto individual = [&](const Individual& ind) {
    return Hex(ind.fitness) + " " + (ind.evaluated ? "1" : "0") + " " + OneLine(ToSexpr(ind, ps)) +
           "\n";
  };
  out += "best " + individual(best_);
  for (int i = 0; i < num_islands(); ++i) {
    out += "island " + std::to_string(i) + " " + std::to_string(islands_[i].size()) + "\n";
    for (const Individual& ind : islands_[i]) out += individual(ind);
  }
  out += "end\n";
  return out;
}

void Evolution::LoadState(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  std::vector<std::string_view> lines;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::size_t at = 0;
  auto fail = [&](const std::string& message) -> void {
    throw InputError(source, static_cast<int>(std::min(at + 1, lines.size() + 1)), "", message);
  };
  auto next = [&]() -> std::string_view {
    if (at >= lines.size()) fail("unexpected end of the state (truncated?)");
    return lines[at++];
  };
  auto field = [&](std::string_view line, std::string_view name) -> std::string_view {
    if (line.substr(0, name.size() + 1) != std::string(name) + " ")
      fail("expected '" + std::string(name) + " ...'");
    return line.substr(name.size() + 1);
  };
  auto integer = [&](std::string_view s) -> std::int64_t {
    std::int64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail("bad integer '" + std::string(s) + "'");
    return v;
  };
  auto split = [](std::string_view s) {
    std::vector<std::string_view> parts;
    for (std::size_t pos = 0; pos <= s.size();) {
      std::size_t end = s.find(' ', pos);
      if (end == std::string_view::npos) end = s.size();
      if (end > pos) parts.push_back(s.substr(pos, end - pos));
      pos = end + 1;
    }
    return parts;
  };
  auto individual = [&](std::string_view line) {
    const std::size_t a = line.find(' ');
    const std::size_t b = a == std::string_view::npos ? a : line.find(' ', a + 1);
    if (b == std::string_view::npos) fail("expected 'FITNESS EVALUATED (ROOT ...)'");
    Individual ind;
    if (!ParseHex(line.substr(0, a), &ind.fitness)) fail("bad fitness");
    const std::string_view flag = line.substr(a + 1, b - a - 1);
    if (flag != "0" && flag != "1") fail("bad evaluated flag");
    ind.evaluated = flag == "1";
    try {
      Individual parsed = ParseSexpr(line.substr(b + 1), *primitives_, source);
      ind.trees = std::move(parsed.trees);
    } catch (const InputError& e) {
      fail("bad individual: " + e.message());
    }
    return ind;
  };

  if (next() != kStateMagic)
    fail("not an evoball GP state (expected '" + std::string(kStateMagic) + "')");
  if (field(next(), "params") != ParamsSignature())
    fail("the state comes from other GP parameters than this configuration's");
  if (field(next(), "primitives") != primitives_->Signature())
    fail("the state comes from another GP language (primitive set) than this configuration's");
  // the seed is unsigned 64-bit (island seeds use the whole range), so parse it as such.
  const std::string_view seed_text = field(next(), "seed");
  std::uint64_t saved_seed = 0;
  const auto seed_parse =
      std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), saved_seed);
  if (seed_parse.ec != std::errc() || seed_parse.ptr != seed_text.data() + seed_text.size())
    fail("bad seed '" + std::string(seed_text) + "'");
  if (saved_seed != seed_) fail("the state was made with another seed");
  const int generation = static_cast<int>(integer(field(next(), "generation")));
  if (generation < 0) fail("bad generation");
  const std::int64_t evaluations = integer(field(next(), "evaluations"));
  const std::int64_t num_stats = integer(field(next(), "stats"));
  if (num_stats != generation + 1) fail("expected one stats line per generation");
  std::vector<GenerationStats> stats;
  for (std::int64_t i = 0; i < num_stats; ++i) {
    const auto parts = split(next());
    GenerationStats s;
    if (parts.size() != 9) fail("a stats line has 9 fields");
    s.generation = static_cast<int>(integer(parts[0]));
    double* doubles[] = {&s.best, &s.mean, &s.median, &s.worst, &s.mean_size, &s.mean_depth};
    for (int k = 0; k < 6; ++k)
      if (!ParseHex(parts[1 + k], doubles[k])) fail("bad number in a stats line");
    s.evaluations = integer(parts[7]);
    if (!ParseHex(parts[8], &s.seconds)) fail("bad number in a stats line");
    stats.push_back(s);
  }
  Individual best = individual(field(next(), "best"));
  std::vector<std::vector<Individual>> islands(num_islands());
  for (int i = 0; i < num_islands(); ++i) {
    const auto parts = split(field(next(), "island"));
    if (parts.size() != 2 || integer(parts[0]) != i || integer(parts[1]) != params_.population)
      fail("expected 'island " + std::to_string(i) + " " + std::to_string(params_.population) +
           "'");
    for (int k = 0; k < params_.population; ++k) islands[i].push_back(individual(next()));
  }
  if (next() != "end") fail("expected 'end'");
  generation_ = generation;
  evaluations_ = evaluations;
  stats_ = std::move(stats);
  best_ = std::move(best);
  islands_ = std::move(islands);
}

}  // namespace evoball::gp
