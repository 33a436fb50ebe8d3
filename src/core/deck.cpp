#include "kerf/core/deck.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "kerf/core/error.hpp"

// yaml-cpp traps this file avoids on purpose:
//  - `a = b` on two Node handles overwrites the node `a` refers to (inside its tree), so
//    handles are never re-seated by assignment except where a tree edit is wanted;
//  - non-const operator[] inserts the key (and turns a null or a sequence into a map), so
//    all reads go through the const `lookup()`;
//  - a missing key yields a "zombie" node on which anything but IsDefined() throws.

namespace kerf {
namespace {

namespace fs = std::filesystem;
using schema::Param;
using schema::Section;
using schema::Type;

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string comma_list(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::optional<YAML::Node> lookup(const YAML::Node& map, const std::string& key) {
  if (!map.IsDefined() || !map.IsMap()) return std::nullopt;
  YAML::Node value = map[key];
  if (!value.IsDefined()) return std::nullopt;
  return value;
}

bool absent_or_null(const std::optional<YAML::Node>& n) { return !n || n->IsNull(); }

fs::path clean_dir(const fs::path& dir) {
  fs::path p = fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal();
  if (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
  return p;
}

fs::path absolute_from(const fs::path& base, const std::string& text) {
  fs::path p(text);
  return (p.is_relative() ? base / p : p).lexically_normal();
}

// ---- problems --------------------------------------------------------------------------

/// Every problem found in a deck, so the user can fix them all in one go.
class Problems {
 public:
  void add(std::string path, std::string message) {
    items_.emplace_back(std::move(path), std::move(message));
  }
  bool empty() const { return items_.empty(); }

  /// One line per problem; the first problem's path becomes the error's key_path().
  [[noreturn]] void raise() const {
    std::string rest = items_.front().second;
    for (std::size_t i = 1; i < items_.size(); ++i) {
      const auto& [path, message] = items_[i];
      rest += "\n" + (path.empty() ? message : path + ": " + message);
    }
    throw InputError(items_.front().first, rest);
  }

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

// ---- scalars ---------------------------------------------------------------------------

std::string_view strip_plus(std::string_view t) {
  if (t.size() > 1 && t.front() == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}

std::optional<double> parse_real(const std::string& text) {
  std::string_view t = strip_plus(text);
  double v = 0.0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

// Accepts 1e6 or 3.0 too: a count written in real notation is still a count.
std::optional<std::int64_t> parse_int(const std::string& text) {
  std::string_view t = strip_plus(text);
  std::int64_t i = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), i);
  if (!t.empty() && ec == std::errc() && end == t.data() + t.size()) return i;
  auto v = parse_real(text);
  if (!v || std::trunc(*v) != *v || std::fabs(*v) >= 9.2e18) return std::nullopt;
  return static_cast<std::int64_t>(*v);
}

// Only the YAML 1.2 spellings: "yes", "on" or "1" for a flag is a likely mistake.
std::optional<bool> parse_bool(const std::string& t) {
  if (t == "true" || t == "True" || t == "TRUE") return true;
  if (t == "false" || t == "False" || t == "FALSE") return false;
  return std::nullopt;
}

/// Shortest text that reads back to the same double, always recognisable as a real.
std::string format_real(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string format_bound(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// A value as the user would write it on one line.
std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  std::string s = e.c_str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  return "'" + flow_text(n) + "'";
}

// ---- what a Param accepts --------------------------------------------------------------

bool numeric(Type t) { return t == Type::Int || t == Type::Real || t == Type::Vec3 || t == Type::RealList; }

std::string unit_suffix(const Param& p) {
  return numeric(p.type) && !p.unit.empty() ? " [" + p.unit + "]" : "";
}

std::string list_of(const Param& p, const std::string& what) {
  if (p.length) return "a list of " + std::to_string(*p.length) + " " + what;
  return p.type == Type::RealList ? "a non-empty list of " + what : "a list of " + what;
}

std::string expected(const Param& p) {
  std::string what;
  switch (p.type) {
    case Type::Bool:
      what = "true or false";
      break;
    case Type::Int:
      what = "an integer";
      break;
    case Type::Real:
      what = "a real number";
      break;
    case Type::String:
      what = "a string";
      break;
    case Type::Choice:
      what = "one of: " + comma_list(p.choices);
      break;
    case Type::Vec3:
      what = "a list of 3 real numbers";
      break;
    case Type::Bool3:
      what = "a list of 3 booleans (true/false)";
      break;
    case Type::RealList:
      what = list_of(p, "real numbers");
      break;
    case Type::StringList:
      what = list_of(p, "strings");
      break;
    case Type::Path:
      what = "a file path";
      break;
  }
  return what + unit_suffix(p);
}

std::string range_rule(const Param& p) {
  std::string rule;
  if (p.min) rule += (p.min_exclusive ? "> " : ">= ") + format_bound(*p.min);
  if (p.max) {
    rule +=
        (rule.empty() ? "" : " and ") + std::string(p.max_exclusive ? "< " : "<= ") + format_bound(*p.max);
  }
  return "must be " + rule + unit_suffix(p);
}

bool in_range(const Param& p, double v) {
  if (p.min && (p.min_exclusive ? !(v > *p.min) : !(v >= *p.min))) return false;
  if (p.max && (p.max_exclusive ? !(v < *p.max) : !(v <= *p.max))) return false;
  return true;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& allowed) {
  auto best = schema::closest(word, allowed);
  return best ? "; did you mean '" + *best + "'?" : "";
}

std::string not_allowed(const std::string& what, const std::string& value,
                        const std::vector<std::string>& allowed) {
  return "unknown " + what + " '" + value + "'" + suggestion(value, allowed) +
         " (allowed: " + comma_list(allowed) + ")";
}

// ---- normalising one value -------------------------------------------------------------

/// Turns one given value into its canonical YAML form, or reports why it cannot.
class ValueNormalizer {
 public:
  ValueNormalizer(const Param& p, const std::string& path, const fs::path& base, Problems& problems)
      : p_(p), path_(path), base_(base), problems_(problems) {}

  std::optional<YAML::Node> operator()(const YAML::Node& in) {
    switch (p_.type) {
      case Type::Bool:
        return boolean(in);
      case Type::Int:
        return integer(in);
      case Type::Real:
        return real(in);
      case Type::String:
        return string(in);
      case Type::Choice:
        return choice(in);
      case Type::Vec3:
        return reals(in, 3);
      case Type::Bool3:
        return bools(in);
      case Type::RealList:
        return reals(in, p_.length);
      case Type::StringList:
        return strings(in);
      case Type::Path:
        return path(in);
    }
    return std::nullopt;
  }

 private:
  std::optional<YAML::Node> wrong(const YAML::Node& in) {
    problems_.add(path_, "expected " + expected(p_) + ", got " + describe(in));
    return std::nullopt;
  }

  bool check_range(double v, const std::string& text, const std::string& path) {
    if (in_range(p_, v)) return true;
    problems_.add(path, text + " is out of range: " + range_rule(p_));
    return false;
  }

  std::optional<YAML::Node> boolean(const YAML::Node& in) {
    auto b = in.IsScalar() ? parse_bool(in.Scalar()) : std::nullopt;
    if (!b) return wrong(in);
    return YAML::Node(*b);
  }

  std::optional<YAML::Node> integer(const YAML::Node& in) {
    auto i = in.IsScalar() ? parse_int(in.Scalar()) : std::nullopt;
    if (!i) return wrong(in);
    if (!check_range(static_cast<double>(*i), in.Scalar(), path_)) return std::nullopt;
    return YAML::Node(std::to_string(*i));
  }

  std::optional<YAML::Node> real(const YAML::Node& in) {
    auto v = in.IsScalar() ? parse_real(in.Scalar()) : std::nullopt;
    if (!v) return wrong(in);
    if (!check_range(*v, in.Scalar(), path_)) return std::nullopt;
    return YAML::Node(format_real(*v));
  }

  std::optional<YAML::Node> string(const YAML::Node& in) {
    if (!in.IsScalar()) return wrong(in);
    return YAML::Node(in.Scalar());
  }

  std::optional<YAML::Node> choice(const YAML::Node& in) {
    if (!in.IsScalar()) return wrong(in);
    const auto& c = p_.choices;
    if (std::find(c.begin(), c.end(), in.Scalar()) == c.end()) {
      problems_.add(path_, not_allowed("choice", in.Scalar(), c));
      return std::nullopt;
    }
    return YAML::Node(in.Scalar());
  }

  std::optional<YAML::Node> path(const YAML::Node& in) {
    if (!in.IsScalar() || in.Scalar().empty()) return wrong(in);
    return YAML::Node(absolute_from(base_, in.Scalar()).string());
  }

  bool length_ok(const YAML::Node& in, std::optional<std::size_t> n, bool non_empty) {
    if (!in.IsSequence()) return false;
    if (n) return in.size() == *n;
    return !non_empty || in.size() > 0;
  }

  static YAML::Node flow_sequence() {
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    return seq;
  }

  std::optional<YAML::Node> reals(const YAML::Node& in, std::optional<std::size_t> n) {
    if (!length_ok(in, n, true)) return wrong(in);
    std::vector<double> values;
    for (const auto& item : in) {
      auto v = item.IsScalar() ? parse_real(item.Scalar()) : std::nullopt;
      if (!v) return wrong(in);
      values.push_back(*v);
    }
    bool ok = true;
    for (std::size_t i = 0; i < values.size(); ++i) {
      ok = check_range(values[i], in[i].Scalar(), indexed(path_, i)) && ok;
    }
    if (!ok) return std::nullopt;
    YAML::Node out = flow_sequence();
    for (double v : values) out.push_back(format_real(v));
    return out;
  }

  std::optional<YAML::Node> bools(const YAML::Node& in) {
    if (!length_ok(in, 3, true)) return wrong(in);
    YAML::Node out = flow_sequence();
    for (const auto& item : in) {
      auto b = item.IsScalar() ? parse_bool(item.Scalar()) : std::nullopt;
      if (!b) return wrong(in);
      out.push_back(*b);
    }
    return out;
  }

  std::optional<YAML::Node> strings(const YAML::Node& in) {
    if (!length_ok(in, p_.length, false)) return wrong(in);
    YAML::Node out = flow_sequence();
    for (const auto& item : in) {
      if (!item.IsScalar()) return wrong(in);
      out.push_back(item.Scalar());
    }
    return out;
  }

  const Param& p_;
  const std::string& path_;
  const fs::path& base_;
  Problems& problems_;
};

// ---- validating records ----------------------------------------------------------------

/// The schema Records one deck map is checked against: a plain Record, or a variant list
/// item, which takes the list's own keys, its variant's keys and the variant key.
struct Layers {
  std::vector<const Section*> sections;
  const Section* variant_list = nullptr;  ///< set for variant list items
  std::string variant;                    ///< the chosen variant value

  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    if (variant_list != nullptr) out.push_back(variant_list->variant_key);
    for (const Section* s : sections) {
      for (const auto& p : s->params) out.push_back(p.key);
      for (const auto& sub : s->sections) out.push_back(sub->key);
    }
    return out;
  }
};

bool declares(const Section& s, const std::string& key) {
  return s.find_param(key) != nullptr || s.find_section(key) != nullptr;
}

class Validator {
 public:
  Validator(fs::path base, Problems& problems) : base_(std::move(base)), problems_(problems) {}

  YAML::Node root(const Section& schema, const YAML::Node& in) {
    if (in.IsDefined() && !in.IsNull() && !in.IsMap()) {
      problems_.add("", "the deck must be a map of keys (key: value), got " + describe(in));
      return YAML::Node(YAML::NodeType::Map);
    }
    return record(Layers{{&schema}, nullptr, {}}, in, "");
  }

 private:
  YAML::Node record(const Layers& layers, const YAML::Node& in, const std::string& path) {
    YAML::Node out(YAML::NodeType::Map);
    if (in.IsDefined() && !in.IsNull() && !in.IsMap()) {
      problems_.add(path, "expected a section (a map of keys), got " + describe(in));
      return out;
    }
    check_keys(layers, in, path);
    if (layers.variant_list != nullptr) out[layers.variant_list->variant_key] = layers.variant;
    for (const Section* s : layers.sections) {
      for (const auto& p : s->params) param(p, lookup(in, p.key), join(path, p.key), out);
    }
    for (const Section* s : layers.sections) {
      for (const auto& sub : s->sections) {
        section(*sub, lookup(in, sub->key), join(path, sub->key), out);
      }
    }
    return out;
  }

  void check_keys(const Layers& layers, const YAML::Node& in, const std::string& path) {
    if (!in.IsDefined() || !in.IsMap()) return;
    const auto allowed = layers.keys();
    std::set<std::string> seen;
    for (const auto& kv : in) {
      if (!kv.first.IsScalar()) {
        problems_.add(path, "a key must be a plain name, got " + describe(kv.first));
        continue;
      }
      const std::string& key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        problems_.add(join(path, key), "duplicate key; each key may be given once");
      }
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        problems_.add(join(path, key), unknown_key(key, allowed, layers));
      }
    }
  }

  static std::string unknown_key(const std::string& key, const std::vector<std::string>& allowed,
                                 const Layers& layers) {
    if (auto best = schema::closest(key, allowed)) {
      return "unknown key; did you mean '" + *best + "'?";
    }
    if (layers.variant_list != nullptr) {
      const Section& list = *layers.variant_list;
      for (const auto& [value, variant] : list.variants) {
        if (declares(*variant, key)) {
          return "unknown key for " + list.variant_key + " '" + layers.variant + "' (it is a key of " +
                 list.variant_key + " '" + value + "'); allowed keys: " + comma_list(allowed);
        }
      }
    }
    if (allowed.empty()) return "unknown key; this section takes no keys";
    return "unknown key; allowed keys: " + comma_list(allowed);
  }

  void param(const Param& p, const std::optional<YAML::Node>& given, const std::string& path,
             YAML::Node& out) {
    if (!given && p.required) {
      problems_.add(path, "required key is missing; expected " + expected(p));
      return;
    }
    if (!given && p.default_value.empty()) return;
    const YAML::Node value = given ? *given : default_of(p, path);
    if (auto norm = ValueNormalizer(p, path, base_, problems_)(value)) out[p.key] = *norm;
  }

  // A default that does not pass its own Param is a bug in the schema, not in the deck.
  YAML::Node default_of(const Param& p, const std::string& path) {
    try {
      YAML::Node d = YAML::Load(p.default_value);
      Problems check;
      if (ValueNormalizer(p, path, base_, check)(d)) return d;
    } catch (const YAML::Exception&) {
    }
    throw Error("schema: the default '" + p.default_value + "' of " + path +
                " is not valid for its own declaration");
  }

  void section(const Section& s, const std::optional<YAML::Node>& given, const std::string& path,
               YAML::Node& out) {
    if (s.kind == Section::Kind::Record) {
      if (!given && s.required) {
        problems_.add(path, "required section is missing");
        return;
      }
      // An absent optional record still gets its defaults, and its required keys are
      // still required: a schema marks a whole feature optional with a flag, not by absence.
      out[s.key] = record(Layers{{&s}, nullptr, {}}, given.value_or(YAML::Node()), path);
      return;
    }
    if (absent_or_null(given)) {
      if (s.required) problems_.add(path, "required section is missing or empty");
      return;
    }
    auto items = s.kind == Section::Kind::NamedMap ? named_map(s, *given, path) : list(s, *given, path);
    if (items) out[s.key] = *items;
  }

  std::optional<YAML::Node> named_map(const Section& s, const YAML::Node& in, const std::string& path) {
    if (!in.IsMap()) {
      problems_.add(path, "expected a map of named entries (name: {key: value}), got " + describe(in));
      return std::nullopt;
    }
    YAML::Node out(YAML::NodeType::Map);
    std::set<std::string> seen;
    for (const auto& kv : in) {
      if (!kv.first.IsScalar()) {
        problems_.add(path, "an entry name must be a plain name, got " + describe(kv.first));
        continue;
      }
      const std::string& name = kv.first.Scalar();
      if (!seen.insert(name).second) {
        problems_.add(join(path, name), "duplicate entry; each name may be given once");
        continue;
      }
      out[name] = record(Layers{{&s}, nullptr, {}}, kv.second, join(path, name));
    }
    return out;
  }

  std::optional<YAML::Node> list(const Section& s, const YAML::Node& in, const std::string& path) {
    if (!in.IsSequence()) {
      problems_.add(path, "expected a list of items (- key: value), got " + describe(in));
      return std::nullopt;
    }
    YAML::Node out(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const YAML::Node item = in[i];
      if (s.variant_key.empty()) {
        out.push_back(record(Layers{{&s}, nullptr, {}}, item, indexed(path, i)));
      } else {
        out.push_back(variant_item(s, item, indexed(path, i)));
      }
    }
    return out;
  }

  YAML::Node variant_item(const Section& s, const YAML::Node& item, const std::string& path) {
    if (!item.IsMap()) {
      problems_.add(path, "expected a map of keys with '" + s.variant_key + "', got " + describe(item));
      return YAML::Node(YAML::NodeType::Map);
    }
    std::vector<std::string> names;
    for (const auto& [value, variant] : s.variants) names.push_back(value);
    const std::string key_path = join(path, s.variant_key);
    auto chosen = lookup(item, s.variant_key);
    if (!chosen) {
      problems_.add(key_path, "required key is missing; expected one of: " + comma_list(names));
      return YAML::Node(YAML::NodeType::Map);
    }
    auto it = chosen->IsScalar() ? s.variants.find(chosen->Scalar()) : s.variants.end();
    if (it == s.variants.end()) {
      problems_.add(key_path, not_allowed(s.variant_key, flow_text(*chosen), names));
      return YAML::Node(YAML::NodeType::Map);
    }
    return record(Layers{{&s, it->second.get()}, &s, it->first}, item, path);
  }

  fs::path base_;
  Problems& problems_;
};

// ---- overrides -------------------------------------------------------------------------

/// One step of an override path: a map key or a list index.
struct Step {
  std::string key;
  std::optional<std::size_t> index;
};

std::optional<std::size_t> parse_index(std::string_view digits) {
  std::size_t i = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    return std::nullopt;
  }
  return i;
}

/// "walls[1].normal" -> {walls, [1], normal}; nullopt if it is not of that form.
std::optional<std::vector<Step>> parse_override_path(const std::string& text) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (true) {
    std::size_t end = text.find_first_of(".[]", i);
    if (end == std::string::npos) end = text.size();
    if (end == i) return std::nullopt;
    steps.push_back({text.substr(i, end - i), std::nullopt});
    i = end;
    while (i < text.size() && text[i] == '[') {
      std::size_t close = text.find(']', i);
      if (close == std::string::npos) return std::nullopt;
      auto index = parse_index(std::string_view(text).substr(i + 1, close - i - 1));
      if (!index) return std::nullopt;
      steps.push_back({{}, index});
      i = close + 1;
    }
    if (i == text.size()) return steps;
    if (text[i] != '.') return std::nullopt;
    ++i;
  }
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t");
  auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// `node` is a handle into the tree: assigning to it edits the tree, which is the point.
bool set_at(YAML::Node node, const std::vector<Step>& steps, std::size_t i, const YAML::Node& value,
            const std::string& walked, std::string& why) {
  const Step& step = steps[i];
  const bool last = i + 1 == steps.size();
  if (step.index) {
    const std::size_t k = *step.index;
    if (!node.IsSequence()) {
      why = "'" + walked + "' is not a list";
      return false;
    }
    if (k >= node.size()) {
      const std::size_t n = node.size();
      why = "'" + walked + "' has no item [" + std::to_string(k) + "] (it has " + std::to_string(n) +
            (n == 1 ? " item)" : " items)");
      return false;
    }
    if (last) {
      node[k] = value;
      return true;
    }
    return set_at(node[k], steps, i + 1, value, indexed(walked, k), why);
  }
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap()) {
    why = "'" + walked + "' is not a section (a map of keys)";
    return false;
  }
  if (last) {
    node[step.key] = value;
    return true;
  }
  const std::string next = join(walked, step.key);
  if (!lookup(node, step.key)) {
    if (steps[i + 1].index) {
      why = "there is no list '" + next + "'";
      return false;
    }
    node[step.key] = YAML::Node(YAML::NodeType::Map);
  }
  return set_at(node[step.key], steps, i + 1, value, next, why);
}

void apply_override(YAML::Node& tree, const std::string& text, Problems& problems) {
  const auto eq = text.find('=');
  const std::string key = trim(text.substr(0, eq));
  if (eq == std::string::npos) {
    problems.add(key, "bad override '" + text + "': expected key.path=value");
    return;
  }
  auto steps = parse_override_path(key);
  if (!steps) {
    problems.add(key, "bad override '" + text +
                          "': the key path is not of the form "
                          "a.b[2].c");
    return;
  }
  std::optional<YAML::Node> value;
  try {
    value.emplace(YAML::Load(trim(text.substr(eq + 1))));
  } catch (const YAML::Exception& e) {
    problems.add(key, "bad override '" + text + "': the value is not valid YAML: " + e.msg);
    return;
  }
  std::string why;
  if (!set_at(tree, *steps, 0, *value, "", why)) {
    problems.add(key, "bad override '" + text + "': " + why);
  }
}

// ---- reading ---------------------------------------------------------------------------

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::string where = name;
    if (!e.mark.is_null()) {
      where += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    }
    throw InputError("", where + ": YAML syntax error: " + e.msg);
  }
}

