// Scenario → TOML (the resolved scenario, every value explicit) and the key reference (Markdown
// and annotated TOML), both from the keys' declarations (schema::Visitor).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"
#include "key_walker.hpp"

namespace afsmc::io {

namespace {

std::string toml_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);  // shortest round-trip representation
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_array(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + toml_number(v[i]);
  return out + "]";
}

std::string toml_pairs(const std::vector<std::pair<double, double>>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out +=
        fmt::format("{}[{}, {}]", i ? ", " : "", toml_number(v[i].first), toml_number(v[i].second));
  return out + "]";
}

std::string bound_text(const schema::Bound& b) {
  const auto n = [](double x) { return schema::shortest(x); };
  const bool lo = std::isfinite(b.lo), hi = std::isfinite(b.hi);
  std::string text;
  if (lo && hi)
    text =
        fmt::format("{}{}, {}{}", b.lo_open ? "(" : "[", n(b.lo), n(b.hi), b.hi_open ? ")" : "]");
  else if (lo)
    text = fmt::format("{} {}", b.lo_open ? ">" : ">=", n(b.lo));
  else if (hi)
    text = fmt::format("{} {}", b.hi_open ? "<" : "<=", n(b.hi));
  else
    text = b.infinity_allowed ? "any number" : "finite";
  if (b.infinity_allowed) text += lo || hi ? ", or inf" : " or ±inf";
  return text;
}

std::string choice_list(std::span<const schema::Choice> choices) {
  std::string out;
  for (const auto& c : choices)
    out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", c.name);
  return out;
}

//! A table of the output: its own key lines, then its sub-tables.
struct TomlTable {
  std::string path;
  bool commented = false;  // an annotated table that exists only under a condition
  std::string doc;
  std::string lines;
  std::vector<std::unique_ptr<TomlTable>> children;

  TomlTable& child(std::string_view key, std::string child_doc, bool is_commented) {
    auto t = std::make_unique<TomlTable>();
    t->path = path.empty() ? std::string(key) : path + "." + std::string(key);
    t->doc = std::move(child_doc);
    t->commented = is_commented;
    children.push_back(std::move(t));
    return *children.back();
  }

  void emit(std::string& out, bool annotate) const {
    if (!path.empty()) {
      out += '\n';
      if (annotate && !doc.empty()) out += fmt::format("# {}\n", doc);
      out += fmt::format("{}[{}]\n", commented ? "# " : "", path);
    }
    out += lines;
    for (const auto& c : children)
      c->emit(out, annotate);
  }
};

//! Writes the values as TOML. Annotated (the key reference as a file): each key with its doc,
//! unit and accepted values as a comment, and the keys of other conditions commented out.
class TomlWriter final : public schema::Visitor {
 public:
  TomlWriter(TomlTable& table, bool annotate, bool inactive = false, std::string condition = {})
      : table_(table), annotate_(annotate), inactive_(inactive), condition_(std::move(condition)) {}

