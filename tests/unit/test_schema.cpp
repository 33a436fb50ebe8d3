#include "kerf/core/schema.hpp"

#include <gtest/gtest.h>

#include "kerf/core/error.hpp"

namespace kerf::schema {
namespace {

Section sample_schema() {
  Section root;
  root.param("title", Type::String).doc_("run title").default_("untitled");
  Section& time = root.record("time", "time stepping");
  time.param("dt", Type::Real).unit_("s").positive().required_().doc_("time step");
  Section& mats = root.named_map("materials", "one entry per material");
  mats.param("friction", Type::Real).unit_("-").non_negative().max_(2.0).default_("0.5");
  mats.param("restitution", Type::Real).unit_("-").min_(0.0).max_(1.0, true);
  mats.param("model", Type::Choice).choices_({"hertz_mindlin", "linear"}).default_("linear");
  Section& walls = root.variant_list("walls", "type", "rigid walls");
  walls.param("name", Type::String);
  walls.variant("plane", "an infinite plane").param("normal", Type::Vec3).required_();
  walls.variant("cylinder").param("radius", Type::Real).unit_("m").positive();
  Section& clumps = root.list("clumps");
  clumps.param("file", Type::Path).required_().doc_("a | separated doc");
  return root;
}

TEST(Schema, BuildersReturnTheDeclaredParts) {
  Section root = sample_schema();
  ASSERT_NE(root.find_param("title"), nullptr);
  EXPECT_EQ(root.find_param("title")->default_value, "untitled");
  const Section* mats = root.find_section("materials");
  ASSERT_NE(mats, nullptr);
  EXPECT_EQ(mats->kind, Section::Kind::NamedMap);
  ASSERT_NE(mats->find_param("friction"), nullptr);
  EXPECT_EQ(*mats->find_param("friction")->min, 0.0);
  EXPECT_FALSE(mats->find_param("friction")->min_exclusive);
  EXPECT_TRUE(mats->find_param("restitution")->max_exclusive);
  const Section* walls = root.find_section("walls");
  ASSERT_NE(walls, nullptr);
  EXPECT_EQ(walls->kind, Section::Kind::List);
  EXPECT_EQ(walls->variant_key, "type");
  ASSERT_EQ(walls->variants.size(), 2u);
  EXPECT_NE(walls->variants.at("plane")->find_param("normal"), nullptr);
  EXPECT_EQ(root.find_param("nonexistent"), nullptr);
  EXPECT_EQ(root.find_section("title"), nullptr);
}

TEST(Schema, FindByDottedPath) {
  Section root = sample_schema();
  ASSERT_NE(root.find_param("time.dt"), nullptr);
  EXPECT_EQ(root.find_param("time.dt")->unit, "s");
  EXPECT_NE(root.find_param("materials.friction"), nullptr);
  EXPECT_EQ(root.find_param("time.nope"), nullptr);
  EXPECT_EQ(root.find_param("nope.dt"), nullptr);
}

TEST(Schema, DuplicateKeysAndMisplacedVariantsAreSchemaBugs) {
  Section root;
  root.param("a", Type::Real);
  EXPECT_THROW(root.param("a", Type::Int), Error);
  EXPECT_THROW(root.record("a"), Error);
  Section& plain = root.list("items");
  EXPECT_THROW(plain.variant("x"), Error);
  Section& walls = root.variant_list("walls", "type");
  walls.variant("plane");
  EXPECT_THROW(walls.variant("plane"), Error);
  EXPECT_THROW(walls.param("type", Type::String), Error);
}

TEST(Schema, MarkdownListsEveryKeyPath) {
  const std::string md = to_markdown(sample_schema(), "Deck reference");
  EXPECT_EQ(md.rfind("# Deck reference", 0), 0u);
  for (const char* path :
       {"`title`", "`time.dt`", "`materials.<name>.friction`", "`materials.<name>.restitution`",
        "`materials.<name>.model`", "`walls[].type`", "`walls[].name`", "`walls[].normal`",
        "`walls[].radius`", "`clumps[].file`", "walls[] (type: plane)", "walls[] (type: cylinder)"}) {
    EXPECT_NE(md.find(path), std::string::npos) << "missing " << path << " in\n" << md;
  }
  EXPECT_NE(md.find("| key path | type | unit | default | allowed | description |"), std::string::npos);
}

TEST(Schema, MarkdownRowsCarryTypeUnitDefaultAndRange) {
  const std::string md = to_markdown(sample_schema(), "ref");
  EXPECT_NE(md.find("| `time.dt` | real | s | required | > 0 | time step |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `materials.<name>.friction` | real | - | `0.5` | >= 0, <= 2 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find(">= 0, < 1"), std::string::npos);
  EXPECT_NE(md.find("`hertz_mindlin`, `linear`"), std::string::npos);
  EXPECT_NE(md.find("`cylinder`, `plane`"), std::string::npos);
  EXPECT_NE(md.find("a \\| separated doc"), std::string::npos) << "pipes must be escaped";
}

TEST(EditDistance, Basics) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("friction", "friction"), 0u);
  EXPECT_EQ(edit_distance("frction", "friction"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3u);
  EXPECT_EQ(edit_distance("ab", "ba"), 2u);
}

TEST(Closest, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"density", "friction", "restitution", "dt"};
  EXPECT_EQ(closest("frction", keys), "friction");
  EXPECT_EQ(closest("densty", keys), "density");
  EXPECT_EQ(closest("Density", keys), "density");
  EXPECT_EQ(closest("restitutoin", keys), "restitution");
  EXPECT_EQ(closest("t", keys), "dt");
  EXPECT_EQ(closest("viscosity", keys), std::nullopt);
  EXPECT_EQ(closest("xy", {"ab"}), std::nullopt) << "replacing every letter is no typo";
  EXPECT_EQ(closest("anything", {}), std::nullopt);
}

TEST(Closest, ThresholdGrowsWithTheWord) {
  // 12 letters allow 4 edits, 6 letters only 2.
  EXPECT_EQ(closest("abcdefghijkl", {"abcdefghWXYZ"}), "abcdefghWXYZ");
  EXPECT_EQ(closest("abcdefghijkl", {"abcdefgVWXYZ"}), std::nullopt);
  EXPECT_EQ(closest("abcdef", {"abcdXY"}), "abcdXY");
  EXPECT_EQ(closest("abcdef", {"abcXYZ"}), std::nullopt);
}

TEST(Closest, PrefersTheNearestCandidate) {
  EXPECT_EQ(closest("frictin", {"fraction", "friction"}), "friction");
  EXPECT_EQ(closest("frictin", {"friction", "fraction"}), "friction");
}

TEST(Closest, TiesGoToTheSharedStart) {
  // A swap of two letters is 2 edits, like replacing a short key outright.
  EXPECT_EQ(closest("edn", {"dt", "end"}), "end");
  EXPECT_EQ(closest("edn", {"end", "dt"}), "end");
}

}  // namespace
}  // namespace kerf::schema
