#include "coupling/app/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coupling/app/errors.hpp"
#include "coupling/format.hpp"

namespace proppant::app {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

// As an ostream writes it (precision 6, %g).

std::string range_text(double lo, double hi, const std::string& unit, bool open_low) {
  std::string u = unit.empty() ? "" : " " + unit;
  const bool has_hi = std::isfinite(hi);
  if (!std::isfinite(lo)) return has_hi ? "<= " + num(hi) + u : "any value";
  std::string low = (open_low ? "> " : ">= ") + num(lo);
  return has_hi ? "in " + std::string(open_low ? "(" : "[") + num(lo) + ", " + num(hi) + "]" + u
                : low + u;
}

}  // namespace

TableReader::TableReader(const toml::table& t, std::string path, const CaseSource& src)
    : table_(t), path_(std::move(path)), src_(src) {}

std::string TableReader::where(const toml::node* n, const std::string& key) const {
  std::string kp = key_path(key);
  if (src_.overridden.count(kp)) return "command line --set " + kp + ": ";
  std::string loc = src_.file;
  const toml::source_region& r = n ? n->source() : table_.source();
  if (r.begin.line > 0) loc += ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
  return loc + ": " + (kp.empty() ? "" : kp + ": ");
}

void TableReader::fail(const std::string& key, const std::string& expected) const {
  const toml::node* n = key.empty() ? nullptr : table_.get(key);
  throw InputError(where(n, key) + expected);
}

void TableReader::type_error(const std::string& key, const toml::node& n, const std::string& expected) const {
  throw InputError(where(&n, key) + "expected " + expected + ", got " + type_name(n));
}

const toml::node* TableReader::node(const std::string& key) {
  used_.insert(key);
  return table_.get(key);
}

std::optional<double> TableReader::opt_real(const std::string& key, double lo, double hi,
                                            const std::string& unit, bool open_low) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const std::string expect = "a number " + range_text(lo, hi, unit, open_low);
  if (!n->is_number()) type_error(key, *n, expect);
  const double v = n->value<double>().value();
  if (!std::isfinite(v) || v < lo || v > hi || (open_low && v <= lo))
    throw InputError(where(n, key) + "expected " + expect + ", got " + num(v));
  return v;
}

double TableReader::real(const std::string& key, std::optional<double> def, double lo, double hi,
                         const std::string& unit, bool open_low) {
  auto v = opt_real(key, lo, hi, unit, open_low);
  if (v) return *v;
  if (!def) fail("", "missing required key '" + key_path(key) + "' (a number " +
                         range_text(lo, hi, unit, open_low) + ")");
  return *def;
}

long long TableReader::integer(const std::string& key, std::optional<long long> def, long long lo, long long hi) {
  const toml::node* n = node(key);
  const std::string expect = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) {
    if (!def) fail("", "missing required key '" + key_path(key) + "' (" + expect + ")");
    return *def;
  }
  if (!n->is_integer()) type_error(key, *n, expect);
  const long long v = n->value<long long>().value();
  if (v < lo || v > hi) throw InputError(where(n, key) + "expected " + expect + ", got " + std::to_string(v));
  return v;
}

bool TableReader::boolean(const std::string& key, std::optional<bool> def) {
  const toml::node* n = node(key);
  if (!n) {
    if (!def) fail("", "missing required key '" + key_path(key) + "' (true or false)");
    return *def;
  }
  if (!n->is_boolean()) type_error(key, *n, "true or false");
  return n->value<bool>().value();
}

std::string TableReader::string(const std::string& key, std::optional<std::string> def) {
  const toml::node* n = node(key);
  if (!n) {
    if (!def) fail("", "missing required key '" + key_path(key) + "' (a string)");
    return *def;
  }
  if (!n->is_string()) type_error(key, *n, "a string");
  return n->value<std::string>().value();
}

std::string TableReader::choice(const std::string& key, std::optional<std::string> def,
                                const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  if (!has(key) && !def) fail("", "missing required key '" + key_path(key) + "' (one of " + list + ")");
  const std::string v = string(key, def);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
    throw InputError(where(table_.get(key), key) + "expected one of " + list + ", got \"" + v + "\"");
  return v;
}

