#include "kerf/core/deck.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kerf/core/error.hpp"

namespace kerf {
namespace {

namespace fs = std::filesystem;
using schema::Section;
using schema::Type;

// A small deck schema with every Type and every Section kind.
const Section& test_schema() {
  static const Section root = [] {
    Section r;
    r.param("title", Type::String).default_("untitled");
    r.param("gravity", Type::Vec3).unit_("m/s^2").default_("[0, 0, -9.81]");
    r.param("periodic", Type::Bool3).default_("[false, false, true]");
    r.param("verbose", Type::Bool).default_("false");
    r.param("seed", Type::Int);
    Section& time = r.record("time", "time stepping");
    time.param("dt", Type::Real).unit_("s").positive().required_();
    time.param("end", Type::Real).unit_("s").positive().default_("1");
    time.param("steps", Type::Int).min_(1).default_("100");
    Section& mats = r.named_map("materials");
    mats.param("density", Type::Real).unit_("kg/m^3").positive().required_();
    mats.param("friction", Type::Real).unit_("-").non_negative().default_("0.5");
    mats.param("restitution", Type::Real).unit_("-").min_(0.0).max_(1.0, true);
    mats.param("model", Type::Choice).choices_({"hertz_mindlin", "linear"}).default_("linear");
    Section& walls = r.variant_list("walls", "type");
    walls.param("name", Type::String);
    Section& plane = walls.variant("plane");
    plane.param("point", Type::Vec3).unit_("m").required_();
    plane.param("normal", Type::Vec3).required_();
    Section& cylinder = walls.variant("cylinder");
    cylinder.param("radius", Type::Real).unit_("m").positive().required_();
    cylinder.param("axis", Type::Vec3).default_("[0, 0, 1]");
    Section& out = r.record("output");
    out.param("dir", Type::Path).default_("out");
    out.param("every", Type::Int).min_(1).default_("10");
    out.param("fields", Type::StringList).default_("[position, velocity]");
    out.param("bins", Type::RealList).unit_("m").non_negative();
    out.param("pair", Type::RealList).length_(2);
    Section& clumps = r.list("clumps");
    clumps.param("file", Type::Path).required_();
    clumps.param("scale", Type::Real).positive().default_("1");
    Section& fluid = r.record("fluid");
    fluid.param("enabled", Type::Bool).default_("false");
    fluid.param("viscosity", Type::Real).unit_("Pa s").positive().default_("1e-3");
    fluid.record("solver").param("rtol", Type::Real).positive().default_("1e-8");
    fluid.record("probe").param("at", Type::Vec3);
    return r;
  }();
  return root;
}

const char* const kMinimal = "time: {dt: 1e-5}\n";

Deck from(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return Deck::from_string(yaml, overrides, test_schema(), "/base/dir");
}

/// The InputError message for a deck, or a marker that makes the caller's check fail.
std::string errors_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    from(yaml, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError thrown>";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool has_line(const std::string& message, const std::string& line) {
  for (const auto& l : lines_of(message)) {
    if (l == line) return true;
  }
  return false;
}

#define EXPECT_LINE(message, line) \
  EXPECT_TRUE(has_line(message, line)) << "expected the line\n  " << (line) << "\nin\n" << (message)

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "no '" << (part) << "' in\n" << (text)

// ---- defaults and the resolved tree ----------------------------------------------------

TEST(Deck, FillsDefaults) {
  Deck deck = from(kMinimal);
  DeckView root = deck.root();
  EXPECT_EQ(root.str("title"), "untitled");
  EXPECT_EQ(root.vec3("gravity"), Vec3(0, 0, -9.81));
  EXPECT_EQ(root.bool3("periodic"), (std::array<bool, 3>{false, false, true}));
  EXPECT_FALSE(root.flag("verbose"));
  EXPECT_FALSE(root.has("seed")) << "no default, not given";
  DeckView time = root.sub("time");
  EXPECT_EQ(time.real("dt"), 1e-5);
  EXPECT_EQ(time.real("end"), 1.0);
  EXPECT_EQ(time.integer("steps"), 100);
}

TEST(Deck, AbsentRecordIsCreatedWithDefaults) {
  Deck deck = from(kMinimal);
  ASSERT_TRUE(deck.root().has("output"));
  DeckView out = deck.root().sub("output");
  EXPECT_EQ(out.key_path(), "output");
  EXPECT_EQ(out.integer("every"), 10);
  EXPECT_EQ(out.strings("fields"), (std::vector<std::string>{"position", "velocity"}));
  EXPECT_FALSE(out.has("bins"));
  EXPECT_TRUE(deck.resolved()["output"]["every"].IsDefined());
}

TEST(Deck, AbsentNestedRecordsAreCreatedWithDefaults) {
  Deck deck = from(kMinimal);
  ASSERT_TRUE(deck.root().has("fluid"));
  DeckView fluid = deck.root().sub("fluid");
  EXPECT_FALSE(fluid.flag("enabled"));
  EXPECT_EQ(fluid.real("viscosity"), 1e-3);
  EXPECT_EQ(fluid.sub("solver").real("rtol"), 1e-8);
  EXPECT_EQ(fluid.sub("solver").key_path(), "fluid.solver");
  ASSERT_TRUE(fluid.has("probe")) << "a record without defaults is still created, empty";
  EXPECT_FALSE(fluid.sub("probe").has("at"));
  EXPECT_EQ(deck.resolved()["fluid"]["solver"]["rtol"].Scalar(), "1e-08");
  Deck null_record = from(std::string(kMinimal) + "fluid:\n");
  EXPECT_EQ(null_record.root().sub("fluid").real("viscosity"), 1e-3) << "'fluid:' is empty";
}

TEST(Deck, AbsentMapsAndListsStayAbsent) {
  Deck deck = from(kMinimal);
  EXPECT_FALSE(deck.root().has("materials"));
  EXPECT_FALSE(deck.root().has("walls"));
  EXPECT_TRUE(deck.root().entries("materials").empty());
  EXPECT_TRUE(deck.root().items("walls").empty());
  EXPECT_FALSE(deck.resolved()["walls"].IsDefined());
}

TEST(Deck, ResolvedRealsKeepFullPrecision) {
  Deck deck = from("time: {dt: 0.1, end: 0.33333333333333331}\n");
  const YAML::Node& time = deck.resolved()["time"];
  EXPECT_EQ(time["dt"].Scalar(), "0.1");
  EXPECT_EQ(time["end"].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(time["steps"].Scalar(), "100");
  // Reals stay recognisable as reals, so a JSON dump keeps the type.
  Deck ones = from("time: {dt: 1, end: 2}\n");
  EXPECT_EQ(ones.resolved()["time"]["dt"].Scalar(), "1.0");
  // A dump of the resolved tree reads back to the same numbers.
  YAML::Emitter e;
  e << deck.resolved();
  YAML::Node back = YAML::Load(e.c_str());
  EXPECT_EQ(back["time"]["end"].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(back["gravity"][2].as<double>(), -9.81);
}

TEST(Deck, VariantListItemsCarryTheirVariant) {
  Deck deck = from(std::string(kMinimal) +
                   "walls:\n"
                   "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], name: floor}\n"
                   "  - {type: cylinder, radius: 0.5}\n");
  auto walls = deck.root().items("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].key_path(), "walls[0]");
  EXPECT_EQ(walls[1].key_path(), "walls[1]");
  EXPECT_EQ(walls[0].str("type"), "plane");
  EXPECT_EQ(walls[0].str("name"), "floor");
  EXPECT_EQ(walls[0].vec3("normal"), Vec3(0, 0, 1));
  EXPECT_EQ(walls[1].str("type"), "cylinder");
  EXPECT_EQ(walls[1].real("radius"), 0.5);
  EXPECT_EQ(walls[1].vec3("axis"), Vec3(0, 0, 1)) << "variant default";
  EXPECT_FALSE(walls[1].has("point"));
}

TEST(Deck, EntriesKeepTheDeckOrder) {
  Deck deck = from(std::string(kMinimal) +
                   "materials:\n"
                   "  zircon: {density: 4600}\n"
                   "  apatite: {density: 3200, friction: 0.3}\n"
                   "  mica: {density: 2800, model: hertz_mindlin}\n");
  auto mats = deck.root().entries("materials");
  ASSERT_EQ(mats.size(), 3u);
  EXPECT_EQ(mats[0].first, "zircon");
  EXPECT_EQ(mats[1].first, "apatite");
  EXPECT_EQ(mats[2].first, "mica");
  EXPECT_EQ(mats[1].second.key_path(), "materials.apatite");
  EXPECT_EQ(mats[1].second.real("friction"), 0.3);
  EXPECT_EQ(mats[0].second.real("friction"), 0.5);
  EXPECT_EQ(mats[2].second.str("model"), "hertz_mindlin");
  EXPECT_EQ(mats[0].second.str("model"), "linear");
}

// ---- unknown keys ----------------------------------------------------------------------

TEST(DeckErrors, UnknownKeyWithSuggestion) {
  std::string msg = errors_of("time: {dt: 1e-5, edn: 2}\n");
  EXPECT_LINE(msg, "time.edn: unknown key; did you mean 'end'?");
  msg = errors_of("tmie: {dt: 1}\n");
  EXPECT_LINE(msg, "tmie: unknown key; did you mean 'time'?");
}

TEST(DeckErrors, UnknownKeyWithoutSuggestionListsAllowedKeys) {
  std::string msg = errors_of("time: {dt: 1e-5, wobble: 2}\n");
  EXPECT_LINE(msg, "time.wobble: unknown key; allowed keys: dt, end, steps");
}

TEST(DeckErrors, UnknownKeyInNamedMapItem) {
  std::string msg = errors_of(std::string(kMinimal) + "materials: {sand: {density: 2650, frction: 0.4}}\n");
  EXPECT_LINE(msg, "materials.sand.frction: unknown key; did you mean 'friction'?");
}

TEST(DeckErrors, UnknownKeyInVariantListItem) {
  std::string msg = errors_of(std::string(kMinimal) +
                              "walls:\n"
                              "  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                              "  - {type: plane, point: [0, 0, 0], nromal: [0, 0, 1]}\n");
  EXPECT_LINE(msg, "walls[1].nromal: unknown key; did you mean 'normal'?");
  EXPECT_LINE(msg, "walls[1].normal: required key is missing; expected a list of 3 real numbers");
}

TEST(DeckErrors, KeyOfAnotherVariantIsNamed) {
  std::string msg = errors_of(std::string(kMinimal) +
                              "walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], "
                              "radius: 2}]\n");
  EXPECT_CONTAINS(msg,
                  "walls[0].radius: unknown key for type 'plane' (it is a key of type "
                  "'cylinder')");
}

TEST(DeckErrors, DuplicateKey) {
  std::string msg = errors_of("time: {dt: 1e-5}\ntime: {dt: 2e-5}\n");
  EXPECT_LINE(msg, "time: duplicate key; each key may be given once");
}

// ---- types -----------------------------------------------------------------------------

TEST(DeckErrors, RealMustBeANumber) {
  EXPECT_LINE(errors_of("time: {dt: abc}\n"), "time.dt: expected a real number [s], got 'abc'");
  EXPECT_LINE(errors_of("time: {dt: .nan}\n"), "time.dt: expected a real number [s], got '.nan'");
  EXPECT_LINE(errors_of("time: {dt: [1]}\n"), "time.dt: expected a real number [s], got '[1]'");
  EXPECT_LINE(errors_of("time: {dt: }\n"), "time.dt: expected a real number [s], got nothing");
}

TEST(DeckErrors, IntMustBeIntegral) {
  EXPECT_LINE(errors_of("time: {dt: 1, steps: 2.5}\n"), "time.steps: expected an integer, got '2.5'");
  EXPECT_LINE(errors_of("time: {dt: 1, steps: ten}\n"), "time.steps: expected an integer, got 'ten'");
  EXPECT_EQ(from("time: {dt: 1, steps: 1e3}\n").root().sub("time").integer("steps"), 1000);
}

TEST(DeckErrors, BoolMustBeTrueOrFalse) {
  EXPECT_LINE(errors_of(std::string(kMinimal) + "verbose: yes\n"),
              "verbose: expected true or false, got 'yes'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "verbose: 1\n"), "verbose: expected true or false, got '1'");
  EXPECT_TRUE(from(std::string(kMinimal) + "verbose: true\n").root().flag("verbose"));
}

TEST(DeckErrors, Vec3NeedsExactlyThreeNumbers) {
  EXPECT_LINE(errors_of(std::string(kMinimal) + "gravity: [0, -9.81]\n"),
              "gravity: expected a list of 3 real numbers [m/s^2], got '[0, -9.81]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "gravity: [0, 0, 0, 1]\n"),
              "gravity: expected a list of 3 real numbers [m/s^2], got '[0, 0, 0, 1]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "gravity: [0, x, 0]\n"),
              "gravity: expected a list of 3 real numbers [m/s^2], got '[0, x, 0]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "gravity: 9.81\n"),
              "gravity: expected a list of 3 real numbers [m/s^2], got '9.81'");
}

TEST(DeckErrors, Bool3NeedsExactlyThreeBools) {
  EXPECT_LINE(errors_of(std::string(kMinimal) + "periodic: [true, 1, false]\n"),
              "periodic: expected a list of 3 booleans (true/false), got '[true, 1, false]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "periodic: [true, false]\n"),
              "periodic: expected a list of 3 booleans (true/false), got '[true, false]'");
}

TEST(DeckErrors, StringChoiceAndPathNeedScalars) {
  EXPECT_LINE(errors_of(std::string(kMinimal) + "title: [a, b]\n"), "title: expected a string, got '[a, b]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "materials: {s: {density: 1, model: [a]}}\n"),
              "materials.s.model: expected one of: hertz_mindlin, linear, got '[a]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {dir: {a: 1}}\n"),
              "output.dir: expected a file path, got '{a: 1}'");
}

TEST(DeckErrors, ListTypes) {
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {bins: []}\n"),
              "output.bins: expected a non-empty list of real numbers [m], got '[]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {bins: [1, b]}\n"),
              "output.bins: expected a non-empty list of real numbers [m], got '[1, b]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {pair: [1, 2, 3]}\n"),
              "output.pair: expected a list of 2 real numbers, got '[1, 2, 3]'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {fields: position}\n"),
              "output.fields: expected a list of strings, got 'position'");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "output: {fields: [[a]]}\n"),
              "output.fields: expected a list of strings, got '[[a]]'");
  Deck deck = from(std::string(kMinimal) + "output: {bins: [0, 0.5, 1e3], pair: [1, 2]}\n");
  EXPECT_EQ(deck.root().sub("output").reals("bins"), (std::vector<double>{0, 0.5, 1e3}));
}

