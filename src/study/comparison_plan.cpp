#include "afsmc_io/comparison_plan.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

std::vector<std::string> controller_specs(const std::vector<std::string>& specs,
                                          const std::string& shown) {
  const auto error = [&](const std::string& what) {
    return ScenarioError("--controllers " + shown, 0, 0, "--controllers", what);
  };
  if (std::all_of(specs.begin(), specs.end(), [](const std::string& s) { return s.empty(); }))
    throw error("name at least one controller, e.g. afsmc,smc,pid");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].empty())
      throw error(
          fmt::format("controller {} of {} is empty; name one per comma, e.g. afsmc,smc,pid", i + 1,
                      specs.size()));
    for (std::size_t j = 0; j < i; ++j)
      if (safe_folder_name(specs[j], "controller") == safe_folder_name(specs[i], "controller"))
        throw error(
            specs[i] == specs[j]
                ? fmt::format("'{}' is named twice; name each controller once", specs[i])
                : fmt::format("'{}' and '{}' would write the same folder", specs[j], specs[i]));
  }
  return specs;
}

std::vector<std::string> controller_specs(const std::string& list) {
  return controller_specs(split(list, ','), list);
}

std::vector<std::string> controller_overrides(const ScenarioReader& read,
                                              const std::vector<std::string>& sets,
                                              const std::string& spec,
                                              const std::vector<std::string>& channels) {
  std::vector<std::string> laws = split(spec, '/');
  if (laws.size() == 1) laws.resize(channels.size(), laws.front());
  const auto error = [&](const std::string& what) {
    return ScenarioError("--controllers " + spec, 0, 0, "--controllers", what);
  };
  if (laws.size() != channels.size())
    throw error(fmt::format("names {} controllers for {} channels ({})", laws.size(),
                            channels.size(), fmt::join(channels, ", ")));
  std::vector<std::string> overrides;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (laws[c].empty())
      throw error(fmt::format("no controller for the {} channel (channel {} of {})", channels[c],
                              c + 1, channels.size()));
    overrides.push_back(channels[c] + ".controller=" + laws[c]);
  }
  std::vector<std::string> all = sets;
  all.insert(all.end(), overrides.begin(), overrides.end());
  try {
    (void)read(all);
  } catch (const ScenarioError& e) {
    for (std::size_t c = 0; c < channels.size(); ++c)
      if (e.key() == channels[c] + ".controller")
        throw error(fmt::format("'{}' for the {} channel: {}", laws[c], channels[c], e.message()));
    throw;
  }
  return overrides;
}

void check_same_disturbance(std::span<const DisturbanceRecord> runs) {
  if (runs.empty()) return;
  const DisturbanceRecord& first = runs.front();
  for (const DisturbanceRecord& r : runs.subspan(1))
    if (r.rows == first.rows && r.digest != first.digest)
      throw std::runtime_error(
          fmt::format("the disturbance differs between '{}' and '{}': the comparison is void",
                      first.spec, r.spec));
}

}  // namespace afsmc::io