std::string read_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError("", "cannot read deck file '" + file.string() + "': no such file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError("", "cannot read deck file '" + file.string() + "'");
  return text.str();
}

/// `from` merged into `into` where `into` has nothing: maps key by key (recursively),
/// anything else only if absent, so the including deck wins over what it includes.
void merge_missing(YAML::Node into, const YAML::Node& from) {
  for (const auto& kv : from) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node mine = into[key];
    if (!mine.IsDefined() || mine.IsNull())
      into[key] = YAML::Clone(kv.second);
    else if (mine.IsMap() && kv.second.IsMap())
      merge_missing(mine, kv.second);
  }
}

/// The top-level `include:` (a file or a list of files, relative to the deck's folder):
/// each file's mappings (a material file: `materials:` and `bonds:`) are merged in where
/// the deck gives nothing, then the key is removed. One level: an included file may not
/// include others.
void expand_includes(YAML::Node tree, const fs::path& base) {
  if (!tree.IsMap() || !tree["include"].IsDefined()) return;
  const YAML::Node inc = YAML::Clone(tree["include"]);
  tree.remove("include");
  std::vector<std::string> files;
  if (inc.IsScalar()) {
    files.push_back(inc.Scalar());
  } else if (inc.IsSequence()) {
    for (const auto& f : inc) {
      if (!f.IsScalar()) throw InputError("include", "expected file names, got " + describe(f));
      files.push_back(f.Scalar());
    }
  } else {
    throw InputError("include", "expected a file name or a list of file names, got " + describe(inc));
  }
  for (const std::string& name : files) {
    const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : base / name;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError("include", "cannot read '" + file.string() + "': no such file");
    const YAML::Node part = parse_yaml(read_file(file), file.string());
    if (!part.IsMap()) throw InputError("include", "'" + file.string() + "' is not a mapping of deck keys");
    if (part["include"].IsDefined())
      throw InputError("include", "'" + file.string() + "' includes other files: only the deck may include");
    merge_missing(tree, part);
  }
}

