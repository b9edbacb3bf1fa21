#pragma once
// Reading a case file key by key so that every mistake gets one clear message naming
// file:line:column, the key path and what was expected (DEVELOPERS.md, issue 2). Each table is
// read through a TableReader that records which keys were used; finish() then rejects the rest
// as unknown keys, with the closest known key as a suggestion. Keys set from the command line
// (--set) have no source position; they are named as such.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace proppant::app {

struct CaseSource {
  std::string file;                 // path as the user gave it
  std::set<std::string> overridden; // key paths set with --set
};

class TableReader {
 public:
  TableReader(const toml::table& t, std::string path, const CaseSource& src);

  bool has(const std::string& key) const { return table_.contains(key); }
  // The raw node (marks the key as used), for values that may take several types.
  const toml::node* get(const std::string& key) { return node(key); }

  // Numbers: integers are accepted where reals are expected. Ranges are closed unless
  // `open_low` (value must be > lo).
  double real(const std::string& key, std::optional<double> def, double lo, double hi,
              const std::string& unit, bool open_low = false);
  std::optional<double> opt_real(const std::string& key, double lo, double hi,
                                 const std::string& unit, bool open_low = false);
  long long integer(const std::string& key, std::optional<long long> def, long long lo, long long hi);
  bool boolean(const std::string& key, std::optional<bool> def);
  std::string string(const std::string& key, std::optional<std::string> def);
  std::string choice(const std::string& key, std::optional<std::string> def,
                     const std::vector<std::string>& allowed);
  std::vector<double> reals(const std::string& key, std::size_t count, const std::string& unit);
  std::vector<long long> integers(const std::string& key, std::size_t count, long long lo, long long hi);

  std::optional<TableReader> table(const std::string& key);
  // Array of tables ([[key]]); empty if absent.
  std::vector<TableReader> tables(const std::string& key);

  // Rejects keys never asked for. Call after reading every key the schema knows; `known` adds
  // keys that are valid but were not read in this configuration (for suggestions and to accept them).
  void finish(const std::vector<std::string>& also_known = {});

  // Error at a key of this table (or at the table itself when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : key.empty() ? path_ : path_ + "." + key;
  }

 private:
  const toml::node* node(const std::string& key);
  std::string where(const toml::node* n, const std::string& key) const;
  [[noreturn]] void type_error(const std::string& key, const toml::node& n, const std::string& expected) const;

  const toml::table& table_;
  std::string path_;
  const CaseSource& src_;
  std::set<std::string> used_;
};

// Parses a case file (throws InputError with file:line:column on syntax errors) and applies the
// --set overrides ("a.b.c=value"; the value is read as TOML, else as a string; an index selects an
// element of an array of tables: "boundaries.inlet.0.velocity=0.44").
toml::table parse_case(const std::string& path, const std::vector<std::string>& overrides,
                       CaseSource& src);

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace proppant::app
