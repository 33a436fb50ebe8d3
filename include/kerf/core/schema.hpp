#pragma once
// One declaration per deck key drives parsing, validation, defaults, "did you mean",
// the deck reference (`kerf info --deck-reference`, doc/deck.md) and run.json.
//
// A schema is a tree of Sections. A Section is one of
//  - Record:   fixed keys (Params and sub-Sections);
//  - NamedMap: user-chosen names -> the same Record (e.g. materials: {sand: {...}});
//  - List:     a YAML sequence of Records; if `variant_key` is set (e.g. "type") each
//              item picks one of `variants` by that key (walls: [{type: plane, ...}]).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kerf::schema {

enum class Type {
  Bool,
  Int,
  Real,
  String,
  Choice,      ///< a string out of `choices`
  Vec3,        ///< [x, y, z] of reals
  Bool3,       ///< [bool, bool, bool]
  RealList,    ///< [r0, r1, ...] of any length >= 1
  StringList,  ///< [s0, s1, ...]
  Path,        ///< a file path; relative paths resolve against the deck's folder
};

struct Param {
  std::string key;
  Type type = Type::Real;
  std::string unit;  ///< SI unit, "-" for dimensionless, "" for non-numeric
  std::string doc;
  bool required = false;
  /// Default as YAML text ("0.5", "[0, 0, -9.81]", "hertz_mindlin"); empty = no default
  /// (then the key is either required or simply absent when not given).
  std::string default_value;
  /// Numeric bounds applied to every component (Int, Real, Vec3, RealList).
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;   ///< for Choice
  std::optional<std::size_t> length;  ///< exact length for RealList / StringList

  // Fluent setters so a schema reads like a table.
  Param& unit_(std::string u) {
    unit = std::move(u);
    return *this;
  }
  Param& doc_(std::string d) {
    doc = std::move(d);
    return *this;
  }
  Param& required_() {
    required = true;
    return *this;
  }
  Param& default_(std::string d) {
    default_value = std::move(d);
    return *this;
  }
  Param& min_(double v, bool exclusive = false) {
    min = v;
    min_exclusive = exclusive;
    return *this;
  }
  Param& max_(double v, bool exclusive = false) {
    max = v;
    max_exclusive = exclusive;
    return *this;
  }
  Param& positive() { return min_(0.0, true); }
  Param& non_negative() { return min_(0.0, false); }
  Param& choices_(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  Param& length_(std::size_t n) {
    length = n;
    return *this;
  }
};

struct Section {
  enum class Kind { Record, NamedMap, List };
  std::string key;
  Kind kind = Kind::Record;
  std::string doc;
  bool required = false;
  std::vector<Param> params;
  std::vector<std::shared_ptr<Section>> sections;
  /// For List with variants: the discriminating key and one Record per value.
  std::string variant_key;
  std::map<std::string, std::shared_ptr<Section>> variants;

  Param& param(std::string name, Type type);
  Section& record(std::string name, std::string doc = {});
  Section& named_map(std::string name, std::string doc = {});  ///< returns the item Record
  Section& list(std::string name, std::string doc = {});       ///< returns the item Record
  /// Declare a list whose items choose a Record by `variant_key`; add variants with
  /// variant().
  Section& variant_list(std::string name, std::string variant_key, std::string doc = {});
  Section& variant(std::string value, std::string doc = {});

  const Param* find_param(const std::string& name) const;
  const Section* find_section(const std::string& name) const;
};

/// Markdown reference of every key: path, type, unit, default, allowed range, doc.
std::string to_markdown(const Section& root, const std::string& title);

/// Levenshtein distance; used for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The closest of `candidates` to `word` if it is close enough to be a likely typo.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace kerf::schema
