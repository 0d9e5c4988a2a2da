#include "config/config_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace evoball::config {
namespace {

TEST(ConfigReaderTest, ReadsValuesAndKeepsDefaults) {
  auto r = ConfigReader::FromString("a: 3\nb: 0.5\nc: [1, 2]\nsub:\n  s: hello\n", "t.yaml");
  int a = 0, missing = 7;
  double b = 0;
  std::vector<int> c;
  r.Read("a", &a);
  r.Read("b", &b);
  r.Read("c", &c);
  r.Read("missing", &missing);
  auto sub = r.Child("sub");
  std::string s;
  sub.Read("s", &s);
  sub.Finish();
  r.Finish();
  EXPECT_EQ(a, 3);
  EXPECT_EQ(b, 0.5);
  EXPECT_EQ(c, (std::vector<int>{1, 2}));
  EXPECT_EQ(missing, 7);
  EXPECT_EQ(s, "hello");
}

TEST(ConfigReaderTest, UnknownKeyNamesFileLineAndKey) {
  auto r = ConfigReader::FromString("a: 3\ngp:\n  populaton: 30\n", "t.yaml");
  int a = 0;
  r.Read("a", &a);
  auto gp = r.Child("gp");
  int population = 0;
  gp.Read("population", &population);
  try {
    gp.Finish();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "gp.populaton");
    EXPECT_NE(std::string(e.what()).find("population"), std::string::npos);
  }
}

TEST(ConfigReaderTest, WrongTypeIsAnInputError) {
  auto r = ConfigReader::FromString("a: three\n", "t.yaml");
  int a = 0;
  try {
    r.Read("a", &a);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.key(), "a");
  }
  std::uint64_t u = 0;
  auto neg = ConfigReader::FromString("u: -1\n", "t.yaml");
  EXPECT_THROW(neg.Read("u", &u), InputError);
}

TEST(ConfigReaderTest, RangeChecksNameLineKeyAndValue) {
  auto r = ConfigReader::FromString("p: 0.5\nz: 0\nn: -0.25\nf: 1.5\n", "t.yaml");
  double p = 0.0, z = 1.0, n = 0.0, f = 0.0, absent = 7.0;
  r.ReadPositive("p", &p);
  EXPECT_EQ(p, 0.5);
  r.ReadNonNegative("z", &z);
  EXPECT_EQ(z, 0.0);
  r.ReadPositive("absent", &absent);  // absent keeps the default, which is checked too
  EXPECT_EQ(absent, 7.0);
  const auto message = [](auto&& read) -> std::string {
    try {
      read();
    } catch (const InputError& e) {
      return std::to_string(e.line()) + " " + e.key() + ": " + e.message();
    }
    return "no error";
  };
  EXPECT_EQ(message([&] { r.ReadPositive("z", &z); }), "2 z: must be > 0, got 0");
  EXPECT_EQ(message([&] { r.ReadNonNegative("n", &n); }), "3 n: must be >= 0, got -0.25");
  EXPECT_EQ(message([&] { r.ReadInRange("f", &f, 0.0, 1.0); }), "4 f: must be in [0, 1], got 1.5");
  r.ReadInRange("p", &p, 0.0, 1.0);
  EXPECT_EQ(p, 0.5);
}

TEST(ConfigReaderTest, ANulByteIsRefusedAtItsLine) {
  // was "malformed YAML: unknown escape character: h" (yaml-cpp stops a scalar at the NUL)
  try {
    ConfigReader::FromString(std::string("seed: 1\ntask: ball_\0homing\n", 27), "n.yaml");
    ADD_FAILURE() << "accepted a NUL byte";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "n.yaml:2: contains a NUL byte: a config is YAML text");
  }
}

TEST(ConfigReaderTest, MalformedYamlNamesLine) {
  try {
    ConfigReader::FromString("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(ConfigReaderTest, OverridesCreateAndReplace) {
  auto r = ConfigReader::FromString("gp:\n  population: 30\n", "t.yaml");
  r.ApplyOverride("gp.population=50");
  r.ApplyOverride("backend=bullet");
  r.ApplyOverride("task.new.depth=4");
  auto gp = r.Child("gp");
  int p = 0;
  gp.Read("population", &p);
  std::string backend;
  r.Read("backend", &backend);
  int depth = 0;
  r.Child("task").Child("new").Read("depth", &depth);
  EXPECT_EQ(p, 50);
  EXPECT_EQ(backend, "bullet");
  EXPECT_EQ(depth, 4);
  EXPECT_THROW(r.ApplyOverride("novalue"), InputError);
  EXPECT_THROW(r.ApplyOverride("gp.population.x=1"), InputError);
}

}  // namespace
}  // namespace evoball::config
