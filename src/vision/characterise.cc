#include "vision/characterise.h"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/statistics.h"
#include "world/visibility.h"

namespace evoball::vision {
namespace {

using world::SensorFactor;

// What the characterisation needs per test image.
struct Sample {
  world::CameraView view;
  double response = 0.0;  // 1/0 correct (detector) or the reading (position)
  int output = 0;         // position: index of the discrete reading
};

int BinOf(const std::vector<double>& edges, double v) {
  const int n = static_cast<int>(edges.size()) - 1;
  int b = static_cast<int>(std::upper_bound(edges.begin(), edges.end(), v) - edges.begin()) - 1;
  return std::clamp(b, 0, n - 1);
}

int OutputIndex(const Sensor& s, double raw) {
  if (std::isnan(raw)) raw = 0.0;
  return static_cast<int>(std::upper_bound(s.position_edges.begin(), s.position_edges.end(), raw) -
                          s.position_edges.begin());
}

}  // namespace

std::vector<SensorFactor> CandidateFactors(int image_class) {
  constexpr std::array<SensorFactor, 4> kBall{
      SensorFactor::kBallWidthDeg, SensorFactor::kBallDistanceM, SensorFactor::kBallAngleDeg,
      SensorFactor::kBallVisibleFraction};
  constexpr std::array<SensorFactor, 3> kGoal{
      SensorFactor::kGoalWidthDeg, SensorFactor::kGoalDistanceM, SensorFactor::kGoalAngleDeg};
  const world::ImageClassParts parts = world::ImageClassPartsOf(image_class);
  std::vector<SensorFactor> f;
  f.reserve(kBall.size() + kGoal.size());
  if (parts.ball != world::EdgeState::kNone)
    for (SensorFactor x : kBall) f.push_back(x);
  if (parts.goal != world::EdgeState::kNone)
    for (SensorFactor x : kGoal) f.push_back(x);
  return f;
}

std::vector<double> BucketEdges(std::vector<double> values, int bins, int min_bucket) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  std::vector<double> edges;
  if (n == 0) return edges;
  const int k = std::max(1, std::min(bins, static_cast<int>(n) / std::max(min_bucket, 1)));
  edges.push_back(values.front());
  std::size_t start = 0;
  for (int b = 1; b < k; ++b) {
    std::size_t cut = n * static_cast<std::size_t>(b) / static_cast<std::size_t>(k);
    while (cut < n && cut > 0 && values[cut] == values[cut - 1]) ++cut;
    if (cut >= n || cut - start < static_cast<std::size_t>(min_bucket) ||
        n - cut < static_cast<std::size_t>(min_bucket))
      continue;
    const double edge = 0.5 * (values[cut - 1] + values[cut]);
    if (edge > edges.back()) {
      edges.push_back(edge);
      start = cut;
    }
  }
  if (values.back() > edges.back()) edges.push_back(values.back());
  return edges;
}