YAML::Node resolve(YAML::Node tree, const std::vector<std::string>& overrides, const Section& schema,
                   const fs::path& base) {
  Problems problems;
  if (!tree.IsDefined() || tree.IsNull()) tree.reset(YAML::Node(YAML::NodeType::Map));
  expand_includes(tree, base);
  if (tree.IsMap()) {
    for (const auto& o : overrides) apply_override(tree, o, problems);
  }
  YAML::Node resolved = Validator(base, problems).root(schema, tree);
  if (!problems.empty()) problems.raise();
  return resolved;
}

// ---- typed reads -----------------------------------------------------------------------

[[noreturn]] void mismatch(const std::string& path, const std::string& what, const YAML::Node& n) {
  throw InputError(path, "expected " + what + ", got " + describe(n));
}

template <typename T, typename Parse>
std::vector<T> sequence_of(const YAML::Node& n, const std::string& path, const std::string& what,
                           Parse parse) {
  if (!n.IsSequence()) mismatch(path, what, n);
  std::vector<T> out;
  for (const auto& item : n) {
    auto v = item.IsScalar() ? parse(item.Scalar()) : std::nullopt;
    if (!v) mismatch(path, what, n);
    out.push_back(*v);
  }
  return out;
}

std::optional<std::string> as_text(const std::string& s) { return s; }

}  // namespace

