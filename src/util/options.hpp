// Command-line options for one subcommand: declared up front (so --help lists them and anything undeclared
// is rejected), then read with strict parsers that reject trailing junk, NaN and inf with a one-line error.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace granpack {

class Options {
 public:
  // usage: first line of --help, e.g. "granpack voronoi F.h5 --out V.h5 [--json]".
  Options(std::string usage, std::string summary);

  // A valued option ("--out F") or a flag ("--json"). help is one line.
  Options& value(const std::string& name, const std::string& metavar, const std::string& help);
  Options& flag(const std::string& name, const std::string& help);
  // How many positional arguments the command takes, with their names for --help.
  Options& positional(const std::string& name, const std::string& help);

  // Returns false if --help was asked (help already printed on stdout); throws UsageError otherwise.
  bool parse(int argc, char** argv);
  std::string help() const;

  bool has(const std::string& name) const;
  const std::string& positional_arg(std::size_t k) const { return positionals_.at(k); }
  std::size_t positional_count() const { return positionals_.size(); }

  std::string get_string(const std::string& name) const;  // required
  std::string get_string(const std::string& name, const std::string& fallback) const;
  double get_double(const std::string& name) const;  // required, finite
  double get_double(const std::string& name, double fallback) const;
  std::optional<double> get_optional_double(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  std::int64_t get_int(const std::string& name, std::int64_t fallback) const;
  std::uint64_t get_seed(const std::string& name) const;  // required, 0..2^63-1 (stored signed)
  std::vector<double> get_double_list(const std::string& name) const;  // "1.05,1.1"

 private:
  struct Spec {
    std::string metavar, help;
    bool takes_value;
  };
  std::string usage_, summary_;
  std::vector<std::pair<std::string, Spec>> specs_;
  std::vector<std::pair<std::string, std::string>> positional_specs_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
  const Spec* find(const std::string& name) const;
};

// Strict conversions, shared with the text reader: the whole string must be a finite number.
double parse_double(const std::string& text, const std::string& what);
std::int64_t parse_int(const std::string& text, const std::string& what);

}  // namespace granpack