TEST(DeckErrors, SectionsMustHaveTheirShape) {
  EXPECT_LINE(errors_of("time: 5\n"), "time: expected a section (a map of keys), got '5'");
  EXPECT_CONTAINS(errors_of(std::string(kMinimal) + "materials: [1, 2]\n"),
                  "materials: expected a map of named entries");
  EXPECT_CONTAINS(errors_of(std::string(kMinimal) + "walls: {type: plane}\n"),
                  "walls: expected a list of items");
  EXPECT_CONTAINS(errors_of(std::string(kMinimal) + "walls: [plane]\n"),
                  "walls[0]: expected a map of keys with 'type', got 'plane'");
}

TEST(DeckErrors, TopLevelMustBeAMap) {
  EXPECT_CONTAINS(errors_of("- a\n- b\n"), "the deck must be a map of keys");
  EXPECT_CONTAINS(errors_of("just text\n"), "the deck must be a map of keys");
}

// ---- ranges and choices ----------------------------------------------------------------

TEST(DeckErrors, InclusiveRange) {
  std::string msg = errors_of(std::string(kMinimal) + "materials: {sand: {density: 2650, friction: -0.1}}\n");
  EXPECT_LINE(msg, "materials.sand.friction: -0.1 is out of range: must be >= 0 [-]");
  EXPECT_NO_THROW(from(std::string(kMinimal) + "materials: {s: {density: 1, friction: 0}}\n"));
  EXPECT_LINE(errors_of("time: {dt: 1, steps: 0}\n"), "time.steps: 0 is out of range: must be >= 1");
}