std::vector<double> TableReader::reals(const std::string& key, std::size_t count, const std::string& unit) {
  const toml::node* n = node(key);
  const std::string expect = "an array of " + std::to_string(count) + " numbers" + (unit.empty() ? "" : " (" + unit + ")");
  if (!n) fail("", "missing required key '" + key_path(key) + "' (" + expect + ")");
  const toml::array* a = n->as_array();
  if (!a) type_error(key, *n, expect);
  if (a->size() != count)
    throw InputError(where(n, key) + "expected " + expect + ", got " + std::to_string(a->size()) + " elements");
  std::vector<double> out;
  for (const auto& e : *a) {
    if (!e.is_number()) type_error(key, e, expect);
    double v = e.value<double>().value();
    if (!std::isfinite(v)) throw InputError(where(&e, key) + "expected a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<long long> TableReader::integers(const std::string& key, std::size_t count, long long lo, long long hi) {
  const toml::node* n = node(key);
  const std::string expect = "an array of " + std::to_string(count) + " integers in [" +
                             std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) fail("", "missing required key '" + key_path(key) + "' (" + expect + ")");
  const toml::array* a = n->as_array();
  if (!a) type_error(key, *n, expect);
  if (a->size() != count)
    throw InputError(where(n, key) + "expected " + expect + ", got " + std::to_string(a->size()) + " elements");
  std::vector<long long> out;
  for (const auto& e : *a) {
    if (!e.is_integer()) type_error(key, e, expect);
    long long v = e.value<long long>().value();
    if (v < lo || v > hi) throw InputError(where(&e, key) + "expected " + expect + ", got " + std::to_string(v));
    out.push_back(v);
  }
  return out;
}

std::optional<TableReader> TableReader::table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) type_error(key, *n, "a table ([" + key_path(key) + "])");
  return TableReader(*n->as_table(), key_path(key), src_);
}

std::vector<TableReader> TableReader::tables(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<TableReader> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) type_error(key, *n, "an array of tables ([[" + key_path(key) + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    if (!e.is_table()) type_error(key, e, "an array of tables ([[" + key_path(key) + "]])");
    out.emplace_back(*e.as_table(), key_path(key) + "." + std::to_string(i), src_);
  }
  return out;
}

void TableReader::finish(const std::vector<std::string>& also_known) {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (used_.count(key) || std::count(also_known.begin(), also_known.end(), key)) continue;
    std::string best;
    std::size_t bd = 1000;
    std::vector<std::string> known(used_.begin(), used_.end());
    known.insert(known.end(), also_known.begin(), also_known.end());
    for (const auto& cand : known) {
      const std::size_t d = edit_distance(key, cand);
      if (d < bd) bd = d, best = cand;
    }
    std::string msg = "unknown key '" + key_path(key) + "'";
    if (!best.empty() && bd <= std::max<std::size_t>(2, key.size() / 3))
      msg += " (did you mean '" + key_path(best) + "'?)";
    else if (!known.empty()) {
      std::sort(known.begin(), known.end());
      msg += "; known keys here: ";
      for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + known[i];
    }
    const toml::source_region& r = v.source();
    std::string loc = src_.file;
    if (src_.overridden.count(key_path(key))) loc = "command line --set " + key_path(key);
    else if (r.begin.line > 0) loc += ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
    throw InputError(loc + ": " + msg);
  }
}

namespace {

toml::node* child(toml::node& parent, const std::string& seg, bool create) {
  if (auto* t = parent.as_table()) {
    if (auto* n = t->get(seg)) return n;
    if (!create) return nullptr;
    t->insert(seg, toml::table{});
    return t->get(seg);
  }
  if (auto* a = parent.as_array()) {
    if (seg.empty() || !std::all_of(seg.begin(), seg.end(), ::isdigit)) return nullptr;
    const std::size_t i = std::stoul(seg);
    return i < a->size() ? a->get(i) : nullptr;
  }
  return nullptr;
}

}  // namespace

toml::table parse_case(const std::string& path, const std::vector<std::string>& overrides,
                       CaseSource& src) {
  src.file = path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    std::string loc = path;
    if (b.line > 0) loc += ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
    throw InputError(loc + ": TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("command line --set " + o + ": expected key.path=value");
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    std::vector<std::string> segs;
    std::stringstream ss(key);
    for (std::string s; std::getline(ss, s, '.');) segs.push_back(s);
    if (std::any_of(segs.begin(), segs.end(), [](const std::string& s) { return s.empty(); }))
      throw InputError("command line --set " + o + ": empty segment in key path '" + key + "'");
    toml::node* cur = &root;
    std::string canonical;
    for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
      cur = child(*cur, segs[i], true);
      canonical += (i ? "." : "") + segs[i];
      if (!cur || !(cur->is_table() || cur->is_array()))
        throw InputError("command line --set " + o + ": '" + canonical + "' is not a table or array of tables in " + path);
    }
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", value}};  // not a TOML value: take it as a bare string
    }
    auto* t = cur->as_table();
    if (!t) throw InputError("command line --set " + o + ": cannot set a key directly in an array");
    t->insert_or_assign(segs.back(), *parsed.get("v"));
    src.overridden.insert(key);
  }
  return root;
}

}  // namespace proppant::app
