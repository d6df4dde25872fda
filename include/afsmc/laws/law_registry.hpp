#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "afsmc/laws/custom_law.hpp"

namespace afsmc {

//! The laws registered at run time, beside the built-in ones (builtin_laws.hpp): a user's law,
//! written in their own file, becomes a `controller = "NAME"` of every channel, with its table
//! [CHANNEL.NAME] read, written, checked and documented through its Config's describe(). Register
//! before any scenario is read (e.g. first thing in main); reading is then thread-safe.
class LawRegistry {
 public:
  //! The process's registry.
  static LawRegistry& instance() {
    static LawRegistry registry;
    return registry;
  }

  //! Adds L. Throws std::invalid_argument if its name is empty or already taken.
  template <ChannelLawType L>
  void add(std::span<const std::string_view> taken) {
    const std::string_view name = L::info.name;
    if (name.empty()) throw std::invalid_argument("a law needs a name");
    for (const std::string_view t : taken)
      if (t == name)
        throw std::invalid_argument("a law named '" + std::string(name) + "' already exists");
    for (const auto& e : entries_)
      if (e.info->name == name)
        throw std::invalid_argument("a law named '" + std::string(name) + "' already exists");
    entries_.push_back({&L::info, []() -> std::unique_ptr<AnyLawConfig> {
                          return std::make_unique<AnyLawConfigModel<L>>();
                        }});
  }

  struct Entry {
    const LawInfo* info;
    std::unique_ptr<AnyLawConfig> (*make_config)();
  };
  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return entries_; }

  //! Every registered law at its default configuration.
  [[nodiscard]] std::vector<CustomLawConfig> default_configs() const {
    std::vector<CustomLawConfig> out;
    for (const auto& e : entries_)
      out.emplace_back(e.make_config());
    return out;
  }

 private:
  LawRegistry() = default;
  std::vector<Entry> entries_;
};

}  // namespace afsmc