TEST(DeckErrors, ExclusiveRange) {
  EXPECT_LINE(errors_of("time: {dt: 0}\n"), "time.dt: 0 is out of range: must be > 0 [s]");
  EXPECT_LINE(errors_of("time: {dt: -1e-6}\n"), "time.dt: -1e-6 is out of range: must be > 0 [s]");
  const std::string base = std::string(kMinimal) + "materials: {s: {density: 1, restitution: ";
  EXPECT_LINE(errors_of(base + "1}}\n"),
              "materials.s.restitution: 1 is out of range: must be >= 0 and < 1 [-]");
  EXPECT_LINE(errors_of(base + "-0.5}}\n"),
              "materials.s.restitution: -0.5 is out of range: must be >= 0 and < 1 [-]");
  EXPECT_NO_THROW(from(base + "0}}\n"));
  EXPECT_NO_THROW(from(base + "0.999}}\n"));
}

TEST(DeckErrors, RangeAppliesToEveryComponent) {
  std::string msg = errors_of(std::string(kMinimal) + "output: {bins: [1, -1, -2]}\n");
  EXPECT_LINE(msg, "output.bins[1]: -1 is out of range: must be >= 0 [m]");
  EXPECT_LINE(msg, "output.bins[2]: -2 is out of range: must be >= 0 [m]");
}

