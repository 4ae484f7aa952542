#include "io/text_packing.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "geometry/box.hpp"
#include "util/error.hpp"
#include "util/json.hpp"
#include "util/options.hpp"
#include "util/sha256.hpp"

namespace granpack {

std::string storable_path(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute()) p = fs::proximate(p);
  return p.lexically_normal().generic_string();
}

static std::vector<std::string> split_ws(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

// A control byte silently cuts a number short or hides what a line says: only TAB, and CR right before the
// line's end (CRLF files), are whitespace. Returns the 1-based column of the first other one, 0 if none.
static std::size_t control_byte_column(const std::string& line) {
  for (std::size_t k = 0; k < line.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(line[k]);
    if (c == '\t' || (c == '\r' && k + 1 == line.size())) continue;
    if (c < 0x20 || c == 0x7f) return k + 1;
  }
  return 0;
}

static bool is_integer_token(const std::string& t) {
  std::size_t k = (t[0] == '-' || t[0] == '+') ? 1 : 0;
  if (k == t.size() || t.size() - k > 18) return false;
  for (; k < t.size(); ++k)
    if (t[k] < '0' || t[k] > '9') return false;
  return true;
}

Packing import_text(const std::string& path, const TextImportOptions& opt) {
  if (!(opt.diameter > 0)) throw UsageError("--diameter must be positive");
  if (opt.periodic_side && !(*opt.periodic_side > 0)) throw UsageError("--periodic L must be positive");
  for (std::size_t k = 0; k < opt.columns.size(); ++k) {
    if (opt.columns[k].empty()) throw UsageError("--columns: empty column name (position " + std::to_string(k + 1) + ")");
    for (std::size_t m = 0; m < k; ++m)
      if (opt.columns[m] == opt.columns[k]) throw UsageError("--columns: '" + opt.columns[k] + "' is named twice");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'");
  std::vector<std::string> columns = opt.columns;
  int ix = -1, iy = -1, iz = -1;
  // Without --columns a 4-column file is taken as index x y z only if the first column holds distinct
  // integers (checked once all lines are read): an x y z r file must not become (y, z, r) centres.
  bool guessed_index = false;
  std::vector<std::pair<long long, std::size_t>> index_values;  // (value, line)
  auto resolve = [&](std::size_t ncols, std::size_t lineno) {
    if (columns.empty()) {
      if (ncols == 3) {
        columns = {"x", "y", "z"};
      } else if (ncols == 4) {
        columns = {"index", "x", "y", "z"};
        guessed_index = true;
      } else {
        throw Error("'" + path + "' line " + std::to_string(lineno) + ": " + std::to_string(ncols) +
                    " columns; give --columns (e.g. id,x,y,z,r)");
      }
    }
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (columns[k] == "x") ix = int(k);
      if (columns[k] == "y") iy = int(k);
      if (columns[k] == "z") iz = int(k);
    }
    if (ix < 0 || iy < 0 || iz < 0) throw UsageError("--columns must name x, y and z");
  };
  const std::string not_an_index = " (4 columns are read as index x y z only when the first holds distinct "
                                   "integers): give --columns, e.g. x,y,z,r";
  Packing p;
  std::string line;
  std::size_t lineno = 0;
  const double scale = 1.0 / opt.diameter;
  while (std::getline(in, line)) {
    ++lineno;
    if (const std::size_t col = control_byte_column(line))
      throw Error("'" + path + "' line " + std::to_string(lineno) + " column " + std::to_string(col) +
                  ": control byte " + [&] {
                    char hex[8];
                    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(line[col - 1]));
                    return std::string(hex);
                  }() + " (not a text packing?)");
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const auto tok = split_ws(line);
    if (tok.empty()) continue;
    if (ix < 0) resolve(tok.size(), lineno);
    if (tok.size() != columns.size())
      throw Error("'" + path + "' line " + std::to_string(lineno) + ": expected " + std::to_string(columns.size()) +
                  " columns, found " + std::to_string(tok.size()) + " (truncated or malformed)");
    if (guessed_index) {
      if (!is_integer_token(tok[0]))
        throw Error("'" + path + "' line " + std::to_string(lineno) + ": first column '" + tok[0].substr(0, 40) +
                    "' is not an integer index" + not_an_index);
      index_values.emplace_back(std::stoll(tok[0]), lineno);
    }
    Vec3 x;
    const int idx[3] = {ix, iy, iz};
    for (int k = 0; k < 3; ++k) {
      try {
        x[k] = parse_double(tok[idx[k]], "'" + path + "' line " + std::to_string(lineno) + " column " + columns[idx[k]]);
      } catch (const UsageError& e) {
        throw Error(e.what());
      }
    }
    x *= scale;
    p.positions.push_back(x);
  }
  if (guessed_index) {
    std::sort(index_values.begin(), index_values.end());
    for (std::size_t k = 1; k < index_values.size(); ++k)
      if (index_values[k].first == index_values[k - 1].first)
        throw Error("'" + path + "' lines " + std::to_string(std::min(index_values[k - 1].second, index_values[k].second)) +
                    " and " + std::to_string(std::max(index_values[k - 1].second, index_values[k].second)) +
                    ": first column repeats the index " + std::to_string(index_values[k].first) + not_an_index);
  }
  if (p.positions.empty()) throw Error("'" + path + "': no points (empty or all comments)");
  if (opt.periodic_side) {
    const double L = *opt.periodic_side * scale;
    p.box = L;
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec3& x = p.positions[i];
      const bool inside = (x.array() >= 0).all() && (x.array() < L).all();
      if (!inside) {
        if (!opt.wrap)
          throw Error("'" + path + "': point " + std::to_string(i) + " lies outside the periodic box [0, " +
                      format_double(*opt.periodic_side) + ") (use --wrap to wrap it)");
        x = wrap(x, L);
      }
    }
  }
  p.provenance = base_provenance("import");
  p.provenance.set("source", storable_path(path));
  p.provenance.set("source_sha256", sha256_file(path));
  p.provenance.set("inputs", storable_path(path) + " " + sha256_file(path));
  p.provenance.set("diameter_in_source_units", opt.diameter);
  if (opt.periodic_side) p.provenance.set("periodic_side_in_source_units", *opt.periodic_side);
  std::string cols;
  for (const auto& c : columns) cols += (cols.empty() ? "" : ",") + c;
  p.provenance.set("columns", cols);
  p.provenance.set("wrap", opt.wrap ? 1 : 0);
  const double dmin = validate_packing(p, "'" + path + "'");
  p.summary.set("min_distance", dmin);
  if (p.box) p.summary.set("packing_fraction", p.packing_fraction());
  return p;
}

std::string export_text(const Packing& p) {
  std::ostringstream out;
  out << "# granpack packing: " << p.size() << " sphere centres, units: sphere diameter d = 1\n";
  out << "# n " << p.size() << "\n";
  if (p.box) out << "# periodic box side " << format_double(*p.box) << "\n";
  else out << "# bounded sample\n";
  for (const auto& [k, v] : p.provenance.items()) {
    out << "# provenance " << k << " = ";
    if (auto d = std::get_if<double>(&v)) out << format_double(*d);
    else if (auto i = std::get_if<std::int64_t>(&v)) out << *i;
    else {
      std::string s = std::get<std::string>(v);
      for (auto& c : s)
        if (c == '\n') c = ';';
      out << s;
    }
    out << "\n";
  }
  out << "# columns: x y z\n";
  char buf[96];
  for (const auto& x : p.positions) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", x[0], x[1], x[2]);
    out << buf;
  }
  return out.str();
}

}  // namespace granpack