// ---- Deck ------------------------------------------------------------------------------

Deck Deck::load(const fs::path& file, const std::vector<std::string>& overrides,
                const schema::Section& schema) {
  YAML::Node tree = parse_yaml(read_file(file), file.string());
  Deck deck;
  deck.base_dir_ = clean_dir(file.parent_path());
  deck.schema_ = &schema;
  deck.resolved_ = resolve(tree, overrides, schema, deck.base_dir_);
  return deck;
}

Deck Deck::from_string(const std::string& yaml_text, const std::vector<std::string>& overrides,
                       const schema::Section& schema, const fs::path& base_dir) {
  YAML::Node tree = parse_yaml(yaml_text, "<string>");
  Deck deck;
  deck.base_dir_ = clean_dir(base_dir);
  deck.schema_ = &schema;
  deck.resolved_ = resolve(tree, overrides, schema, deck.base_dir_);
  return deck;
}

DeckView Deck::root() const { return DeckView(resolved_, "", base_dir_); }

// ---- DeckView --------------------------------------------------------------------------

DeckView::DeckView(YAML::Node node, std::string path, fs::path base_dir)
    : node_(std::move(node)), path_(std::move(path)), base_dir_(std::move(base_dir)) {}

std::string DeckView::key_path(const std::string& key) const { return join(path_, key); }