TEST(DeckErrors, ChoiceNotAllowed) {
  std::string msg = errors_of(std::string(kMinimal) + "materials: {s: {density: 1, model: hertz}}\n");
  EXPECT_LINE(msg, "materials.s.model: unknown choice 'hertz' (allowed: hertz_mindlin, linear)");
  msg = errors_of(std::string(kMinimal) + "materials: {s: {density: 1, model: lnear}}\n");
  EXPECT_LINE(msg,
              "materials.s.model: unknown choice 'lnear'; did you mean 'linear'? (allowed: "
              "hertz_mindlin, linear)");
}

// ---- required keys and variants --------------------------------------------------------

TEST(DeckErrors, RequiredKeysAndSections) {
  EXPECT_LINE(errors_of("time: {}\n"), "time.dt: required key is missing; expected a real number [s]");
  EXPECT_LINE(errors_of("title: x\n"), "time.dt: required key is missing; expected a real number [s]");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "materials: {sand: {friction: 0.3}}\n"),
              "materials.sand.density: required key is missing; expected a real number "
              "[kg/m^3]");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "clumps: [{file: a}, {}]\n"),
              "clumps[1].file: required key is missing; expected a file path");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "clumps: [{scale: 2}]\n"),
              "clumps[0].file: required key is missing; expected a file path");
}

