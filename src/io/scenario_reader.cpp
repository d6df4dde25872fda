// Scenario files: TOML (toml++) → afsmc::Scenario, through the declarations of the keys
// (schema::Visitor). Every error names the file (or the --set argument), line, column and the
// full key path.
#include <fmt/format.h>

#include <stdexcept>

// toml++ 3.3 has two known paths to undefined behaviour (upstream marzer/tomlplusplus #190, #295,
// fixed after 3.3 by PR #305): "[\n" fails an internal assertion, and a non-ASCII character
// outside a string ("a = 1¡") reaches __builtin_unreachable in its Unicode tables. It is
// compiled here, header-only, with its assertions made errors the reader reports (in the shared
// library Debian ships they are compiled out), and the text is checked first for non-ASCII
// characters outside strings and comments (never valid TOML 1.0), so that toml++ never classifies
// one. docs/decisions.md.
namespace afsmc::io::detail {
struct TomlInternalError : std::logic_error {
  using std::logic_error::logic_error;
};
[[noreturn]] inline void toml_internal_error(const char* what) {
  throw TomlInternalError(what);
}
}  // namespace afsmc::io::detail
#define TOML_HEADER_ONLY 1
#define TOML_EXCEPTIONS 1
#include <toml++/impl/preprocessor.h>
#undef TOML_ASSERT
#define TOML_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::afsmc::io::detail::toml_internal_error("assertion " #expr))
#undef TOML_ASSERT_ASSUME
#define TOML_ASSERT_ASSUME(expr) TOML_ASSERT(expr)
#undef TOML_UNREACHABLE
#define TOML_UNREACHABLE ::afsmc::io::detail::toml_internal_error("an unreachable point")
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "afsmc/make_run.hpp"
#include "afsmc/text/did_you_mean.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

std::string format_error(const std::string& file, int line, int column, const std::string& key,
                         const std::string& message) {
  if (line <= 0) return fmt::format("{}: {}: {}", file, key, message);
  return fmt::format("{}:{}:{}: {}: {}", file, line, column, key, message);
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             const std::string& message)
    : std::runtime_error(format_error(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(message) {}

ScenarioError SourceMap::error(const std::string& key, const std::string& message) const {
  // The key itself, else the nearest enclosing key ("a.b[2]" → "a.b" → "a").
  std::string k = key;
  while (!k.empty()) {
    if (const auto it = keys.find(k); it != keys.end())
      return {it->second.file, it->second.line, it->second.column, key, message};
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) break;
    k.resize(cut);
  }
  return {file, 0, 0, key, message};
}

namespace {

constexpr const char* kSetPrefix = "--set ";

//! The values read so far (full key paths): what derived defaults are taken from; and which keys
//! a --set gave (a value it inserts as plain text carries no source of its own).
struct Reading {
  std::string file;
  SourceMap* sources = nullptr;
  std::map<std::string, double, std::less<>> numbers;
  std::map<std::string, std::string, std::less<>> set_by;  // key path → "--set KEY=VALUE"
};

Source source_of(const toml::source_region& where, const std::string& file) {
  const std::string path = where.path ? *where.path : file;
  if (path.rfind(kSetPrefix, 0) == 0) return {path, 0, 0};  // a --set argument
  return {path, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column)};
}

[[noreturn]] void fail_at(const Source& s, const std::string& key, const std::string& message) {
  throw ScenarioError(s.file, s.line, s.column, key, message);
}

// Where a key stands: its own position, or, for a key that --set inserted (keys made from text
// carry no source), the position of its value.
const toml::source_region& where(const toml::key& k, const toml::node& value) {
  return k.source().path ? k.source() : value.source();
}

std::string_view type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

std::string bound_text(const schema::Bound& b) {
  const auto n = [](double x) { return schema::shortest(x); };
  const bool lo = std::isfinite(b.lo), hi = std::isfinite(b.hi);
  std::string text;
  if (lo && hi)
    text = fmt::format("in {}{}, {}{}", b.lo_open ? "(" : "[", n(b.lo), n(b.hi),
                       b.hi_open ? ")" : "]");
  else if (lo)
    text = fmt::format("{} {}", b.lo_open ? ">" : ">=", n(b.lo));
  else if (hi)
    text = fmt::format("{} {}", b.hi_open ? "<" : "<=", n(b.hi));
  else
    text = "finite";
  if (b.infinity_allowed) text += " (or inf)";
  return text;
}

//! Why `x` is not admitted by `b`, or nullopt.
std::optional<std::string> bound_problem(double x, const schema::Bound& b) {
  if (b.admits(x)) return std::nullopt;
  if (std::isnan(x)) return std::string("must be a number, got nan");
  return fmt::format("must be {}, got {}", bound_text(b), schema::shortest(x));
}

// RFC 3629: no overlong forms, no surrogates, nothing beyond U+10FFFF.
bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // bounds of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      lo = c == 0xE0 ? 0xA0 : lo;
      hi = c == 0xED ? 0x9F : hi;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      lo = c == 0xF0 ? 0x90 : lo;
      hi = c == 0xF4 ? 0x8F : hi;
    } else {
      return false;
    }
    if (s.size() - i <= n) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

