#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/laws/law.hpp"

namespace afsmc {

//! A law behind a virtual interface: how a law written outside the library (and registered at
//! run time, law_registry.hpp) flies in the same channels as the built-in ones. The built-in
//! laws are dispatched through a std::variant instead; this costs one indirect call per step.
class AnyLaw {
 public:
  AnyLaw() = default;
  AnyLaw(const AnyLaw&) = delete;
  AnyLaw& operator=(const AnyLaw&) = delete;
  virtual ~AnyLaw() = default;
  virtual LawOutput step(const LawInput& in, double Ts) noexcept = 0;
  virtual void columns(std::vector<std::string>& names, std::string_view suffix) const = 0;
  virtual void log(double*& row) const noexcept = 0;
  virtual void report(ReportSink& sink) const = 0;
};

template <ChannelLawType L>
class AnyLawModel final : public AnyLaw {
 public:
  AnyLawModel(const typename L::Config& config, const LawContext& context)
      : law_(config, context) {}
  LawOutput step(const LawInput& in, double Ts) noexcept override { return law_.step(in, Ts); }
  void columns(std::vector<std::string>& names, std::string_view suffix) const override {
    law_.columns(names, suffix);
  }
  void log(double*& row) const noexcept override { law_.log(row); }
  void report(ReportSink& sink) const override { law_.report(sink); }

 private:
  L law_;
};

//! A registered law's scenario table, type-erased: its Config, declared by the law's describe().
class AnyLawConfig {
 public:
  AnyLawConfig() = default;
  AnyLawConfig(const AnyLawConfig&) = delete;
  AnyLawConfig& operator=(const AnyLawConfig&) = delete;
  virtual ~AnyLawConfig() = default;
  [[nodiscard]] virtual const LawInfo& info() const noexcept = 0;
  [[nodiscard]] virtual std::unique_ptr<AnyLawConfig> clone() const = 0;
  [[nodiscard]] virtual bool equals(const AnyLawConfig& other) const = 0;
  virtual void describe(schema::Visitor& v) = 0;
  [[nodiscard]] virtual std::unique_ptr<AnyLaw> make(const LawContext& context) const = 0;
};

namespace detail {
//! describe(v, c) found by argument-dependent lookup (a user's Config lives in their namespace).
template <class Config>
void describe_config(schema::Visitor& v, Config& c) {
  describe(v, c);
}
}  // namespace detail

template <ChannelLawType L>
class AnyLawConfigModel final : public AnyLawConfig {
 public:
  AnyLawConfigModel() = default;
  explicit AnyLawConfigModel(typename L::Config config) : config_(std::move(config)) {}
  [[nodiscard]] const LawInfo& info() const noexcept override { return L::info; }
  [[nodiscard]] std::unique_ptr<AnyLawConfig> clone() const override {
    return std::make_unique<AnyLawConfigModel>(config_);
  }
  [[nodiscard]] bool equals(const AnyLawConfig& other) const override {
    const auto* o = dynamic_cast<const AnyLawConfigModel*>(&other);
    return o != nullptr && o->config_ == config_;
  }
  void describe(schema::Visitor& v) override { detail::describe_config(v, config_); }
  [[nodiscard]] std::unique_ptr<AnyLaw> make(const LawContext& context) const override {
    return std::make_unique<AnyLawModel<L>>(config_, context);
  }
  [[nodiscard]] typename L::Config& config() noexcept { return config_; }

 private:
  typename L::Config config_;
};

//! A value holding one registered law's configuration (copyable, comparable).
class CustomLawConfig {
 public:
  explicit CustomLawConfig(std::unique_ptr<AnyLawConfig> c) : config_(std::move(c)) {}
  CustomLawConfig(const CustomLawConfig& o) : config_(o.config_->clone()) {}
  CustomLawConfig& operator=(const CustomLawConfig& o) {
    if (this != &o) config_ = o.config_->clone();
    return *this;
  }
  CustomLawConfig(CustomLawConfig&&) noexcept = default;
  CustomLawConfig& operator=(CustomLawConfig&&) noexcept = default;
  ~CustomLawConfig() = default;

  bool operator==(const CustomLawConfig& o) const { return config_->equals(*o.config_); }
  [[nodiscard]] const LawInfo& info() const noexcept { return config_->info(); }
  [[nodiscard]] AnyLawConfig& get() noexcept { return *config_; }
  [[nodiscard]] const AnyLawConfig& get() const noexcept { return *config_; }

 private:
  std::unique_ptr<AnyLawConfig> config_;
};

//! A registered law in a channel (the variant alternative for every law outside the built-in
//! list).
class CustomLaw {
 public:
  CustomLaw(const LawInfo& info, std::unique_ptr<AnyLaw> law)
      : info_(&info), law_(std::move(law)) {}
  LawOutput step(const LawInput& in, double Ts) noexcept { return law_->step(in, Ts); }
  void columns(std::vector<std::string>& names, std::string_view suffix) const {
    law_->columns(names, suffix);
  }
  void log(double*& row) const noexcept { law_->log(row); }
  void report(ReportSink& sink) const { law_->report(sink); }
  [[nodiscard]] const LawInfo& info() const noexcept { return *info_; }

 private:
  const LawInfo* info_;
  std::unique_ptr<AnyLaw> law_;
};

}  // namespace afsmc