  void number(std::string_view key, double& value, const schema::Key& meta) override {
    line(key, toml_number(value), meta, bound_text(meta.bound));
  }
  void integer(std::string_view key, std::int64_t& value, std::int64_t lo, std::int64_t hi,
               const schema::Key& meta) override {
    line(key, fmt::format("{}", value), meta, fmt::format("integer in [{}, {}]", lo, hi));
  }
  void boolean(std::string_view key, bool& value, const schema::Key& meta) override {
    line(key, value ? "true" : "false", meta, "true or false");
  }
  void text(std::string_view key, std::string& value, const schema::Key& meta) override {
    line(key, quoted_string(value), meta, "text");
  }
  void choice(std::string_view key, std::size_t& index, std::span<const schema::Choice> choices,
              const schema::Key& meta) override {
    line(key, quoted_string(choices[index].name), meta, "one of " + choice_list(choices));
  }
  void numbers(std::string_view key, std::vector<double>& values,
               const schema::Key& meta) override {
    if (values.empty() && !annotate_) return;  // absent = the default (an empty list)
    line(key, toml_array(values), meta, "each " + bound_text(meta.bound));
  }
  void pairs(std::string_view key, std::vector<std::pair<double, double>>& values,
             const schema::Bound& /*first*/, const schema::Key& meta) override {
    line(key, toml_pairs(values), meta, "pairs [t, value]");
  }
  void named_numbers(std::string_view key, std::vector<std::pair<std::string, double>>& values,
                     std::span<const std::string_view> /*names*/, std::string_view /*item*/,
                     const schema::Key& meta) override {
    TomlTable& t = table_.child(key, std::string(meta.doc), inactive_);
    for (const auto& [name, value] : values)
      t.lines += fmt::format("{}{} = {}\n", inactive_ ? "# " : "", name, toml_number(value));
  }
  void table(std::string_view key, std::string_view doc, const Body& body) override {
    if (inactive_ && !annotate_) return;
    TomlWriter sub(table_.child(key, std::string(doc), inactive_), annotate_, inactive_,
                   condition_);
    body(sub);
  }
  void optional_table(std::string_view key, bool& present, std::string_view doc,
                      const Body& body) override {
    if (!present && !annotate_) return;
    const bool off = inactive_ || !present;
    TomlWriter sub(table_.child(key, std::string(doc) + (present ? "" : " (optional table)"), off),
                   annotate_, off, present ? condition_ : "the table is given");
    body(sub);
  }
  void when(bool active, std::string_view condition, const std::function<void()>& body) override {
    if (active || inactive_) {
      if (active || annotate_) body();
      return;
    }
    if (!annotate_) return;
    inactive_ = true;
    condition_ = condition;
    body();
    inactive_ = false;
    condition_.clear();
  }
  void check(bool /*ok*/, std::string_view /*key*/, std::string_view /*message*/) override {}

 private:
  void line(std::string_view key, const std::string& value, const schema::Key& meta,
            const std::string& accepted) {
    if (inactive_ && !annotate_) return;
    if (annotate_) {
      std::string note = std::string(meta.doc);
      if (!meta.unit.empty()) note += fmt::format(" [{}]", meta.unit);
      note += fmt::format("; {}", accepted);
      if (!meta.default_from.empty()) note += fmt::format("; default: {}", meta.default_from);
      if (inactive_) note += fmt::format("; only when {}", condition_);
      table_.lines += fmt::format("# {}\n", note);
    }
    table_.lines += fmt::format("{}{} = {}\n", inactive_ ? "# " : "", key, value);
  }

  TomlTable& table_;
  bool annotate_;
  bool inactive_;
  std::string condition_;
};

//! One row of the key reference.
struct KeyRow {
  std::string key, type, unit, default_value, accepted, doc;
};
struct Section {
  std::string path, doc;
  std::vector<KeyRow> rows;
};

//! Collects every key (whatever the conditions) with its declaration and default.
class DocCollector final : public schema::Visitor {
 public:
  DocCollector(std::vector<Section>& sections, std::size_t section, std::string condition = {})
      : sections_(sections), section_(section), condition_(std::move(condition)) {}