//! Reads the keys of one table as its declaration visits them; finish() rejects the others.
class TomlReader final : public schema::Visitor {
 public:
  TomlReader(const toml::table& table, std::string prefix, Reading& reading)
      : table_(table), prefix_(std::move(prefix)), reading_(reading) {}

  void number(std::string_view key, double& value, const schema::Key& meta) override {
    const toml::node* n = take(key);
    if (inactive_) return;
    const std::string path = full(key);
    if (n == nullptr) {
      if (!meta.default_from.empty()) {
        const auto from = reading_.numbers.find(meta.default_from);
        if (from != reading_.numbers.end()) {
          value = from->second;
          const std::string origin(meta.default_from);
          if (const auto problem = bound_problem(value, meta.bound))
            throw reading_.sources->error(
                origin,
                fmt::format("{} (it is the value of {}, which defaults to it)", *problem, path));
          if (const auto it = reading_.sources->keys.find(origin);
              it != reading_.sources->keys.end())
            reading_.sources->keys[path] = it->second;
        }
      }
      reading_.numbers[path] = value;
      return;
    }
    if (!n->is_number()) fail(key, fmt::format("expected a number, got {}", type_name(*n)));
    const double v = n->value<double>().value_or(std::nan(""));
    if (const auto problem = bound_problem(v, meta.bound)) fail(key, *problem);
    value = v;
    reading_.numbers[path] = v;
  }