TEST(DeckErrors, RequiredSection) {
  Section root;
  root.record("domain").required = true;
  root.named_map("materials").required = true;
  std::string msg;
  try {
    Deck::from_string("{}", {}, root);
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_LINE(msg, "domain: required section is missing");
  EXPECT_LINE(msg, "materials: required section is missing or empty");
}

TEST(DeckErrors, VariantKeyMissingOrUnknown) {
  std::string msg =
      errors_of(std::string(kMinimal) + "walls: [{point: [0, 0, 0]}, {type: plnae}, {type: sphere}]\n");
  EXPECT_LINE(msg, "walls[0].type: required key is missing; expected one of: cylinder, plane");
  EXPECT_LINE(msg,
              "walls[1].type: unknown type 'plnae'; did you mean 'plane'? (allowed: cylinder, "
              "plane)");
  EXPECT_LINE(msg, "walls[2].type: unknown type 'sphere' (allowed: cylinder, plane)");
  EXPECT_LINE(errors_of(std::string(kMinimal) + "walls: [{type: [plane]}]\n"),
              "walls[0].type: unknown type '[plane]'; did you mean 'plane'? (allowed: cylinder, "
              "plane)");
}

// ---- several problems at once ----------------------------------------------------------

TEST(DeckErrors, AllProblemsAreReportedTogether) {
  try {
    from(
        "time: {dt: -1, stesp: 3}\n"
        "gravity: [0, 0]\n"
        "materials: {sand: {density: abc}}\n"
        "walls: [{type: plane, point: [0, 0, 0]}]\n",
        {"output.every=0"});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    auto lines = lines_of(e.what());
    EXPECT_EQ(lines.size(), 6u) << e.what();
    for (const char* start : {"time.stesp: ", "time.dt: ", "gravity: ", "materials.sand.density: ",
                              "walls[0].normal: ", "output.every: "}) {
      bool found = false;
      for (const auto& l : lines) found = found || l.rfind(start, 0) == 0;
      EXPECT_TRUE(found) << "no line starting with '" << start << "' in\n" << e.what();
    }
    EXPECT_FALSE(e.key_path().empty()) << "the first problem names its key path";
  }
}

TEST(DeckErrors, SingleProblemSetsKeyPath) {
  try {
    from("time: {dt: abc}\n");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "time.dt");
    EXPECT_EQ(std::string(e.what()), "time.dt: expected a real number [s], got 'abc'");
  }
}

