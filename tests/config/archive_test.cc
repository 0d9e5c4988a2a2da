// The field-list archive (config/archive.h) for optional fields, lists of sections and mappings
// keyed by user-chosen names: read in file order, written back in order, checked per item, and
// errors at the item's key and line.

#include "config/archive.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "config/config_reader.h"
#include "core/error.h"
#include "support/error_text.h"

namespace evoball::config {
namespace {

struct Item {
  int count = 1;
  std::optional<double> scale;
  NamedList<std::string> set;
};

template <class Archive>
void Serialize(Archive* a, Item* item) {
  a->Field("count", &item->count, Check::Positive());
  a->Field("scale", &item->scale, Check::InRange(0.0, 1.0));
  a->Named("set", &item->set);
}

struct Doc {
  std::vector<Item> items;
  NamedList<Item> named;
  NamedList<std::string> labels;
};

std::string NoZ(const std::string& name) {
  return name.find('z') == std::string::npos ? "" : "'" + name + "' has a z";
}

template <class Archive>
void Serialize(Archive* a, Doc* d) {
  a->SectionList("items", &d->items);
  a->Named("named", &d->named, NoZ);
  a->Named("labels", &d->labels);
  a->RequireAt(d->items.size() < 2 || d->items[1].count != d->items[0].count, "items[1].count",
               "repeats items[0].count");
}

Doc Read(const std::string& text) {
  ConfigReader r = ConfigReader::FromString(text, "doc.yaml");
  Doc d;
  ReadSection(r, &d);
  return d;
}

std::string Write(Doc d) {
  WriteArchive a;
  Serialize(&a, &d);
  return a.text();
}

std::string ErrorText(const std::string& text) {
  return InputErrorText([&] { Read(text); });
}

constexpr const char* kDoc =
    "items:\n"
    "  - {count: 2, scale: 0.5}\n"
    "  - count: 3\n"
    "    set: {b.x: 1, a.y: \"p q\"}\n"
    "named:\n"
    "  zeta_is_not_allowed_but: {count: 4}\n";

TEST(ArchiveTest, NamedEntriesAndListItemsReadInFileOrder) {
  const Doc d = Read(
      "items:\n  - {count: 2, scale: 0.5}\n  - count: 3\n    set: {b.x: 1, a.y: \"p q\"}\n"
      "named:\n  second: {count: 5}\n  first: {}\nlabels: {k: v, j: 2}\n");
  ASSERT_EQ(d.items.size(), 2u);
  EXPECT_EQ(d.items[0].count, 2);
  EXPECT_EQ(d.items[0].scale, 0.5);
  EXPECT_FALSE(d.items[1].scale.has_value()) << "absent optional stays empty";
  EXPECT_EQ(d.items[1].set, (NamedList<std::string>{{"b.x", "1"}, {"a.y", "p q"}}))
      << "file order, not sorted";
  ASSERT_EQ(d.named.size(), 2u);
  EXPECT_EQ(d.named[0].first, "second");
  EXPECT_EQ(d.named[0].second.count, 5);
  EXPECT_EQ(d.named[1].first, "first");
  EXPECT_EQ(d.named[1].second.count, 1) << "defaults";
  EXPECT_EQ(d.labels, (NamedList<std::string>{{"k", "v"}, {"j", "2"}}));
}

TEST(ArchiveTest, WrittenTextReadsBackToTheSameFieldsInOrder) {
  Doc d;
  d.items.push_back({2, 0.25, {{"z.key", "a, \"b\""}, {"a.key", "*x"}}});
  d.items.push_back({});
  d.named = {{"b-2", {7, std::nullopt, {}}}, {"a,1", {1, 1.0, {{"k", "v"}}}}};
  d.labels = {{"y", "1"}, {"x", "two words"}};
  const std::string text = Write(d);
  const Doc back = Read(text);
  ASSERT_EQ(back.items.size(), 2u) << text;
  EXPECT_EQ(back.items[0].scale, 0.25);
  EXPECT_EQ(back.items[0].set, d.items[0].set) << text;
  EXPECT_FALSE(back.items[1].scale.has_value()) << "an empty optional is not written";
  ASSERT_EQ(back.named.size(), 2u);
  EXPECT_EQ(back.named[0].first, "b-2");
  EXPECT_EQ(back.named[1].first, "a,1");
  EXPECT_EQ(back.named[1].second.set, d.named[1].second.set);
  EXPECT_EQ(back.labels, d.labels);
  EXPECT_EQ(Write(back), text) << "writing is stable";
  EXPECT_EQ(Write(Doc{}), "items: []\nnamed: {}\nlabels: {}\n");
  EXPECT_EQ(Read(Write(Doc{})).items.size(), 0u);
}

TEST(ArchiveTest, ErrorsNameTheItemsKeyAndLine) {
  EXPECT_NE(ErrorText("items:\n  - {count: 1}\n  - {count: 0}\n")
                .find("doc.yaml:3: key 'items[1].count': must be > 0, got 0"),
            std::string::npos);
  EXPECT_NE(ErrorText("items:\n  - {count: 1}\n  - {count: 2, scal: 1}\n")
                .find("doc.yaml:3: key 'items[1].scal': unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorText("items:\n  - {count: 1, scale: 2}\n")
                .find(":2: key 'items[0].scale': must be in [0, 1], got 2"),
            std::string::npos);
  EXPECT_NE(ErrorText("named:\n  a: {count: 1}\n  b:\n    count: -1\n")
                .find("doc.yaml:4: key 'named.b.count': must be > 0, got -1"),
            std::string::npos);
  EXPECT_NE(ErrorText(kDoc).find("doc.yaml:6: key 'named.zeta_is_not_allowed_but': "
                                 "'zeta_is_not_allowed_but' has a z"),
            std::string::npos)
      << ErrorText(kDoc);
  EXPECT_NE(ErrorText("named:\n  a: {count: 1}\n  a: {count: 2}\n").find("key 'named.a'"),
            std::string::npos)
      << "a repeated name is refused";
  EXPECT_NE(ErrorText("labels: {k: [1, 2]}\n").find("key 'labels.k': expected a string"),
            std::string::npos);
  EXPECT_NE(ErrorText("items:\n  - {count: 2}\n  -\n    count: 2\n")
                .find("doc.yaml:4: key 'items[1].count': repeats items[0].count"),
            std::string::npos)
      << ErrorText("items:\n  - {count: 2}\n  -\n    count: 2\n");
  EXPECT_NE(ErrorText("items: {count: 2}\n").find("key 'items': expected a list"),
            std::string::npos);
}

TEST(ArchiveTest, CheckArchiveNamesItemsAndEntries) {
  Doc d;
  d.items.resize(2);
  d.items[1].scale = 3.0;
  auto [key, problem] = FirstRangeProblem(d);
  EXPECT_EQ(key, "items[1].scale");
  EXPECT_EQ(problem, "must be in [0, 1], got 3");
  d.items[1].scale.reset();
  d.named = {{"n", {0, std::nullopt, {}}}};
  std::tie(key, problem) = FirstRangeProblem(d);
  EXPECT_EQ(key, "named.n.count");
  d.named[0].second.count = 1;
  EXPECT_EQ(FirstRangeProblem(d).first, "");
}

TEST(ArchiveTest, FailAtPathFindsListItems) {
  ConfigReader r = ConfigReader::FromString("a:\n  - {x: 1}\n  -\n    x: 2\n    y: {z: 3}\n", "f");
  auto error = [&](const std::string& path) {
    try {
      FailAtPath(r, path, "bad");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("a[1].x").find("f:4: key 'a[1].x': bad"), std::string::npos) << error("a[1].x");
  EXPECT_NE(error("a[1].y.z").find("f:5: key 'a[1].y.z': bad"), std::string::npos)
      << error("a[1].y.z");
  EXPECT_NE(error("a[0]").find("f:2: key 'a[0]': bad"), std::string::npos) << error("a[0]");
}

}  // namespace
}  // namespace evoball::config
