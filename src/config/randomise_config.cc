// The `randomise:` block: parsing, validation against the lut and bullet field lists, and the
// per-trial draws.

#include "config/randomise_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "config/archive.h"
#include "config/bullet_config.h"
#include "config/lut_config.h"
#include "core/hash.h"
#include "core/rng.h"

namespace evoball::config {
namespace {

/// What a field probe found at its path.
enum class Found : std::uint8_t { kNone, kNumeric, kOther };

/// Walks a Serialize field list looking for one dotted path; optionally sets it.
class FieldProbe {
 public:
  FieldProbe(std::string_view path, const double* value) : path_(path), value_(value) {}

  template <class T>
  void Field(std::string_view key, T* field, const Check& check = {}) {
    if (key != path_) return;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      found_ = Found::kNumeric;
      check_ = check;
      if (value_ != nullptr) {
        if constexpr (std::is_integral_v<T>)
          *field = static_cast<T>(std::llround(*value_));
        else
          *field = static_cast<T>(*value_);
      }
    } else {
      found_ = Found::kOther;
    }
  }
  template <class E>
  void Enum(std::string_view key, E*, std::initializer_list<std::pair<const char*, E>>) {
    if (key == path_) found_ = Found::kOther;
  }
  template <class S>
  void Section(std::string_view key, S* value) {
    if (path_ == key) {
      found_ = Found::kOther;
      return;
    }
    if (path_.size() <= key.size() || path_.substr(0, key.size()) != key ||
        path_[key.size()] != '.')
      return;
    FieldProbe child(path_.substr(key.size() + 1), value_);
    Serialize(&child, value);
    found_ = child.found_;
    check_ = child.check_;
  }
  void Require(bool, std::string_view, const std::string&) {}

  Found found() const { return found_; }         ///< what is at the path
  const Check& check() const { return check_; }  ///< the field's own range check

 private:
  std::string_view path_;
  const double* value_;
  Found found_ = Found::kNone;
  Check check_;
};

/// The section ("lut" or "bullet") and the path inside it of a dotted key; empty when neither.
std::pair<std::string_view, std::string_view> SplitKey(std::string_view key) {
  for (std::string_view section : {std::string_view("lut"), std::string_view("bullet")})
    if (key.size() > section.size() + 1 && key.substr(0, section.size()) == section &&
        key[section.size()] == '.')
      return {section, key.substr(section.size() + 1)};
  return {{}, {}};
}

/// Sets the key in whichever params it belongs to (value may be null: only look); returns what
/// was found and the field's check.
Found Probe(std::string_view key, const double* value, sim::LutParams* lut,
            sim::BulletParams* bullet, Check* check) {
  const auto [section, path] = SplitKey(key);
  FieldProbe probe(path, value);
  if (section == "lut" && lut != nullptr) Serialize(&probe, lut);
  if (section == "bullet" && bullet != nullptr) Serialize(&probe, bullet);
  if (check != nullptr) *check = probe.check();
  return probe.found();
}

RandomisedKey ReadEntry(ConfigReader& entry) {
  RandomisedKey k;
  entry.ReadRequired("key", &k.key);
  Fnv1a h;
  h.Add(std::string_view(k.key));
  k.stream = h.value();
  std::string distribution;
  entry.ReadRequired("distribution", &distribution);
  if (distribution == "uniform") {
    k.distribution = Distribution::kUniform;
    entry.ReadRequired("from", &k.from);
    entry.ReadRequired("to", &k.to);
    entry.Require(k.to > k.from, "to", fmt::format("must be > from ({}), got {}", k.from, k.to));
  } else if (distribution == "normal") {
    k.distribution = Distribution::kNormal;
    entry.ReadRequired("mean", &k.mean);
    entry.ReadRequired("sd", &k.sd);
    entry.Require(k.sd > 0.0, "sd", fmt::format("must be > 0, got {}", k.sd));
    entry.ReadRequired("min", &k.min);
    entry.ReadRequired("max", &k.max);
    entry.Require(k.max > k.min, "max", fmt::format("must be > min ({}), got {}", k.min, k.max));
    entry.Require(
        k.mean >= k.min && k.mean <= k.max, "mean",
        fmt::format("must be within [min, max] = [{}, {}], got {}", k.min, k.max, k.mean));
  } else {
    entry.Fail(
        "distribution",
        fmt::format("unknown distribution '{}' (expected one of: uniform, normal)", distribution));
  }
  entry.Finish();
  return k;
}

}  // namespace

