#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace afsmc::io::bytes {

//! Appends the bytes of a trivially copyable value (native byte order).
template <typename T>
void put(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.append(raw, sizeof(T));
}

//! A length (int64), then the elements' bytes.
template <typename T>
void put_span(std::string& out, std::span<const T> v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put<std::int64_t>(out, static_cast<std::int64_t>(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

inline void put_text(std::string& out, std::string_view s) {
  put_span<char>(out, s);
}

//! Reads what put/put_span wrote, from the front of a view that it advances. Throws
//! std::runtime_error naming `what` on a truncated or malformed buffer.
class Reader {
 public:
  Reader(std::string_view& bytes, const char* what) : bytes_(bytes), what_(what) {}
  [[nodiscard]] bool done() const noexcept { return bytes_.empty(); }

  template <typename T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <typename T>
  std::vector<T> vector() {
    std::vector<T> v(length(sizeof(T)));
    take(v.data(), v.size() * sizeof(T));
    return v;
  }
  std::string text() {
    std::string s(length(1), '\0');
    take(s.data(), s.size());
    return s;
  }
  [[noreturn]] void fail(const char* why) const {
    throw std::runtime_error(std::string(what_) + ": " + why);
  }

 private:
  std::size_t length(std::size_t element_size) {
    const auto n = get<std::int64_t>();
    if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() / element_size)
      fail("malformed length");
    return static_cast<std::size_t>(n);
  }
  void take(void* to, std::size_t n) {
    if (n > bytes_.size()) fail("truncated buffer");
    if (n > 0) std::memcpy(to, bytes_.data(), n);
    bytes_.remove_prefix(n);
  }
  std::string_view& bytes_;
  const char* what_;
};

}  // namespace afsmc::io::bytes
