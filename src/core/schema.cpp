#include "kerf/core/schema.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "kerf/core/error.hpp"

namespace kerf::schema {
namespace {

// Schema mistakes are programming errors, found the first time the schema is built.
void require_unique(const Section& s, const std::string& name) {
  if (name.empty()) throw Error("schema: empty key in section '" + s.key + "'");
  if (s.find_param(name) != nullptr || s.find_section(name) != nullptr ||
      (!s.variant_key.empty() && name == s.variant_key)) {
    throw Error("schema: key '" + name + "' declared twice in section '" + s.key + "'");
  }
}

Section& add_section(Section& parent, std::string name, Section::Kind kind, std::string doc) {
  require_unique(parent, name);
  auto child = std::make_shared<Section>();
  child->key = std::move(name);
  child->kind = kind;
  child->doc = std::move(doc);
  parent.sections.push_back(child);
  return *child;
}

std::vector<std::string> split_dots(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream in(dotted);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

// Lets callers name a key by its dotted path through sections ("materials.density"):
// item parts (map names, list indices) have no schema of their own, so they are left out.
const Section* walk(const Section& root, const std::vector<std::string>& parts) {
  const Section* s = &root;
  for (std::size_t i = 0; i + 1 < parts.size() && s != nullptr; ++i) {
    s = s->find_section(parts[i]);
  }
  return s;
}

// ---- markdown --------------------------------------------------------------------------

std::string format_bound(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string type_name(const Param& p) {
  switch (p.type) {
    case Type::Bool:
      return "bool";
    case Type::Int:
      return "int";
    case Type::Real:
      return "real";
    case Type::String:
      return "string";
    case Type::Choice:
      return "choice";
    case Type::Vec3:
      return "vec3";
    case Type::Bool3:
      return "bool3";
    case Type::RealList:
      return p.length ? "real list (" + std::to_string(*p.length) + ")" : "real list";
    case Type::StringList:
      return p.length ? "string list (" + std::to_string(*p.length) + ")" : "string list";
    case Type::Path:
      return "path";
  }
  return "?";
}

std::string allowed_text(const Param& p) {
  std::string out;
  if (p.min) out += (p.min_exclusive ? "> " : ">= ") + format_bound(*p.min);
  if (p.max)
    out += (out.empty() ? "" : ", ") + std::string(p.max_exclusive ? "< " : "<= ") + format_bound(*p.max);
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    out += (i == 0 ? "`" : ", `") + p.choices[i] + "`";
  }
  return out;
}

// Table cells must stay on one line and must not contain a bare column separator.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

void table_row(std::ostringstream& md, const std::string& path, const Param& p) {
  std::string def = p.required ? "required" : code(p.default_value);
  md << "| " << code(path) << " | " << type_name(p) << " | " << cell(p.unit) << " | " << cell(def) << " | "
     << cell(allowed_text(p)) << " | " << cell(p.doc) << " |\n";
}

void table_header(std::ostringstream& md) {
  md << "| key path | type | unit | default | allowed | description |\n"
     << "|---|---|---|---|---|---|\n";
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// `prefix` is the path of this record's items ("walls[]"), `heading` what the reader sees.
void record_markdown(std::ostringstream& md, const Section& s, const std::string& prefix,
                     const std::string& heading);

void children_markdown(std::ostringstream& md, const Section& s, const std::string& prefix) {
  for (const auto& sub : s.sections) {
    std::string path = join(prefix, sub->key);
    switch (sub->kind) {
      case Section::Kind::Record:
        record_markdown(md, *sub, path, path);
        break;
      case Section::Kind::NamedMap:
        record_markdown(md, *sub, path + ".<name>", path + ".<name>");
        break;
      case Section::Kind::List:
        record_markdown(md, *sub, path + "[]", path + "[]");
        break;
    }
  }
}

void record_markdown(std::ostringstream& md, const Section& s, const std::string& prefix,
                     const std::string& heading) {
  md << "## `" << (heading.empty() ? "(top level)" : heading) << "`";
  if (s.required) md << " (required)";
  md << "\n\n";
  if (!s.doc.empty()) md << s.doc << "\n\n";
  bool has_rows = !s.params.empty() || !s.variant_key.empty();
  if (has_rows) {
    table_header(md);
    if (!s.variant_key.empty()) {
      Param key;
      key.key = s.variant_key;
      key.type = Type::Choice;
      key.required = true;
      key.doc = "selects which kind of item this is; see the tables below";
      for (const auto& [value, variant] : s.variants) key.choices.push_back(value);
      table_row(md, join(prefix, key.key), key);
    }
    for (const auto& p : s.params) table_row(md, join(prefix, p.key), p);
    md << "\n";
  }
  children_markdown(md, s, prefix);
  for (const auto& [value, variant] : s.variants) {
    // Variant keys live in the same item as the list's own keys, so their paths share
    // the list's prefix; only the heading says which variant they belong to.
    std::string vheading = prefix + " (" + s.variant_key + ": " + value + ")";
    md << "## `" << vheading << "`\n\n";
    if (!variant->doc.empty()) md << variant->doc << "\n\n";
    if (!variant->params.empty()) {
      table_header(md);
      for (const auto& p : variant->params) table_row(md, join(prefix, p.key), p);
      md << "\n";
    }
    children_markdown(md, *variant, prefix);
  }
}

std::size_t common_prefix(const std::string& a, const std::string& b) {
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n]) ++n;
  return n;
}

}  // namespace

Param& Section::param(std::string name, Type type) {
  require_unique(*this, name);
  Param p;
  p.key = std::move(name);
  p.type = type;
  params.push_back(std::move(p));
  return params.back();
}

Section& Section::record(std::string name, std::string text) {
  return add_section(*this, std::move(name), Kind::Record, std::move(text));
}

Section& Section::named_map(std::string name, std::string text) {
  return add_section(*this, std::move(name), Kind::NamedMap, std::move(text));
}

Section& Section::list(std::string name, std::string text) {
  return add_section(*this, std::move(name), Kind::List, std::move(text));
}

Section& Section::variant_list(std::string name, std::string by, std::string text) {
  if (by.empty()) throw Error("schema: variant list '" + name + "' needs a variant key");
  Section& s = add_section(*this, std::move(name), Kind::List, std::move(text));
  s.variant_key = std::move(by);
  return s;
}

Section& Section::variant(std::string value, std::string text) {
  if (kind != Kind::List || variant_key.empty()) {
    throw Error("schema: variant '" + value + "' added to '" + key + "', which is not a variant list");
  }
  if (value.empty() || variants.count(value) != 0) {
    throw Error("schema: variant '" + value + "' of '" + key + "' is empty or declared twice");
  }
  auto v = std::make_shared<Section>();
  v->key = value;
  v->doc = std::move(text);
  variants.emplace(std::move(value), v);
  return *v;
}

const Param* Section::find_param(const std::string& name) const {
  if (name.find('.') != std::string::npos) {
    auto parts = split_dots(name);
    const Section* s = walk(*this, parts);
    return s == nullptr ? nullptr : s->find_param(parts.back());
  }
  auto it = std::find_if(params.begin(), params.end(), [&](const Param& p) { return p.key == name; });
  return it == params.end() ? nullptr : &*it;
}

const Section* Section::find_section(const std::string& name) const {
  if (name.find('.') != std::string::npos) {
    auto parts = split_dots(name);
    const Section* s = walk(*this, parts);
    return s == nullptr ? nullptr : s->find_section(parts.back());
  }
  auto it = std::find_if(sections.begin(), sections.end(), [&](const auto& s) { return s->key == name; });
  return it == sections.end() ? nullptr : it->get();
}

std::string to_markdown(const Section& root, const std::string& title) {
  std::ostringstream md;
  md << "# " << title << "\n\n";
  if (!root.doc.empty()) md << root.doc << "\n\n";
  if (!root.params.empty()) {
    md << "## Top-level keys\n\n";
    table_header(md);
    for (const auto& p : root.params) table_row(md, p.key, p);
    md << "\n";
  }
  children_markdown(md, root, "");
  return md.str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Two rolling rows of the Levenshtein table: keys are short, this is plenty fast.
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::optional<std::string> best;
  std::size_t best_d = 0, best_prefix = 0;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    // Replacing every character is no typo: "ab" should not suggest "xy".
    if (d > limit || d >= std::max(word.size(), c.size())) continue;
    // Levenshtein counts a swap of two letters as 2, so ties are common ("edn" is 2 from
    // both "end" and "dt"); typos rarely hit the first letters, so prefer a shared start.
    std::size_t prefix = common_prefix(word, c);
    if (!best || d < best_d || (d == best_d && prefix > best_prefix)) {
      best = c;
      best_d = d;
      best_prefix = prefix;
    }
  }
  return best;
}

}  // namespace kerf::schema
