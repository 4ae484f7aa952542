#include "io/attributes.hpp"

#include "util/error.hpp"

namespace granpack {

void Attributes::set(const std::string& key, AttrValue value) {
  for (auto& kv : items_)
    if (kv.first == key) {
      kv.second = std::move(value);
      return;
    }
  items_.emplace_back(key, std::move(value));
}

const AttrValue* Attributes::find(const std::string& key) const {
  for (const auto& kv : items_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

double Attributes::get_double(const std::string& key) const {
  const AttrValue* v = find(key);
  if (!v) throw Error("attribute '" + key + "' is missing");
  if (auto d = std::get_if<double>(v)) return *d;
  if (auto i = std::get_if<std::int64_t>(v)) return double(*i);
  throw Error("attribute '" + key + "' is not a number");
}

std::string Attributes::get_string(const std::string& key) const {
  const AttrValue* v = find(key);
  if (!v) throw Error("attribute '" + key + "' is missing");
  if (auto s = std::get_if<std::string>(v)) return *s;
  throw Error("attribute '" + key + "' is not a string");
}

void Attributes::add_to(Json& object) const {
  for (const auto& [k, v] : items_) {
    if (auto d = std::get_if<double>(&v)) object.set(k, *d);
    else if (auto i = std::get_if<std::int64_t>(&v)) object.set(k, *i);
    else object.set(k, std::get<std::string>(v));
  }
}

}  // namespace granpack