bool DeckView::has(const std::string& key) const { return !absent_or_null(lookup(node_, key)); }

namespace {
YAML::Node need(const YAML::Node& node, const std::string& path, const std::string& key) {
  auto v = lookup(node, key);
  if (absent_or_null(v)) throw InputError(join(path, key), "key is missing (it has no default)");
  return *v;
}
}  // namespace

bool DeckView::flag(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  auto b = v.IsScalar() ? parse_bool(v.Scalar()) : std::nullopt;
  if (!b) mismatch(key_path(key), "true or false", v);
  return *b;
}

std::int64_t DeckView::integer(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  auto i = v.IsScalar() ? parse_int(v.Scalar()) : std::nullopt;
  if (!i) mismatch(key_path(key), "an integer", v);
  return *i;
}

double DeckView::real(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  auto r = v.IsScalar() ? parse_real(v.Scalar()) : std::nullopt;
  if (!r) mismatch(key_path(key), "a real number", v);
  return *r;
}

std::string DeckView::str(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  if (!v.IsScalar()) mismatch(key_path(key), "a string", v);
  return v.Scalar();
}

std::string DeckView::str_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? str(key) : fallback;
}

fs::path DeckView::path(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  if (!v.IsScalar() || v.Scalar().empty()) mismatch(key_path(key), "a file path", v);
  return absolute_from(base_dir_, v.Scalar());
}

