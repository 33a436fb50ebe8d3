#pragma once
// A validated input deck: YAML read from file, `--set key.path=value` overrides applied,
// checked against a schema (every error collected, each naming its key path), defaults
// filled in. Typed read access through DeckView; the resolved tree goes to run.json.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "kerf/core/schema.hpp"
#include "kerf/core/vec3.hpp"

namespace kerf {

class DeckView;

class Deck {
 public:
  /// Reads `file`, applies overrides ("a.b.c=value", "walls[1].normal=[0,0,1]"), validates
  /// against `schema` and fills defaults. Throws InputError listing every problem found
  /// (one per line, each "key.path: message"), e.g.
  ///   materials.sand.frction: unknown key; did you mean 'friction'?
  ///   time.dt: -1e-06 is out of range: must be >= 0 [s]
  static Deck load(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   const schema::Section& schema);
  /// Same from YAML text (tests); relative paths resolve against `base_dir`.
  static Deck from_string(const std::string& yaml_text, const std::vector<std::string>& overrides,
                          const schema::Section& schema, const std::filesystem::path& base_dir = ".");

  DeckView root() const;
  /// The resolved tree (defaults filled, paths made absolute) for run.json / YAML dump.
  const YAML::Node& resolved() const { return resolved_; }
  const std::filesystem::path& base_dir() const { return base_dir_; }
  const schema::Section& schema() const { return *schema_; }

 private:
  YAML::Node resolved_;
  std::filesystem::path base_dir_;
  const schema::Section* schema_ = nullptr;
};

/// Typed, path-aware access to one validated Record of a deck. Accessors throw
/// InputError naming the full key path if a key is missing (cannot happen for keys with
/// defaults or required keys, which validation guarantees).
class DeckView {
 public:
  DeckView(YAML::Node node, std::string path, std::filesystem::path base_dir);

  bool has(const std::string& key) const;  ///< given in the deck or defaulted
  bool flag(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  double real(const std::string& key) const;
  std::string str(const std::string& key) const;  ///< String and Choice
  /// An optional string key (one declared without default): its value or `fallback`.
  std::string str_or(const std::string& key, const std::string& fallback) const;
  std::filesystem::path path(const std::string& key) const;  ///< absolute
  Vec3 vec3(const std::string& key) const;
  std::array<bool, 3> bool3(const std::string& key) const;
  std::vector<double> reals(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;

  DeckView sub(const std::string& key) const;  ///< a Record
  /// Entries of a NamedMap in the order written in the deck.
  std::vector<std::pair<std::string, DeckView>> entries(const std::string& key) const;
  /// Items of a List (paths like "walls[2]").
  std::vector<DeckView> items(const std::string& key) const;

  /// Full key path of this record ("" for the root, "materials.sand", "walls[1]").
  const std::string& key_path() const { return path_; }
  /// Full key path of a key in this record, for error messages.
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string path_;
  std::filesystem::path base_dir_;
};

}  // namespace kerf
