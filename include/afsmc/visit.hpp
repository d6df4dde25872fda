#pragma once

#include <cstddef>
#include <type_traits>
#include <variant>

namespace afsmc {

//! std::visit for the hot path: dispatches on the index, never throws. The project's variants
//! are assigned only at assembly and never left valueless (which std::visit would report by
//! throwing std::bad_variant_access); `f` must be callable with every alternative.
template <std::size_t I = 0, class Variant, class F>
decltype(auto) visit_noexcept(Variant& v, F&& f) noexcept {
  if constexpr (I + 1 < std::variant_size_v<std::remove_cvref_t<Variant>>) {
    if (v.index() != I) return visit_noexcept<I + 1>(v, static_cast<F&&>(f));
  }
  return f(*std::get_if<I>(&v));
}

}  // namespace afsmc
