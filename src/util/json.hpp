// A small ordered JSON value for --json output: keys keep insertion order (stable, diffable output),
// floats print at 17 significant digits (they round-trip), non-finite numbers print as null.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace granpack {

class Json {
 public:
  using Object = std::vector<std::pair<std::string, Json>>;
  using Array = std::vector<Json>;

  Json() : v_(nullptr) {}  // null
  Json(std::nullptr_t) : v_(nullptr) {}
  Json(bool b) : v_(b) {}
  Json(int i) : v_(static_cast<std::int64_t>(i)) {}
  Json(long i) : v_(static_cast<std::int64_t>(i)) {}
  Json(long long i) : v_(static_cast<std::int64_t>(i)) {}
  Json(unsigned long i) : v_(static_cast<std::int64_t>(i)) {}
  Json(unsigned long long i) : v_(static_cast<std::int64_t>(i)) {}
  Json(unsigned i) : v_(static_cast<std::int64_t>(i)) {}
  Json(double d) : v_(d) {}
  Json(const char* s) : v_(std::string(s)) {}
  Json(std::string s) : v_(std::move(s)) {}
  Json(Array a) : v_(std::move(a)) {}
  Json(Object o) : v_(std::move(o)) {}

  static Json object() { return Json(Object{}); }
  static Json array() { return Json(Array{}); }

  // Object: set (replacing an existing key, keeping its place) and look up.
  Json& set(const std::string& key, Json value);
  const Json* get(const std::string& key) const;
  // Object: moves the top-level keys that `pick` selects, in their order, out into a new object.
  template <class Pick>
  Json take_keys(Pick pick) {
    auto& obj = std::get<Object>(v_);
    Object taken, kept;
    for (auto& kv : obj) (pick(kv.first) ? taken : kept).push_back(std::move(kv));
    obj = std::move(kept);
    return Json(std::move(taken));
  }
  // Array: append.
  Json& push(Json value);

  bool is_null() const { return std::holds_alternative<std::nullptr_t>(v_); }
  std::string dump() const;  // compact, one line

 private:
  void dump_to(std::string& out) const;
  std::variant<std::nullptr_t, bool, std::int64_t, double, std::string, Array, Object> v_;
};

std::string format_double(double x);  // %.17g, "null" if not finite

}  // namespace granpack