// ---- overrides -------------------------------------------------------------------------

TEST(Overrides, Scalar) {
  Deck deck = from("time: {dt: 1e-5}\n", {"time.dt=1e-6", "title=foo", "verbose=true"});
  EXPECT_EQ(deck.root().sub("time").real("dt"), 1e-6);
  EXPECT_EQ(deck.root().str("title"), "foo");
  EXPECT_TRUE(deck.root().flag("verbose"));
}

TEST(Overrides, ValueIsYaml) {
  Deck deck = from(kMinimal, {"gravity=[0,0,-1]", "output.fields=[a, b]", " seed = 7 "});
  EXPECT_EQ(deck.root().vec3("gravity"), Vec3(0, 0, -1));
  EXPECT_EQ(deck.root().sub("output").strings("fields"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(deck.root().integer("seed"), 7);
}

TEST(Overrides, CreateAbsentKeys) {
  Deck deck = from("title: x\n", {"time.dt=2e-6", "materials.clay.density=1500", "output.every=5"});
  EXPECT_EQ(deck.root().sub("time").real("dt"), 2e-6);
  auto mats = deck.root().entries("materials");
  ASSERT_EQ(mats.size(), 1u);
  EXPECT_EQ(mats[0].first, "clay");
  EXPECT_EQ(mats[0].second.real("density"), 1500.0);
  EXPECT_EQ(deck.root().sub("output").integer("every"), 5);
  EXPECT_EQ(deck.root().sub("output").path("dir"), fs::path("/base/dir/out"));
}

TEST(Overrides, IntoAnEmptySection) {
  Deck deck = from("time:\n", {"time.dt=3e-6"});
  EXPECT_EQ(deck.root().sub("time").real("dt"), 3e-6);
  EXPECT_EQ(deck.resolved()["time"]["dt"].Scalar(), "3e-06");
}

TEST(Overrides, ListIndex) {
  const std::string yaml = std::string(kMinimal) +
                           "walls:\n"
                           "  - {type: cylinder, radius: 1}\n"
                           "  - {type: plane, point: [0, 0, 0], normal: [1, 0, 0]}\n";
  Deck deck = from(yaml, {"walls[1].normal=[0,0,1]", "walls[0].radius=2"});
  auto walls = deck.root().items("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[1].vec3("normal"), Vec3(0, 0, 1));
  EXPECT_EQ(walls[0].real("radius"), 2.0);
  Deck replaced = from(yaml, {"walls[0]={type: plane, point: [1, 1, 1], normal: [0, 1, 0]}"});
  EXPECT_EQ(replaced.root().items("walls")[0].vec3("point"), Vec3(1, 1, 1));
}

TEST(Overrides, BadIndexIsAnError) {
  const std::string yaml = std::string(kMinimal) + "walls: [{type: cylinder, radius: 1}]\n";
  EXPECT_LINE(errors_of(yaml, {"walls[5].normal=[0,0,1]"}),
              "walls[5].normal: bad override 'walls[5].normal=[0,0,1]': 'walls' has no item [5] "
              "(it has 1 item)");
  EXPECT_CONTAINS(errors_of(kMinimal, {"walls[0].radius=1"}), "there is no list 'walls'");
  EXPECT_CONTAINS(errors_of(yaml, {"time[0]=1"}), "'time' is not a list");
}

TEST(Overrides, MalformedOverrides) {
  EXPECT_CONTAINS(errors_of(kMinimal, {"time.dt"}), "expected key.path=value");
  EXPECT_CONTAINS(errors_of(kMinimal, {"time..dt=1"}), "the key path is not of the form");
  EXPECT_CONTAINS(errors_of(kMinimal, {"walls[x]=1"}), "the key path is not of the form");
  EXPECT_CONTAINS(errors_of(kMinimal, {"=1"}), "the key path is not of the form");
  EXPECT_CONTAINS(errors_of(kMinimal, {"time.dt.x=1"}), "'time.dt' is not a section");
  EXPECT_CONTAINS(errors_of(kMinimal, {"title=[a"}), "the value is not valid YAML");
}

TEST(Overrides, ValuesAreValidatedLikeTheDeck) {
  EXPECT_LINE(errors_of(kMinimal, {"time.dt=abc"}), "time.dt: expected a real number [s], got 'abc'");
  EXPECT_LINE(errors_of(kMinimal, {"time.dtt=1"}), "time.dtt: unknown key; did you mean 'dt'?");
}

// ---- paths -----------------------------------------------------------------------------

TEST(Paths, RelativeToBaseDir) {
  Deck deck = from(std::string(kMinimal) +
                   "output: {dir: results}\n"
                   "clumps: [{file: ../shapes/a.txt}, {file: /abs/b.txt}, {file: ./c/./d.txt}]\n");
  EXPECT_EQ(deck.base_dir(), fs::path("/base/dir"));
  EXPECT_EQ(deck.root().sub("output").path("dir"), fs::path("/base/dir/results"));
  EXPECT_EQ(deck.resolved()["output"]["dir"].Scalar(), "/base/dir/results");
  auto clumps = deck.root().items("clumps");
  ASSERT_EQ(clumps.size(), 3u);
  EXPECT_EQ(clumps[0].path("file"), fs::path("/base/shapes/a.txt"));
  EXPECT_EQ(clumps[1].path("file"), fs::path("/abs/b.txt"));
  EXPECT_EQ(clumps[2].path("file"), fs::path("/base/dir/c/d.txt"));
  EXPECT_EQ(clumps[0].real("scale"), 1.0);
}

TEST(Paths, DefaultBaseDirIsTheWorkingDirectory) {
  Deck deck = Deck::from_string(kMinimal, {}, test_schema());
  EXPECT_TRUE(deck.base_dir().is_absolute());
  EXPECT_EQ(deck.root().sub("output").path("dir"), (fs::current_path() / "out").lexically_normal());
}

class DeckFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kerf_test_deck_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(DeckFile, LoadResolvesPathsAgainstTheDeckFolder) {
  fs::path file = write("sub/deck.yaml", std::string(kMinimal) + "output: {dir: res}\n");
  Deck deck = Deck::load(file, {"time.end=3"}, test_schema());
  EXPECT_EQ(deck.base_dir(), (dir_ / "sub").lexically_normal());
  EXPECT_EQ(deck.root().sub("output").path("dir"), (dir_ / "sub" / "res").lexically_normal());
  EXPECT_EQ(deck.root().sub("time").real("end"), 3.0);
  EXPECT_EQ(&deck.schema(), &test_schema());
}

TEST_F(DeckFile, IncludeMergesAFileWhereTheDeckGivesNothing) {
  write("sub/rock.yaml",
        "materials:\n  rock: {density: 2650, friction: 0.3}\n  steel: {density: 7800}\ntime: {end: 9}\n");
  fs::path file = write("sub/deck.yaml",
                        "include: rock.yaml\ntime: {dt: 1e-5, end: 2}\n"
                        "materials:\n  rock: {density: 2600}\n");
  Deck deck = Deck::load(file, {}, test_schema());
  const auto mats = deck.root().entries("materials");
  ASSERT_EQ(mats.size(), 2u);
  EXPECT_EQ(mats[0].second.real("density"), 2600.0) << "the deck wins";
  EXPECT_EQ(mats[0].second.real("friction"), 0.3) << "merged key by key";
  EXPECT_EQ(mats[1].second.real("density"), 7800.0);
  EXPECT_EQ(deck.root().sub("time").real("end"), 2.0);
  EXPECT_FALSE(deck.resolved()["include"].IsDefined());
}

TEST_F(DeckFile, IncludeOfAMissingFileNamesTheKeyAndTheFile) {
  fs::path file = write("deck.yaml", "include: [nothere.yaml]\ntime: {dt: 1e-5}\n");
  try {
    Deck::load(file, {}, test_schema());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "include");
    EXPECT_CONTAINS(e.what(), "nothere.yaml");
  }
}

TEST_F(DeckFile, YamlSyntaxErrorNamesFileAndLine) {
  fs::path file = write("bad.yaml", "time:\n  dt: 1\nwalls: [1, 2\noutput: {}\n");
  try {
    Deck::load(file, {}, test_schema());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file.string() + ":", 0), 0u) << msg;
    EXPECT_CONTAINS(msg, "YAML syntax error");
    EXPECT_CONTAINS(msg, file.string() + ":4:");
  }
}