  void integer(std::string_view key, std::int64_t& value, std::int64_t lo, std::int64_t hi,
               const schema::Key& /*meta*/) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    if (!n->is_integer()) fail(key, fmt::format("expected an integer, got {}", type_name(*n)));
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) fail(key, fmt::format("must be in [{}, {}], got {}", lo, hi, v));
    value = v;
  }

  void boolean(std::string_view key, bool& value, const schema::Key& /*meta*/) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    if (!n->is_boolean()) fail(key, fmt::format("expected true or false, got {}", type_name(*n)));
    value = n->as_boolean()->get();
  }

  void text(std::string_view key, std::string& value, const schema::Key& /*meta*/) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    if (!n->is_string()) fail(key, fmt::format("expected a string, got {}", type_name(*n)));
    const std::string& s = n->as_string()->get();
    if (!valid_utf8(s)) fail(key, "is not valid UTF-8");
    value = s;
  }

  void choice(std::string_view key, std::size_t& index, std::span<const schema::Choice> choices,
              const schema::Key& /*meta*/) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    if (!n->is_string())
      fail(key, fmt::format("expected one of {}, got {}", list(choices), type_name(*n)));
    const std::string& v = n->as_string()->get();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (choices[i].name == v) {
        index = i;
        return;
      }
    }
    const std::string hint =
        did_you_mean(v, choices, [](const schema::Choice& c) { return c.name; });
    fail(key, fmt::format("\"{}\" is not one of {}{}", v, list(choices),
                          hint.empty() ? "" : fmt::format("; did you mean \"{}\"?", hint)));
  }

  void numbers(std::string_view key, std::vector<double>& values,
               const schema::Key& meta) override {
    const toml::array* a = array(key);
    if (a == nullptr) return;
    std::vector<double> out;
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(element(*a->get(i), fmt::format("{}[{}]", key, i), meta.bound));
    values = std::move(out);
  }

  void pairs(std::string_view key, std::vector<std::pair<double, double>>& values,
             const schema::Bound& first, const schema::Key& meta) override {
    const toml::array* a = array(key);
    if (a == nullptr) return;
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string name = fmt::format("{}[{}]", key, i);
      const toml::array* pair = e.as_array();
      const Source at = source_of(e.source(), reading_.file);
      if (pair == nullptr || pair->size() != 2)
        fail_at(at, full(name), fmt::format("expected a pair [a, b], got {}", type_name(e)));
      reading_.sources->keys[full(name)] = at;
      out.emplace_back(element(*pair->get(0), name + "[0]", first),
                       element(*pair->get(1), name + "[1]", meta.bound));
    }
    values = std::move(out);
  }

  void named_numbers(std::string_view key, std::vector<std::pair<std::string, double>>& values,
                     std::span<const std::string_view> names, std::string_view item,
                     const schema::Key& meta) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    const toml::table* t = n->as_table();
    if (t == nullptr) fail(key, fmt::format("expected a table, got {}", type_name(*n)));
    record(key, *n);
    std::vector<std::pair<std::string, double>> out;
    for (auto&& [k, node] : *t) {
      const std::string_view name = k.str();
      const std::string path = full(key) + "." + std::string(name);
      const Source at = this->at(key, where(k, node));
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        const std::string hint = did_you_mean(name, names);
        fail_at(at, path,
                fmt::format("unknown {}{}", item,
                            hint.empty() ? "" : fmt::format("; did you mean \"{}\"?", hint)));
      }
      if (!node.is_number())
        fail_at(at, path, fmt::format("expected a number, got {}", type_name(node)));
      const double v = node.value<double>().value_or(std::nan(""));
      if (const auto problem = bound_problem(v, meta.bound)) fail_at(at, path, *problem);
      reading_.sources->keys[path] = at;
      out.emplace_back(std::string(name), v);
    }
    values = std::move(out);
  }

  void table(std::string_view key, std::string_view /*doc*/, const Body& body) override {
    const toml::node* n = take(key);
    if (inactive_) return;
    static const toml::table kEmpty;
    const toml::table* t = &kEmpty;
    if (n != nullptr) {
      t = n->as_table();
      if (t == nullptr) fail(key, fmt::format("expected a table, got {}", type_name(*n)));
      record(key, *n);
    }
    TomlReader sub(*t, full(key), reading_);
    body(sub);
    sub.finish();
  }

  void optional_table(std::string_view key, bool& present, std::string_view /*doc*/,
                      const Body& body) override {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return;
    const toml::table* t = n->as_table();
    if (t == nullptr) fail(key, fmt::format("expected a table, got {}", type_name(*n)));
    record(key, *n);
    present = true;
    TomlReader sub(*t, full(key), reading_);
    body(sub);
    sub.finish();
  }

  void when(bool active, std::string_view condition, const std::function<void()>& body) override {
    if (active || inactive_) {
      body();
      return;
    }
    // Only note the keys, and under which condition they exist.
    inactive_ = true;
    condition_ = condition;
    body();
    inactive_ = false;
  }

  //! `key` may be a path below this table ("depth.fixed.deflection_deg"): the error stands where
  //! that key was given, else at this table.
  void check(bool ok, std::string_view key, std::string_view message) override {
    if (ok || inactive_) return;
    if (key.find('.') != std::string_view::npos) {
      const std::string path = full(key);
      const auto it = reading_.sources->keys.find(path);
      if (it != reading_.sources->keys.end()) fail_at(it->second, path, std::string(message));
      fail_at(source_of(table_.source(), reading_.file), path, std::string(message));
    }
    fail(key, std::string(message));
  }

  //! Every key of the table that no declaration asked for is an error: one that exists only under
  //! another condition says so, the others get a did-you-mean.
  void finish() const {
    for (auto&& [k, v] : table_) {
      const std::string_view name = k.str();
      if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
      const Source at = this->at(name, where(k, v));
      const auto other = std::find_if(conditional_.begin(), conditional_.end(),
                                      [&](const auto& c) { return c.first == name; });
      if (other != conditional_.end())
        fail_at(at, full(name),
                fmt::format("not used here: it exists only when {}", other->second));
      std::vector<std::string_view> names(known_.begin(), known_.end());
      for (const auto& c : conditional_)
        names.push_back(c.first);
      const std::string hint = did_you_mean(name, names);
      fail_at(at, full(name),
              hint.empty() ? std::string("unknown key")
                           : fmt::format("unknown key; did you mean \"{}\"?", hint));
    }
  }

 private:
  [[nodiscard]] std::string full(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }

  // The node of `key` (nullptr if absent), noting the key as declared (or as conditional).
  const toml::node* take(std::string_view key) {
    if (inactive_) {
      conditional_.emplace_back(std::string(key), condition_);
      return nullptr;
    }
    known_.emplace_back(key);
    const toml::node* n = table_.get(key);
    if (n != nullptr) record(key, *n);
    return n;
  }

  // Where the value of `key` (a key of this table, or an element "b0[2]") came from.
  [[nodiscard]] Source at(std::string_view key, const toml::source_region& where) const {
    if (!where.path) {
      const auto set = reading_.set_by.find(full(key));
      if (set != reading_.set_by.end()) return {set->second, 0, 0};
    }
    return source_of(where, reading_.file);
  }

  void record(std::string_view key, const toml::node& n) {
    reading_.sources->keys[full(key)] = at(key, n.source());
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const {
    const toml::node* n = table_.get(key);
    fail_at(n ? at(key, n->source()) : source_of(table_.source(), reading_.file), full(key),
            message);
  }

  const toml::array* array(std::string_view key) {
    const toml::node* n = take(key);
    if (inactive_ || n == nullptr) return nullptr;
    const toml::array* a = n->as_array();
    if (a == nullptr) fail(key, fmt::format("expected an array, got {}", type_name(*n)));
    return a;
  }

  double element(const toml::node& e, const std::string& name, const schema::Bound& bound) {
    const Source at = source_of(e.source(), reading_.file);
    if (!e.is_number())
      fail_at(at, full(name), fmt::format("expected a number, got {}", type_name(e)));
    const double v = e.value<double>().value_or(std::nan(""));
    if (const auto problem = bound_problem(v, bound)) fail_at(at, full(name), *problem);
    reading_.sources->keys[full(name)] = at;
    return v;
  }

  static std::string list(std::span<const schema::Choice> choices) {
    std::string out;
    for (const auto& c : choices)
      out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", c.name);
    return out;
  }

  const toml::table& table_;
  std::string prefix_;
  Reading& reading_;
  std::vector<std::string> known_;
  std::vector<std::pair<std::string, std::string>> conditional_;  // key, condition
  bool inactive_ = false;
  std::string condition_;
};