std::string RandomisedKey::Describe() const {
  if (distribution == Distribution::kUniform)
    return fmt::format("{} ~ uniform({}, {})", key, from, to);
  return fmt::format("{} ~ normal({}, {}) in [{}, {}]", key, mean, sd, min, max);
}

std::vector<std::string> RandomiseSpec::Describe() const {
  std::vector<std::string> out;
  for (const RandomisedKey& k : keys) out.push_back(k.Describe());
  return out;
}

double RandomiseSpec::Draw(std::size_t i, std::uint64_t trial_seed) const {
  const RandomisedKey& k = keys[i];
  Rng rng = Rng::Derive(trial_seed, {kRandomiseStream, k.stream});
  if (k.distribution == Distribution::kUniform) return rng.Uniform(k.from, k.to);
  // truncated normal by redrawing; the bounds hold the mean, so 1000 misses in a row cannot
  // happen for any sd the reader accepts except by a vanishing chance, when the mean is used.
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double v = k.mean + k.sd * rng.Normal();
    if (v >= k.min && v <= k.max) return v;
  }
  return k.mean;
}

void RandomiseSpec::Apply(std::uint64_t trial_seed, sim::LutParams* lut,
                          sim::BulletParams* bullet) const {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double v = Draw(i, trial_seed);
    Probe(keys[i].key, &v, lut, bullet, nullptr);
  }
}

RandomiseSpec ReadRandomise(ConfigReader& root, const sim::LutParams& lut,
                            const sim::BulletParams& bullet) {
  RandomiseSpec spec;
  for (ConfigReader& entry : root.ChildList("randomise")) {
    RandomisedKey k = ReadEntry(entry);
    const std::string& key = k.key;
    if (SplitKey(key).first.empty())
      entry.Fail("key", fmt::format("'{}': only numeric keys of the lut: and bullet: sections can "
                                    "be randomised (e.g. bullet.ball_rolling_resistance, "
                                    "lut.wheel_left_gain)",
                                    key));
    sim::LutParams l = lut;
    sim::BulletParams b = bullet;
    Check check;
    const Found found = Probe(key, nullptr, &l, &b, &check);
    if (found == Found::kNone) entry.Fail("key", fmt::format("unknown key '{}'", key));
    if (found == Found::kOther)
      entry.Fail("key", fmt::format("'{}' is not numeric (switches, names, lists and sections "
                                    "cannot be randomised)",
                                    key));
    for (const RandomisedKey& other : spec.keys)
      if (other.key == key) entry.Fail("key", fmt::format("'{}' is randomised twice", key));
    // every value a draw can take must be one the key accepts.
    for (const double v : {k.Lowest(), k.Highest()}) {
      sim::LutParams lv = lut;
      sim::BulletParams bv = bullet;
      Probe(key, &v, &lv, &bv, nullptr);
      std::string why;
      if (!check.empty() && !check.Accepts(v)) why = check.Message(fmt::format("{}", v));
      // an integer key is set to the rounded draw: check what the params would hold.
      if (why.empty())
        why = SplitKey(key).first == "bullet" ? FirstRangeProblem(bv).second
                                              : FirstRangeProblem(lv).second;
      if (!why.empty())
        entry.Fail(
            k.distribution == Distribution::kUniform ? (v == k.from ? "from" : "to")
                                                     : (v == k.min ? "min" : "max"),
            fmt::format("draws of '{}' can reach {}, outside the key's range: {}", key, v, why));
    }
    spec.keys.push_back(std::move(k));
  }
  return spec;
}

std::vector<std::string> DescribeRandomise(const ConfigReader& root) {
  if (!root.Has("randomise")) return {};
  ConfigReader copy = root;
  RandomiseSpec spec;
  for (ConfigReader& entry : copy.ChildList("randomise")) spec.keys.push_back(ReadEntry(entry));
  return spec.Describe();
}

}  // namespace evoball::config
