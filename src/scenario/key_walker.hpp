#pragma once

// A schema::Visitor that visits every table and active key and does nothing with them: the base of
// the visitors that look for one kind of declaration (the tables' names, the number at a key).
// Private to afsmc::scenario.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/schema/schema.hpp"

namespace afsmc::io {

class KeyWalker : public schema::Visitor {
 public:
  void number(std::string_view, double&, const schema::Key&) override {}
  void integer(std::string_view, std::int64_t&, std::int64_t, std::int64_t,
               const schema::Key&) override {}
  void boolean(std::string_view, bool&, const schema::Key&) override {}
  void text(std::string_view, std::string&, const schema::Key&) override {}
  void choice(std::string_view, std::size_t&, std::span<const schema::Choice>,
              const schema::Key&) override {}
  void numbers(std::string_view, std::vector<double>&, const schema::Key&) override {}
  void pairs(std::string_view, std::vector<std::pair<double, double>>&, const schema::Bound&,
             const schema::Key&) override {}
  void named_numbers(std::string_view, std::vector<std::pair<std::string, double>>&,
                     std::span<const std::string_view>, std::string_view,
                     const schema::Key&) override {}
  void table(std::string_view, std::string_view, const Body& body) override { body(*this); }
  void optional_table(std::string_view key, bool& present, std::string_view doc,
                      const Body& body) override {
    if (present) table(key, doc, body);
  }
  void when(bool active, std::string_view, const std::function<void()>& body) override {
    if (active) body();
  }
  void check(bool, std::string_view, std::string_view) override {}
};

}  // namespace afsmc::io