// TOML 1.0 has non-ASCII characters only in strings and comments: the first one elsewhere is a
// syntax error, reported here before toml++ sees it (see the top of this file).
void check_ascii_outside_strings(std::string_view text, std::string_view source) {
  int line = 1, column = 1;
  std::size_t i = 0;
  const auto advance = [&](std::size_t n) {
    for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
        ++column;  // one per code point
      }
    }
  };
  const auto starts = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  // Skips to just past `close` (a string's end), honouring backslash escapes when `escapes`;
  // a single-line string also ends at a line break (toml++ then reports it).
  const auto skip_string = [&](std::string_view close, bool escapes, bool multiline) {
    while (i < text.size()) {
      if (escapes && text[i] == '\\') {
        advance(2);
      } else if (starts(close)) {
        advance(close.size());
        return;
      } else if (!multiline && text[i] == '\n') {
        return;
      } else {
        advance(1);
      }
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    // In a bare key or value a quote opens no string for toml++ ("a = 1'¡'"): it is skipped as
    // any other ASCII character (the last branch).
    const bool opens = (c != '"' && c != '\'') || i == 0 ||
                       std::string_view("\t\n\r =[{,.").find(text[i - 1]) != std::string_view::npos;
    if (c == '#') {
      while (i < text.size() && text[i] != '\n')
        advance(1);
    } else if (opens && starts(R"(""")")) {
      advance(3);
      skip_string(R"(""")", true, true);
    } else if (opens && starts("'''")) {
      advance(3);
      skip_string("'''", false, true);
    } else if (opens && c == '"') {
      advance(1);
      skip_string("\"", true, false);
    } else if (opens && c == '\'') {
      advance(1);
      skip_string("'", false, false);
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      throw ScenarioError(std::string(source), line, column, "(syntax)",
                          "a non-ASCII character outside a string or comment");
    } else {
      advance(1);
    }
  }
}