TEST_F(DeckFile, MissingFile) {
  try {
    Deck::load(dir_ / "nope.yaml", {}, test_schema());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "nope.yaml");
  }
}

TEST(Deck, YamlSyntaxErrorFromString) {
  EXPECT_CONTAINS(errors_of("time: {dt: 1\n"), "<string>:");
  EXPECT_CONTAINS(errors_of("a: b: c\n"), "YAML syntax error");
}

TEST(Deck, EmptyDeckOnlyLacksRequiredKeys) {
  std::string msg = errors_of("");
  EXPECT_LINE(msg, "time.dt: required key is missing; expected a real number [s]");
  EXPECT_EQ(lines_of(msg).size(), 1u) << msg;
}

// ---- DeckView errors -------------------------------------------------------------------

TEST(DeckView, ErrorsNameTheFullKeyPath) {
  Deck deck = from(std::string(kMinimal) +
                   "walls: [{type: cylinder, radius: 1}, {type: cylinder, radius: 2}, "
                   "{type: cylinder, radius: 3}]\n");
  auto walls = deck.root().items("walls");
  ASSERT_EQ(walls.size(), 3u);
  try {
    walls[2].vec3("normal");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "walls[2].normal");
  }
  try {
    walls[2].vec3("radius");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "walls[2].radius");
    EXPECT_CONTAINS(e.what(), "expected a list of 3 real numbers");
  }
  EXPECT_THROW(deck.root().real("title"), InputError);
  EXPECT_THROW(deck.root().integer("gravity"), InputError);
  EXPECT_THROW(deck.root().flag("title"), InputError);
  EXPECT_THROW(deck.root().sub("title"), InputError);
  EXPECT_THROW(deck.root().entries("title"), InputError);
  EXPECT_THROW(deck.root().items("time"), InputError);
  EXPECT_THROW(deck.root().sub("fluid").sub("probe").vec3("at"), InputError);
  EXPECT_EQ(walls[1].key_path("radius"), "walls[1].radius");
  EXPECT_EQ(deck.root().key_path(), "");
  EXPECT_EQ(deck.root().key_path("time"), "time");
}

TEST(DeckView, WorksOnAnyYamlTree) {
  DeckView v(YAML::Load("{a: 1, p: rel/x, v: [1, 2, 3], m: {x: {k: 1}}}"), "top", "/somewhere");
  EXPECT_EQ(v.integer("a"), 1);
  EXPECT_EQ(v.path("p"), fs::path("/somewhere/rel/x"));
  EXPECT_EQ(v.reals("v"), (std::vector<double>{1, 2, 3}));
  auto m = v.entries("m");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].second.key_path(), "top.m.x");
  EXPECT_EQ(m[0].second.integer("k"), 1);
  EXPECT_FALSE(v.has("zzz"));
}

// ---- schema mistakes -------------------------------------------------------------------

TEST(Deck, InvalidSchemaDefaultIsAProgrammingError) {
  Section root;
  root.param("x", Type::Real).positive().default_("-1");
  try {
    Deck::from_string("{}", {}, root);
    FAIL() << "no Error";
  } catch (const InputError&) {
    FAIL() << "a schema bug is not the user's input error";
  } catch (const Error& e) {
    EXPECT_CONTAINS(e.what(), "schema");
  }
}

}  // namespace
}  // namespace kerf
