#include "util/options.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "util/error.hpp"

namespace granpack {

double parse_double(const std::string& text, const std::string& what) {
  if (text.empty()) throw UsageError(what + ": empty value");
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s, &end);
  if (end == s || *end != '\0' || std::size_t(end - s) != text.size())
    throw UsageError(what + ": '" + printable(text) + "' is not a number");
  // ERANGE is also set on underflow: a denormal (or a value that rounds to 0) is still a number.
  if (errno == ERANGE && std::isinf(x))
    throw UsageError(what + ": '" + printable(text) + "' is out of range (beyond +-1.8e308)");
  if (!std::isfinite(x)) throw UsageError(what + ": '" + printable(text) + "' is not a finite number");
  return x;
}

std::int64_t parse_int(const std::string& text, const std::string& what) {
  if (text.empty()) throw UsageError(what + ": empty value");
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(s, &end, 10);
  if (end == s || *end != '\0' || std::size_t(end - s) != text.size())
    throw UsageError(what + ": '" + printable(text) + "' is not an integer");
  if (errno == ERANGE) throw UsageError(what + ": '" + printable(text) + "' is out of range");
  return x;
}

Options::Options(std::string usage, std::string summary) : usage_(std::move(usage)), summary_(std::move(summary)) {
  flag("--help", "print this help and exit");
}

Options& Options::value(const std::string& name, const std::string& metavar, const std::string& help) {
  specs_.push_back({name, Spec{metavar, help, true}});
  return *this;
}

Options& Options::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, Spec{"", help, false}});
  return *this;
}

Options& Options::positional(const std::string& name, const std::string& help) {
  positional_specs_.push_back({name, help});
  return *this;
}

const Options::Spec* Options::find(const std::string& name) const {
  for (const auto& kv : specs_)
    if (kv.first == name) return &kv.second;
  return nullptr;
}

std::string Options::help() const {
  std::ostringstream out;
  out << "usage: " << usage_ << "\n\n" << summary_ << "\n";
  if (!positional_specs_.empty()) {
    out << "\narguments:\n";
    for (const auto& p : positional_specs_) out << "  " << p.first << "\n      " << p.second << "\n";
  }
  out << "\noptions:\n";
  for (const auto& kv : specs_) {
    out << "  " << kv.first;
    if (kv.second.takes_value) out << " " << kv.second.metavar;
    out << "\n      " << kv.second.help << "\n";
  }
  return out.str();
}

bool Options::parse(int argc, char** argv) {
  for (int k = 0; k < argc; ++k) {
    std::string arg = argv[k];
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      std::string name = arg, inline_value;
      bool has_inline = false;
      const auto eq = arg.find('=');
      if (eq != std::string::npos) {
        name = arg.substr(0, eq);
        inline_value = arg.substr(eq + 1);
        has_inline = true;
      }
      const Spec* spec = find(name);
      if (!spec) throw UsageError("unknown option '" + name + "' (see --help)");
      if (name == "--help") {
        std::cout << help();
        return false;
      }
      if (values_.count(name)) throw UsageError("option '" + name + "' given twice");
      if (spec->takes_value) {
        if (has_inline) {
          values_[name] = inline_value;
        } else {
          if (k + 1 >= argc) throw UsageError("option '" + name + "' needs a value " + spec->metavar);
          values_[name] = argv[++k];
        }
      } else {
        if (has_inline) throw UsageError("option '" + name + "' takes no value");
        values_[name] = "";
      }
    } else if (arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.')) {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    } else {
      positionals_.push_back(arg);
    }
  }
  if (positionals_.size() != positional_specs_.size()) {
    std::string names;
    for (const auto& p : positional_specs_) names += " " + p.first;
    throw UsageError("expected " + std::to_string(positional_specs_.size()) + " argument(s)" +
                     (names.empty() ? std::string() : " (" + names.substr(1) + ")") + ", got " +
                     std::to_string(positionals_.size()) + " (see --help)");
  }
  return true;
}

bool Options::has(const std::string& name) const { return values_.count(name) > 0; }

std::string Options::get_string(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option " + name);
  if (it->second.empty()) throw UsageError(name + ": empty value");
  return it->second;
}

std::string Options::get_string(const std::string& name, const std::string& fallback) const {
  return has(name) ? get_string(name) : fallback;
}

double Options::get_double(const std::string& name) const { return parse_double(get_string(name), name); }

double Options::get_double(const std::string& name, double fallback) const {
  return has(name) ? get_double(name) : fallback;
}

std::optional<double> Options::get_optional_double(const std::string& name) const {
  if (!has(name)) return std::nullopt;
  return get_double(name);
}

std::int64_t Options::get_int(const std::string& name) const { return parse_int(get_string(name), name); }

std::int64_t Options::get_int(const std::string& name, std::int64_t fallback) const {
  return has(name) ? get_int(name) : fallback;
}

std::uint64_t Options::get_seed(const std::string& name) const {
  const std::string text = get_string(name);
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  if (text[0] == '-') throw UsageError(name + ": '" + text + "' is not a non-negative integer");
  const unsigned long long x = std::strtoull(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE)
    throw UsageError(name + ": '" + text + "' is not a non-negative integer");
  // Stored as a signed 64-bit integer (HDF5 attribute, JSON): a larger seed could not be replayed.
  if (x > 0x7fffffffffffffffULL)
    throw UsageError(name + ": '" + text + "' is too large (seeds are 0 .. 2^63-1 = 9223372036854775807)");
  return x;
}

std::vector<double> Options::get_double_list(const std::string& name) const {
  const std::string text = get_string(name);
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    out.push_back(parse_double(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), name));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace granpack
