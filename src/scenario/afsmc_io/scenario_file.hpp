#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc::io {

//! A scenario that cannot be run: names the file (or the --set argument), the line and column,
//! and the full key path. what() reads "FILE:LINE:COLUMN: KEY: MESSAGE", or, for a value given
//! by --set, "--set KEY=VALUE: KEY: MESSAGE" (line and column 0).
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string key,
                const std::string& message);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] int line() const noexcept { return line_; }
  [[nodiscard]] int column() const noexcept { return column_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  //! The message alone (what() without the position and key).
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

//! Where a value came from: a position in a file, or a --set argument (line 0).
struct Source {
  std::string file;  //!< the file, or "--set KEY=VALUE"
  int line = 0;
  int column = 0;
};

//! Where each key of a scenario was given (full key paths, "depth.afsmc.b0"), so that a value
//! the core rejects when the run is assembled is reported at its source. A key left at its
//! default has no entry; a derived default (e.g. depth.surface_u0_mps) has the entry of the key
//! it came from.
struct SourceMap {
  std::string file;  //!< the scenario's name in messages
  std::map<std::string, Source, std::less<>> keys;

  //! The ScenarioError for `key` (the nearest enclosing key with a source; else the file).
  [[nodiscard]] ScenarioError error(const std::string& key, const std::string& message) const;
};

namespace detail {
struct ReadDocument;  // what a scenario was read from (scenario_reader.cpp)
}  // namespace detail

//! A scenario and where its values came from.
struct ReadScenario {
  Scenario scenario;
  SourceMap sources;
  //! The text and the overrides it was read from: what assemble() reads again to find the key a
  //! rejection of the core comes from. Null in a ReadScenario not made by read_scenario.
  std::shared_ptr<const detail::ReadDocument> document;
};

//! Reads and validates a scenario file against the declarations of its keys (describe()).
//! `overrides` are "key.path=value" strings (the CLI's --set), applied before validation with the
//! same rules; a value is read as TOML (`depth.k1=0.2`, `depth.afsmc.b0=[0,0,0,0,0,0]`). A value
//! that is not TOML is, for a string key only, that text as a string (`depth.controller=smc`,
//! `name=my run`) when it has no quote and no blank at either end; for any other key, or with a
//! quote (`name="a`), it is an error naming the override. A value on more than one line is an
//! error. In messages an override longer than 160 characters is shown abbreviated ("--set
//! KEY=[[0, 1], … (N characters)"). Strict: unknown keys (with a did-you-mean, or naming the
//! condition under which a key exists), duplicate keys (named by their full path), wrong types,
//! values out of their declared range, a value in degrees that is not finite in radians or is 0
//! there but not in degrees (x·π/180 overflows or underflows), and broken constraints throw
//! ScenarioError.
[[nodiscard]] ReadScenario read_scenario(std::string_view text, std::string_view source,
                                         const std::vector<std::string>& overrides = {});
[[nodiscard]] ReadScenario read_scenario_file(const std::filesystem::path& file,
                                              const std::vector<std::string>& overrides = {});

//! The scenario alone (read_scenario(...).scenario).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file,
                                     const std::vector<std::string>& overrides = {});
[[nodiscard]] Scenario parse_scenario(std::string_view text, std::string_view source,
                                      const std::vector<std::string>& overrides = {});

//! The run the scenario describes (make_run), with a value the core rejects reported as a
//! ScenarioError at its source. When the core names a key the scenario does not give, or a key of
//! the file while the file without the overrides assembles, the error names the value that makes
//! the difference: the one override (else the one given key) without which the run assembles,
//! "with this value the run cannot be assembled: KEY: MESSAGE"; a key left at its default that
//! no single given value explains says so.
[[nodiscard]] std::unique_ptr<sim::Run> assemble(const ReadScenario& scenario);

//! Reads the file and assembles its run (ScenarioError for anything wrong).
[[nodiscard]] std::unique_ptr<sim::Run> prepare_run(const std::filesystem::path& file,
                                                    const std::vector<std::string>& overrides = {});

//! The value of the number at dotted key path `key` (e.g. "depth.smc.delta"), a key that is
//! active in this scenario; nullopt if there is none (unknown, inactive, or not a number).
[[nodiscard]] std::optional<double> number_at(const Scenario& scenario, std::string_view key);

//! The overrides an overlay file gives (`--set-file FILE`): every value of its TOML tables as
//! one "dotted.key=VALUE" assignment (VALUE its TOML text), in the file's order, read as --set
//! arguments are. ScenarioError naming the file, line and column for a file that cannot be read
//! or is not TOML.
[[nodiscard]] std::vector<std::string> overlay_assignments(const std::filesystem::path& file);

//! The scenario as TOML, every value explicit (defaults included), floats in shortest
//! round-trip form: parsing it gives back an identical Scenario.
[[nodiscard]] std::string to_toml(const Scenario& scenario);

//! Every key of a scenario of `plant`: section, key, type, unit, default, accepted values, doc —
//! as Markdown (the key references of docs/scenarios.md and docs/plants.md) or as an annotated TOML
//! file.
[[nodiscard]] std::string schema_markdown(PlantId plant = PlantId{});
//! The keys of a scenario of `plant` whose dotted path starts with `prefix` ("depth.afsmc",
//! "vehicle.fin"), as plain text for a terminal `width` characters wide: per key its path,
//! type, unit, default and accepted values, then its meaning wrapped below. Empty when no key
//! matches.
[[nodiscard]] std::string schema_text(PlantId plant, std::string_view prefix, int width = 100);
//! The tables of a scenario of `plant` (dotted paths, "" for the top level): what a prefix can
//! start with.
[[nodiscard]] std::vector<std::string> schema_tables(PlantId plant);
[[nodiscard]] std::string schema_toml(PlantId plant = PlantId{});

//! A scenario key in words, for an axis: its path's words without the unit its name spells, and
//! its unit as the schema declares it ("1": a ratio). current.mean_mps → {"current mean", "m/s"};
//! vehicle.fin_coefficient_factor → {"vehicle fin coefficient factor", "1"}. A key that is not
//! one of `plant`'s: its path's words and no unit.
struct KeyWords {
  std::string words;
  std::string unit;
};
[[nodiscard]] KeyWords key_words(PlantId plant, std::string_view key);

}  // namespace afsmc::io