// --set key.path=value, inserted into the document before it is read.
void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string where = kSetPrefix + assignment;
  const auto fail_set = [&](const std::string& key, const std::string& message) {
    throw ScenarioError(where, 0, 0, key, message);
  };
  if (eq == std::string::npos || eq == 0)
    fail_set(assignment, "expected KEY=VALUE, e.g. depth.k1=0.2");
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const std::vector<std::string> parts = split(key, '.');
  for (const auto& p : parts)
    if (p.empty()) fail_set(key, "empty key segment");
  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = table->get(parts[i]);
    if (next == nullptr) {
      table->insert(parts[i], toml::table{});
      next = table->get(parts[i]);
    }
    if (!next->is_table()) fail_set(key, fmt::format("'{}' is not a table", parts[i]));
    table = next->as_table();
  }
  // The value as TOML if it parses as one, else as a string (quoted, so that it still carries
  // the --set as its source; text that is not even a TOML string goes in raw, and Reading::set_by
  // names its source).
  toml::table parsed;
  try {
    const std::string text = "value = " + value;
    check_ascii_outside_strings(text, where);
    parsed = toml::parse(text, where);
  } catch (const std::exception&) {  // not TOML (toml::parse_error, or ScenarioError above)
    try {
      parsed = toml::parse("value = " + quoted_string(value), where);
    } catch (const std::exception&) {
      parsed = toml::parse("value = \"\"", where);
      parsed.insert_or_assign("value", value);
    }
  }
  table->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
}

}  // namespace

ReadScenario read_scenario(std::string_view text, std::string_view source,
                           const std::vector<std::string>& overrides) {
  check_ascii_outside_strings(text, source);
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source();
    throw ScenarioError(at.path ? *at.path : std::string(source), static_cast<int>(at.begin.line),
                        static_cast<int>(at.begin.column), "(syntax)",
                        std::string(e.description()));
  } catch (const detail::TomlInternalError& e) {
    throw ScenarioError(
        std::string(source), 0, 0, "(syntax)",
        fmt::format("not valid TOML (the parser's internal check failed: {})", e.what()));
  }
  for (const auto& o : overrides)
    apply_override(root, o);

  ReadScenario out;
  out.sources.file = std::string(source);
  Reading reading{std::string(source), &out.sources, {}, {}};
  for (const auto& o : overrides)
    reading.set_by[o.substr(0, o.find('='))] = kSetPrefix + o;
  TomlReader top(root, "", reading);
  describe(top, out.scenario);
  top.finish();
  return out;
}

ReadScenario read_scenario_file(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  return read_scenario(read_text_file(file.string()), file.string(), overrides);
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  return read_scenario_file(file, overrides).scenario;
}

Scenario parse_scenario(std::string_view text, std::string_view source,
                        const std::vector<std::string>& overrides) {
  return read_scenario(text, source, overrides).scenario;
}

std::unique_ptr<sim::Run> assemble(const ReadScenario& s) {
  try {
    return make_run(s.scenario);
  } catch (const ParameterError& e) {
    throw s.sources.error(e.parameter(), e.message());
  }
}

std::unique_ptr<sim::Run> prepare_run(const std::filesystem::path& file,
                                      const std::vector<std::string>& overrides) {
  return assemble(read_scenario_file(file, overrides));
}

}  // namespace afsmc::io