  void number(std::string_view key, double& value, const schema::Key& meta) override {
    row(key, "number", meta,
        meta.default_from.empty() ? toml_number(value) : fmt::format("= `{}`", meta.default_from),
        bound_text(meta.bound));
  }
  void integer(std::string_view key, std::int64_t& value, std::int64_t lo, std::int64_t hi,
               const schema::Key& meta) override {
    row(key, "integer", meta, fmt::format("{}", value), fmt::format("[{}, {}]", lo, hi));
  }
  void boolean(std::string_view key, bool& value, const schema::Key& meta) override {
    row(key, "boolean", meta, value ? "true" : "false", "true, false");
  }
  void text(std::string_view key, std::string& value, const schema::Key& meta) override {
    row(key, "string", meta, quoted_string(value), "UTF-8 text");
  }
  void choice(std::string_view key, std::size_t& index, std::span<const schema::Choice> choices,
              const schema::Key& meta) override {
    row(key, "string", meta, quoted_string(choices[index].name), choice_list(choices));
  }
  void numbers(std::string_view key, std::vector<double>& values,
               const schema::Key& meta) override {
    row(key, "list of numbers", meta, toml_array(values), "each " + bound_text(meta.bound));
  }
  void pairs(std::string_view key, std::vector<std::pair<double, double>>& values,
             const schema::Bound& first, const schema::Key& meta) override {
    row(key, "list of pairs", meta, toml_pairs(values),
        fmt::format("[a, b]: a {}, b {}", bound_text(first), bound_text(meta.bound)));
  }
  void named_numbers(std::string_view key, std::vector<std::pair<std::string, double>>& values,
                     std::span<const std::string_view> names, std::string_view /*item*/,
                     const schema::Key& meta) override {
    row(key, "table of numbers", meta, values.empty() ? "{}" : "…",
        fmt::format("{} names, each {}", names.size(), bound_text(meta.bound)));
  }
  // A sub-table's section says under which condition it exists; its rows then say only what
  // holds within it.
  void table(std::string_view key, std::string_view doc, const Body& body) override {
    DocCollector sub(sections_, add(key, doc));
    body(sub);
  }
  void optional_table(std::string_view key, bool& /*present*/, std::string_view doc,
                      const Body& body) override {
    DocCollector sub(sections_, add(key, std::string(doc) + "; an optional table"));
    body(sub);
  }
  void when(bool /*active*/, std::string_view condition,
            const std::function<void()>& body) override {
    const std::string outer = condition_;
    condition_ = outer.empty() ? std::string(condition) : outer + ", " + std::string(condition);
    body();
    condition_ = outer;
  }
  void check(bool /*ok*/, std::string_view /*key*/, std::string_view /*message*/) override {}

 private:
  std::size_t add(std::string_view key, std::string_view doc) {
    const std::string& parent = sections_[section_].path;
    std::string d(doc);
    if (!condition_.empty()) d += fmt::format("; only when {}", condition_);
    sections_.push_back(
        {parent.empty() ? std::string(key) : parent + "." + std::string(key), d, {}});
    return sections_.size() - 1;
  }
  void row(std::string_view key, std::string type, const schema::Key& meta,
           std::string default_value, std::string accepted) {
    std::string doc(meta.doc);
    if (!condition_.empty()) doc += fmt::format(" (only when {})", condition_);
    sections_[section_].rows.push_back({std::string(key), std::move(type), std::string(meta.unit),
                                        std::move(default_value), std::move(accepted),
                                        std::move(doc)});
  }

  std::vector<Section>& sections_;
  std::size_t section_;
  std::string condition_;
};

}  // namespace

namespace {

//! Finds the number at one dotted key path among the active keys.
class NumberFinder final : public KeyWalker {
 public:
  explicit NumberFinder(std::string_view key) : key_(key) {}
  std::optional<double> found;

  void number(std::string_view key, double& value, const schema::Key&) override {
    if (path(key) == key_) found = value;
  }
  void named_numbers(std::string_view key, std::vector<std::pair<std::string, double>>& values,
                     std::span<const std::string_view>, std::string_view,
                     const schema::Key&) override {
    for (const auto& [name, value] : values)
      if (path(key) + "." + name == key_) found = value;
  }
  void table(std::string_view key, std::string_view, const Body& body) override {
    prefix_.emplace_back(key);
    body(*this);
    prefix_.pop_back();
  }

 private:
  [[nodiscard]] std::string path(std::string_view key) const {
    std::string p;
    for (const std::string& t : prefix_)
      p += t + ".";
    return p + std::string(key);
  }
  std::string key_;
  std::vector<std::string> prefix_;
};

}  // namespace

std::optional<double> number_at(const Scenario& scenario, std::string_view key) {
  Scenario s = scenario;  // the visitor takes references; nothing is changed
  NumberFinder finder(key);
  describe(finder, s);
  return finder.found;
}

std::string to_toml(const Scenario& scenario) {
  Scenario s = scenario;  // the visitor takes references; nothing is changed
  TomlTable root;
  TomlWriter w(root, false);
  describe(w, s);
  std::string out = "# afsmc scenario, resolved: every value explicit (defaults included).\n";
  root.emit(out, false);
  return out;
}

std::string schema_toml(PlantId plant) {
  Scenario s;
  s.plant = plant;
  TomlTable root;
  TomlWriter w(root, true);
  describe(w, s);
  std::string out =
      "# afsmc scenario keys: every key at its default, with its meaning, unit and accepted\n"
      "# values (`afsmc schema --format toml [--plant NAME]`). Keys that exist only under a "
      "condition are\n"
      "# commented out.\n";
  root.emit(out, true);
  return out;
}

