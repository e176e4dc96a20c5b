// Option declarations: strict reading of values, ranges, conditions, what results record and
// how a run is described, on a small options struct of the test's own.

#include "options/option_set.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "util/error.hpp"

namespace mvreid {
namespace {

enum class Shape { Round, Square };

struct Inner {
  double width = 2.5;
};

struct Sample {
  bool fast = false;
  bool pairs = true;
  int count = 3;
  Shape shape = Shape::Round;
  std::optional<double> overlap;
  std::vector<double> scales = {1.0};
  std::string model;
  Inner inner;
};

std::string_view shapeName(Shape s) { return s == Shape::Round ? "round" : "square"; }
Shape shapeFromName(const std::string& name, const std::string& field) {
  if (name == "round") return Shape::Round;
  if (name == "square") return Shape::Square;
  throw Error("", "", field, "expected round or square but got \"" + name + "\"");
}

OptionInfo info(std::string name, OptionKind kind) {
  OptionInfo o;
  o.name = std::move(name);
  o.kind = kind;
  o.resultsSection = "sample";
  return o;
}

OptionSet<Sample> sampleSet() {
  OptionSet<Sample> s;
  OptionInfo shape = info("shape", OptionKind::Choice);
  shape.choices = {{"round", "Round"}, {"square", "Square"}};
  shape.describe = "%1";
  shape.describeDefault = true;
  s.addChoice(shape, [](auto& o) -> auto& { return o.shape; }, shapeName, shapeFromName);
  OptionInfo fast = info("fast", OptionKind::Flag);
  fast.describe = "+fast";
  s.add(fast, [](auto& o) -> auto& { return o.fast; });
  OptionInfo count = info("count", OptionKind::Integer);
  count.minimum = 1;
  count.maximum = 10;
  count.describe = "count=%1";
  count.appliesWhen = {{"shape", {"square"}}};
  s.add(count, [](auto& o) -> auto& { return o.count; });
  OptionInfo pairs = info("pairs", OptionKind::Flag);
  pairs.describe = "no pairs";
  pairs.resultsSection.clear();
  s.add(pairs, [](auto& o) -> auto& { return o.pairs; });
  OptionInfo overlap = info("overlap", OptionKind::Number);
  overlap.unsetText = "off";
  overlap.minimum = 0.01;
  overlap.maximum = 1;
  overlap.describe = "overlap %1";
  overlap.describeUnset = "no overlap";
  s.add(overlap, [](auto& o) -> auto& { return o.overlap; });
  OptionInfo width = info("width", OptionKind::Number);
  width.describe = "%1x%{count}";
  width.describeDefault = true;
  s.add(width, [](auto& o) -> auto& { return o.inner.width; });
  s.add(info("scales", OptionKind::Numbers), [](auto& o) -> auto& { return o.scales; });
  s.add(info("model", OptionKind::Path), [](auto& o) -> auto& { return o.model; });
  return s;
}

TEST(OptionSet, DefaultsAreTheStructsOwn) {
  const OptionSet<Sample> s = sampleSet();
  EXPECT_EQ(s.find("count")->defaultValue, OptionValue(3LL));
  EXPECT_EQ(s.find("pairs")->defaultValue, OptionValue(true));
  EXPECT_EQ(s.find("shape")->defaultValue, OptionValue(std::string("round")));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(s.find("overlap")->defaultValue));
  EXPECT_TRUE(onByDefault(*s.find("pairs")));
  EXPECT_FALSE(onByDefault(*s.find("fast")));
}

TEST(OptionSet, ValuesReadStrictly) {
  const OptionSet<Sample> s = sampleSet();
  const OptionInfo& count = *s.find("count");
  const OptionInfo& width = *s.find("width");
  EXPECT_EQ(parseOptionValue(count, "7"), OptionValue(7LL));
  EXPECT_EQ(parseOptionValue(width, " 3.25 "), OptionValue(3.25));
  // Trailing garbage, fractions of whole numbers, overflow, non-finite numbers.
  for (const char* bad : {"3O5", "1.5", "", "99999999999999999999", "7 8"})
    EXPECT_THROW(parseOptionValue(count, bad), Error) << bad;
  for (const char* bad : {"3O5.2", "inf", "nan", "1e999", "", "1,5"}) EXPECT_THROW(parseOptionValue(width, bad), Error) << bad;
  try {
    parseOptionValue(count, "3O5");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "count");
    EXPECT_EQ(e.reason(), "expected a whole number but got \"3O5\"");
  }
  EXPECT_EQ(parseOptionValue(*s.find("scales"), "1, 1.5,2"), OptionValue(std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_THROW(parseOptionValue(*s.find("scales"), "1,,2"), Error);
  EXPECT_EQ(parseOptionValue(*s.find("fast"), "yes"), OptionValue(true));
  EXPECT_THROW(parseOptionValue(*s.find("fast"), "maybe"), Error);
  // Only an option that may be unset reads "" as unset.
  EXPECT_TRUE(std::holds_alternative<std::monostate>(parseOptionValue(*s.find("overlap"), "")));
}

TEST(OptionSet, RangesAndKindsAreChecked) {
  const OptionSet<Sample> s = sampleSet();
  Sample t;
  EXPECT_NO_THROW(s.check(t));
  t.count = 11;
  try {
    s.check(t);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "count");
    EXPECT_EQ(e.reason(), "expected 1 to 10 but got 11");
  }
  t.count = 3;
  t.overlap = 0.0;
  EXPECT_THROW(s.check(t), Error);
  t.overlap = 1.0;
  EXPECT_NO_THROW(s.check(t));
  EXPECT_THROW(checkOptionValue(*s.find("count"), OptionValue(std::string("3"))), Error);  // another kind
  EXPECT_THROW(checkOptionValue(*s.find("count"), OptionValue()), Error);                // not unset-able
  EXPECT_THROW(checkOptionValue(*s.find("shape"), OptionValue(std::string("oval"))), Error);
}

TEST(OptionSet, ApplyWritesTheNamedOptionsOnly) {
  const OptionSet<Sample> s = sampleSet();
  Sample t;
  s.apply(t, {{"count", 5LL}, {"overlap", 0.5}, {"width", 4LL}, {"shape", std::string("square")}});
  EXPECT_EQ(t.count, 5);
  EXPECT_EQ(t.overlap, 0.5);
  EXPECT_EQ(t.inner.width, 4.0);  // a whole number where a number goes
  EXPECT_EQ(t.shape, Shape::Square);
  EXPECT_EQ(t.scales, std::vector<double>{1.0});
  s.apply(t, {{"overlap", OptionValue()}});
  EXPECT_FALSE(t.overlap);
  EXPECT_THROW(s.apply(t, {{"shape", std::string("oval")}}), Error);  // the enumeration's own words
  EXPECT_THROW(s.apply(t, {{"count", std::string("5")}}), Error);
}

TEST(OptionSet, ConditionsDecideWhatApplies) {
  const OptionSet<Sample> s = sampleSet();
  Sample t;
  EXPECT_FALSE(optionApplies(*s.find("count"), s.values(t)));
  t.shape = Shape::Square;
  EXPECT_TRUE(optionApplies(*s.find("count"), s.values(t)));
}

TEST(OptionSet, ResultsRecordWhatAppliesAndReadBack) {
  const OptionSet<Sample> s = sampleSet();
  Sample t;
  t.overlap = 0.2;
  const Json recorded = s.recorded(t);
  EXPECT_EQ(recorded["sample"]["overlap"], 0.2);
  EXPECT_FALSE(recorded["sample"].contains("count"));  // does not apply to a round shape
  EXPECT_FALSE(recorded["sample"].contains("pairs"));  // not recorded
  EXPECT_EQ(recorded["sample"]["scales"], Json::array({1.0}));
  Sample back;
  back.count = 9;
  s.applyRecorded(back, recorded, "r.json");
  EXPECT_EQ(back.overlap, 0.2);
  EXPECT_EQ(back.count, 9);  // not recorded: kept
  const Json bad = {{"sample", {{"width", "wide"}}}};
  try {
    s.applyRecorded(back, bad, "r.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "r.json");
    EXPECT_EQ(e.item(), "sample");
    EXPECT_EQ(e.field(), "width");
  }
}

TEST(OptionSet, DescriptionShowsWhatDiffersFromTheDefault) {
  const OptionSet<Sample> s = sampleSet();
  Sample t;
  EXPECT_EQ(s.describe(t), "round no overlap 2.5x3");
  t.fast = true;
  t.pairs = false;
  t.shape = Shape::Square;
  t.count = 4;
  t.overlap = 0.25;
  EXPECT_EQ(s.describe(t), "square+fast count=4 no pairs overlap 0.25 2.5x4");
}

TEST(OptionSet, AnOptionIsDeclaredOnce) {
  OptionSet<Sample> s = sampleSet();
  EXPECT_THROW(s.add(info("count", OptionKind::Integer), [](auto& o) -> auto& { return o.count; }), Error);
}

TEST(OptionSet, IncludedOptionsApplyOnTheirPart) {
  struct Outer {
    bool on = false;
    Sample sample;
  };
  OptionSet<Outer> outer;
  OptionInfo on = info("on", OptionKind::Flag);
  outer.add(on, [](auto& o) -> auto& { return o.on; });
  outer.include(sampleSet(), [](auto& o) -> auto& { return o.sample; }, {{"on", {"true"}}});
  Outer t;
  outer.apply(t, {{"count", 8LL}});
  EXPECT_EQ(t.sample.count, 8);
  EXPECT_FALSE(optionApplies(*outer.find("width"), outer.values(t)));
  t.on = true;
  EXPECT_TRUE(optionApplies(*outer.find("width"), outer.values(t)));
  EXPECT_FALSE(optionApplies(*outer.find("count"), outer.values(t)));  // and its own condition
}

}  // namespace
}  // namespace mvreid