Characterisation Characterise(const Sensor& sensor, const Dataset& dataset,
                              const CharacteriseOptions& options) {
  const Split* split = dataset.FindSplit(options.split);
  if (split == nullptr || split->indices.empty())
    throw InputError("", 0, "split", fmt::format("no images in split '{}'", options.split));
  const int res = dataset.ResolutionIndex(sensor.pixels());
  if (res < 0)
    throw InputError("", 0, "pixels",
                     fmt::format("the dataset has no {}-pixel images", sensor.pixels()));
  const world::WorldParams world;
  const int num_classes = world::NumImageClasses();
  const bool detector = IsDetector(sensor.kind);
  const int width = detector ? 1 : static_cast<int>(sensor.position_values.size());

  std::vector<std::vector<Sample>> by_class(static_cast<std::size_t>(num_classes));
  std::array<int, kNumCategories> per_category{};
  std::vector<double> raw_all, target_all;
  int correct_all = 0;
  for (int i : split->indices) {
    const ImageRecord& r = dataset.records[static_cast<std::size_t>(i)];
    ++per_category[static_cast<std::size_t>(r.category)];
    Sample s;
    s.view = world::ComputeView(world, r.scene.robot, r.scene.has_ball ? &r.scene.ball : nullptr);
    const double raw = sensor.Raw(dataset.Image(res, i));
    if (detector) {
      const bool truth = sensor.kind == SensorKind::kBallDetector ? world::BallPresent(s.view)
                                                                  : world::GoalPresent(s.view);
      s.response = (raw > 0.0) == truth ? 1.0 : 0.0;
      correct_all += static_cast<int>(s.response);
    } else {
      s.output = OutputIndex(sensor, raw);
      s.response = sensor.position_values[static_cast<std::size_t>(s.output)];
      if (r.ball_present && !r.goal_present) {
        raw_all.push_back(std::isnan(raw) ? 0.0 : raw);
        target_all.push_back(r.ball_position);
      }
    }
    by_class[static_cast<std::size_t>(s.view.image_class)].push_back(s);
  }
  for (int k = 0; k < kNumCategories; ++k)
    if (per_category[static_cast<std::size_t>(k)] == 0)
      throw InputError("", 0, "split",
                       fmt::format("no {} images in split '{}': that category never occurs",
                                   CategoryName(static_cast<Category>(k)), options.split));

  Characterisation c;
  c.kind = sensor.kind;
  c.images = static_cast<int>(split->indices.size());
  c.overall = detector ? static_cast<double>(correct_all) / c.images
                       : std::abs(SpearmanRho(raw_all, target_all));

  // Fallbacks for unobserved classes: the mean (or distribution) over observed classes with the
  // same ball / goal presence, else over everything.
  auto presence = [](int cls) {
    const world::ImageClassParts p = world::ImageClassPartsOf(cls);
    return (p.ball != world::EdgeState::kNone ? 1 : 0) +
           (p.goal != world::EdgeState::kNone ? 2 : 0);
  };
  std::array<std::vector<double>, 5> pooled;  // [presence] and [4] = everything
  std::array<int, 5> pooled_n{};
  for (auto& v : pooled) v.assign(static_cast<std::size_t>(width), 0.0);
  for (int cls = 0; cls < num_classes; ++cls)
    for (const Sample& s : by_class[static_cast<std::size_t>(cls)])
      for (int slot : {presence(cls), 4}) {
        ++pooled_n[static_cast<std::size_t>(slot)];
        if (detector)
          pooled[static_cast<std::size_t>(slot)][0] += s.response;
        else
          pooled[static_cast<std::size_t>(slot)][static_cast<std::size_t>(s.output)] += 1.0;
      }

  c.detector.classes.resize(static_cast<std::size_t>(num_classes));
  c.position.classes.resize(static_cast<std::size_t>(num_classes));
  c.position.outputs = sensor.position_values;
  for (int cls = 0; cls < num_classes; ++cls) {
    const std::vector<Sample>& samples = by_class[static_cast<std::size_t>(cls)];
    ClassAnalysis a;
    a.image_class = cls;
    a.images = static_cast<int>(samples.size());
    a.observed = !samples.empty();
    world::SensorTable table;
    if (!a.observed) {
      const int slot = pooled_n[static_cast<std::size_t>(presence(cls))] > 0 ? presence(cls) : 4;
      const double n = std::max(pooled_n[static_cast<std::size_t>(slot)], 1);
      for (double v : pooled[static_cast<std::size_t>(slot)]) table.values.push_back(v / n);
      if (!detector && pooled_n[static_cast<std::size_t>(slot)] == 0)
        table.values.assign(static_cast<std::size_t>(width), 1.0 / width);
      (detector ? c.detector.classes : c.position.classes)[static_cast<std::size_t>(cls)] = table;
      c.classes.push_back(a);
      continue;
    }
    for (const Sample& s : samples) a.mean += s.response;
    a.mean /= a.images;
    // One-way ANOVA of the response over buckets of each candidate factor.
    for (SensorFactor f : CandidateFactors(cls)) {
      FactorTest t;
      t.factor = f;
      std::vector<double> values;
      for (const Sample& s : samples) values.push_back(world::SensorFactorValue(s.view, f));
      t.edges = BucketEdges(values, options.bins, options.min_bucket);
      if (t.edges.size() < 3) {  // fewer than two buckets: nothing to test
        a.tests.push_back(t);
        continue;
      }
      const int nb = static_cast<int>(t.edges.size()) - 1;
      std::vector<int> group;
      std::vector<double> response;
      t.counts.assign(static_cast<std::size_t>(nb), 0);
      t.means.assign(static_cast<std::size_t>(nb), 0.0);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const int b = BinOf(t.edges, values[k]);
        group.push_back(b);
        response.push_back(samples[k].response);
        ++t.counts[static_cast<std::size_t>(b)];
        t.means[static_cast<std::size_t>(b)] += samples[k].response;
      }
      for (int b = 0; b < nb; ++b)
        if (t.counts[static_cast<std::size_t>(b)] > 0)
          t.means[static_cast<std::size_t>(b)] /= t.counts[static_cast<std::size_t>(b)];
      const AnovaResult r = OneWayAnova(response, group, nb);
      t.f = r.f;
      t.p = r.p;
      t.significant = r.Significant(options.alpha);
      a.tests.push_back(t);
    }
    // The table's axes: the most significant factors (smallest p, then largest F).
    std::vector<const FactorTest*> sig;
    for (const FactorTest& t : a.tests)
      if (t.significant) sig.push_back(&t);
    std::stable_sort(sig.begin(), sig.end(), [](const FactorTest* x, const FactorTest* y) {
      return x->p < y->p || (x->p == y->p && x->f > y->f);
    });
    // A second axis strongly rank-correlated with the first (ball width and distance, say)
    // would leave most cells empty: it is skipped for the next significant factor.
    auto values_of = [&samples](SensorFactor f) {
      std::vector<double> v;
      for (const Sample& s : samples) v.push_back(world::SensorFactorValue(s.view, f));
      return v;
    };
    for (const FactorTest* t : sig) {
      if (static_cast<int>(a.factors.size()) >= options.max_dims) break;
      if (!a.factors.empty() &&
          std::abs(SpearmanRho(values_of(a.factors[0]), values_of(t->factor))) >
              options.max_axis_correlation)
        continue;
      a.factors.push_back(t->factor);
      table.axes.push_back({t->factor, t->edges});
    }
    // Cells: mean response (or output distribution) of the images falling in each; cells with
    // too few images take the class value.
    const int cells = table.NumCells();
    std::vector<double> sum(static_cast<std::size_t>(cells * width), 0.0);
    std::vector<int> count(static_cast<std::size_t>(cells), 0);
    std::vector<double> class_value(static_cast<std::size_t>(width), 0.0);
    for (const Sample& s : samples) {
      int cell = 0;
      for (const world::TableAxis& axis : table.axes)
        cell = cell * axis.NumBins() + axis.Bin(world::SensorFactorValue(s.view, axis.factor));
      ++count[static_cast<std::size_t>(cell)];
      const std::size_t k = detector ? 0 : static_cast<std::size_t>(s.output);
      sum[static_cast<std::size_t>(cell * width) + k] += detector ? s.response : 1.0;
      class_value[k] += detector ? s.response : 1.0;
    }
    for (double& v : class_value) v /= a.images;
    const int min_cell = std::max(1, options.min_bucket / 2);
    for (int cell = 0; cell < cells; ++cell)
      for (int k = 0; k < width; ++k)
        table.values.push_back(count[static_cast<std::size_t>(cell)] >= min_cell
                                   ? sum[static_cast<std::size_t>(cell * width + k)] /
                                         count[static_cast<std::size_t>(cell)]
                                   : class_value[static_cast<std::size_t>(k)]);
    (detector ? c.detector.classes : c.position.classes)[static_cast<std::size_t>(cls)] = table;
    c.classes.push_back(a);
  }
  const std::string problem = detector
                                  ? world::CheckDetector(c.detector, SensorKindName(sensor.kind))
                                  : world::CheckPosition(c.position);
  EVOBALL_CHECK(problem.empty(), "characterisation table inconsistent: " + problem);
  return c;
}

std::string AnalysisCsv(const Characterisation& c) {
  std::string s = "class,name,images,mean,factor,buckets,f,p,significant,chosen\n";
  for (const ClassAnalysis& a : c.classes) {
    const std::string name(world::ImageClassName(a.image_class));
    s += fmt::format("{},\"{}\",{},{},,,,,,\n", a.image_class, name, a.images, a.mean);
    for (const FactorTest& t : a.tests) {
      const bool chosen =
          std::find(a.factors.begin(), a.factors.end(), t.factor) != a.factors.end();
      s += fmt::format("{},\"{}\",{},{},{},{},{},{},{},{}\n", a.image_class, name, a.images, a.mean,
                       world::SensorFactorName(t.factor),
                       t.edges.size() > 1 ? t.edges.size() - 1 : 0, t.f, t.p, t.significant ? 1 : 0,
                       chosen ? 1 : 0);
    }
  }
  return s;
}

}  // namespace evoball::vision