namespace {

std::vector<Section> key_sections(PlantId plant) {
  Scenario s;
  s.plant = plant;
  std::vector<Section> sections{{"", "top level", {}}};
  DocCollector d(sections, 0);
  describe(d, s);
  return sections;
}

// `text` in lines of at most `width` characters (counted as UTF-8 code points), each after
// `indent` spaces.
std::string wrapped(std::string_view text, std::size_t indent, std::size_t width) {
  const auto length = [](std::string_view w) {
    return static_cast<std::size_t>(std::count_if(
        w.begin(), w.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
  };
  std::string out(indent, ' ');
  std::size_t column = indent;
  for (const std::string& word : split(text, ' ')) {
    if (word.empty()) continue;
    if (column > indent && column + 1 + length(word) > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    }
    if (column > indent) {
      out += ' ';
      ++column;
    }
    out += word;
    column += length(word);
  }
  return out + "\n";
}

}  // namespace

KeyWords key_words(PlantId plant, std::string_view key) {
  KeyWords w;
  for (const Section& section : key_sections(plant))
    for (const KeyRow& r : section.rows)
      if ((section.path.empty() ? r.key : section.path + "." + r.key) == key) w.unit = r.unit;
  // The unit a key's name spells at its end (mean_mps, time_constant_s, r_deg_s_sqrt_s).
  static constexpr std::array<std::string_view, 9> kUnitWords{"mps", "deg", "rad",  "s", "m",
                                                              "hz",  "per", "sqrt", "n"};
  std::vector<std::string> words;
  for (const std::string& part : split(std::string(key), '.'))
    for (const std::string& word : split(part, '_'))
      if (!word.empty()) words.push_back(word);
  const std::size_t table_words = static_cast<std::size_t>(
      std::count(key.begin(), key.end(), '.'));  // at least one word per table
  while (words.size() > table_words + 1 &&
         std::find(kUnitWords.begin(), kUnitWords.end(), words.back()) != kUnitWords.end())
    words.pop_back();
  for (const std::string& word : words)
    w.words += (w.words.empty() ? "" : " ") + word;
  return w;
}

std::vector<std::string> schema_tables(PlantId plant) {
  std::vector<std::string> tables;
  for (const Section& section : key_sections(plant))
    if (!section.rows.empty()) tables.push_back(section.path);
  return tables;
}

std::string schema_text(PlantId plant, std::string_view prefix, int width) {
  const auto w = static_cast<std::size_t>(std::max(width, 40));
  std::string out;
  for (const Section& section : key_sections(plant)) {
    std::string rows;
    for (const KeyRow& r : section.rows) {
      const std::string path = section.path.empty() ? r.key : section.path + "." + r.key;
      if (!path.starts_with(prefix)) continue;
      rows += fmt::format("  {}  {}{}, default {}, accepted {}\n", path, r.type,
                          r.unit.empty() ? "" : " [" + r.unit + "]", r.default_value, r.accepted);
      rows += wrapped(r.doc, 6, w);
    }
    if (rows.empty()) continue;
    out += (out.empty() ? "" : "\n") +
           (section.path.empty() ? std::string("top level")
                                 : "[" + section.path + "]: " + section.doc) +
           "\n" + rows;
  }
  return out;
}

std::string schema_markdown(PlantId plant) {
  const std::vector<Section> sections = key_sections(plant);
  std::string out;
  for (const Section& section : sections) {
    if (section.rows.empty()) continue;
    out += section.path.empty() ? fmt::format("#### Top level\n\n")
                                : fmt::format("#### `[{}]`: {}\n\n", section.path, section.doc);
    out += "| key | type | unit | default | accepted | meaning |\n|---|---|---|---|---|---|\n";
    for (const KeyRow& r : section.rows)
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", r.key, r.type, md_cell(r.unit),
                         md_cell(r.default_value), md_cell(r.accepted), md_cell(r.doc));
    out += '\n';
  }
  return out;
}

}  // namespace afsmc::io
