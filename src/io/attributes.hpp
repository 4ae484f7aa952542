// An ordered list of named scalars: the provenance (generator, parameters, seed, inputs) and the summary
// (results) that travel with every stored file, as HDF5 attributes and in --json output.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "util/json.hpp"

namespace granpack {

using AttrValue = std::variant<std::int64_t, double, std::string>;

class Attributes {
 public:
  void set(const std::string& key, AttrValue value);
  void set(const std::string& key, double value) { set(key, AttrValue(value)); }
  void set(const std::string& key, int value) { set(key, AttrValue(std::int64_t(value))); }
  void set(const std::string& key, long value) { set(key, AttrValue(std::int64_t(value))); }
  void set(const std::string& key, long long value) { set(key, AttrValue(std::int64_t(value))); }
  void set(const std::string& key, unsigned long value) { set(key, AttrValue(std::int64_t(value))); }
  void set(const std::string& key, unsigned long long value) { set(key, AttrValue(std::int64_t(value))); }
  void set(const std::string& key, const char* value) { set(key, AttrValue(std::string(value))); }
  const AttrValue* find(const std::string& key) const;
  bool has(const std::string& key) const { return find(key) != nullptr; }
  double get_double(const std::string& key) const;  // throws Error if absent or not numeric
  std::string get_string(const std::string& key) const;  // throws Error if absent or not a string
  const std::vector<std::pair<std::string, AttrValue>>& items() const { return items_; }
  void add_to(Json& object) const;  // each item as a key of a JSON object

 private:
  std::vector<std::pair<std::string, AttrValue>> items_;
};

}  // namespace granpack