Vec3 DeckView::vec3(const std::string& key) const {
  const std::string what = "a list of 3 real numbers";
  YAML::Node v = need(node_, path_, key);
  auto r = sequence_of<double>(v, key_path(key), what, parse_real);
  if (r.size() != 3) mismatch(key_path(key), what, v);
  return Vec3(r[0], r[1], r[2]);
}

std::array<bool, 3> DeckView::bool3(const std::string& key) const {
  const std::string what = "a list of 3 booleans (true/false)";
  YAML::Node v = need(node_, path_, key);
  auto b = sequence_of<bool>(v, key_path(key), what, parse_bool);
  if (b.size() != 3) mismatch(key_path(key), what, v);
  return {b[0], b[1], b[2]};
}

std::vector<double> DeckView::reals(const std::string& key) const {
  return sequence_of<double>(need(node_, path_, key), key_path(key), "a list of real numbers", parse_real);
}

std::vector<std::string> DeckView::strings(const std::string& key) const {
  return sequence_of<std::string>(need(node_, path_, key), key_path(key), "a list of strings", as_text);
}

DeckView DeckView::sub(const std::string& key) const {
  YAML::Node v = need(node_, path_, key);
  if (!v.IsMap()) mismatch(key_path(key), "a section (a map of keys)", v);
  return DeckView(v, key_path(key), base_dir_);
}

std::vector<std::pair<std::string, DeckView>> DeckView::entries(const std::string& key) const {
  std::vector<std::pair<std::string, DeckView>> out;
  auto v = lookup(node_, key);
  if (absent_or_null(v)) return out;
  if (!v->IsMap()) mismatch(key_path(key), "a map of named entries", *v);
  for (const auto& kv : *v) {
    const std::string name = kv.first.Scalar();
    out.emplace_back(name, DeckView(kv.second, join(key_path(key), name), base_dir_));
  }
  return out;
}

std::vector<DeckView> DeckView::items(const std::string& key) const {
  std::vector<DeckView> out;
  auto v = lookup(node_, key);
  if (absent_or_null(v)) return out;
  if (!v->IsSequence()) mismatch(key_path(key), "a list of items", *v);
  const YAML::Node& seq = *v;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.emplace_back(seq[i], indexed(key_path(key), i), base_dir_);
  }
  return out;
}

}  // namespace kerf
