// A parameter set in the style of deal.II's ParameterHandler, without deal.II (dem/ must not need
// it): every parameter is declared once with its default, valid range, unit and doc string; a
// file in a flat TOML subset ("[section]" headers, "key = value", '#' comments) overrides them;
// the set writes itself back, commented, next to every result ("used parameters").
#pragma once

#include "ccnbd/core/numbers.hpp"

#include <map>
#include <string>
#include <vector>

namespace ccnbd
{
class ParameterSet
{
public:
  enum class Kind
  {
    real,
    integer,
    text
  };

  struct Entry
  {
    std::string              name; ///< "section.key"
    Kind                     kind = Kind::real;
    double                   number = 0;
    std::string              text;
    Range                    range;
    std::vector<std::string> choices; ///< for text entries; empty = any
    std::string              unit;
    std::string              doc;
    bool                     set_by_file = false;
  };

  explicit ParameterSet(std::string title) : title_(std::move(title)) {}

  void declare_real(const std::string& name,
                    double             default_value,
                    Range              range,
                    const std::string& unit,
                    const std::string& doc);
  void declare_integer(const std::string& name,
                       long               default_value,
                       Range              range,
                       const std::string& doc);
  void declare_text(const std::string&              name,
                    const std::string&              default_value,
                    const std::vector<std::string>& choices,
                    const std::string&              doc);

  /// Reads overrides from a file. Throws InputError naming file, line, key, value and range.
  /// The file is TOML (toml++: quoted or literal strings, integers and floats with `_`,
  /// booleans, dotted keys, sections, inline tables; arrays are refused, each entry holds one
  /// value), or the flat subset of earlier versions, whose text values may be bare words
  /// (`shape = ccnbd`): a file that TOML does not accept but the subset does is read as the
  /// subset, to the same values as before.
  void parse_file(const std::string& path);
  void parse_text(const std::string& text, const std::string& path);
  /// The same, each syntax alone (tests; parse_text tries TOML first).
  void parse_toml(const std::string& text, const std::string& path);
  void parse_flat(const std::string& text, const std::string& path);
  /// Sets one value from text ("section.key", "value"), validated as in a file.
  void set(const std::string& name, const std::string& value, const std::string& where = "");

  double      real(const std::string& name) const;
  long        integer(const std::string& name) const;
  std::string text(const std::string& name) const;

  /// The whole set as a commented file that parse_file() reads back to the same values.
  std::string to_string() const;
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string&        title() const { return title_; }

private:
  const Entry& find(const std::string& name, Kind kind) const;
  Entry&       entry(const std::string& name, const std::string& prefix);
  bool         apply_toml(const std::string& text, const std::string& path, std::string& syntax_error);
  /// A number from a file; `shown` is its text in the file, for the messages.
  void set_number(const std::string& name, double v, const std::string& shown, const std::string& where);
  void set_text(const std::string& name, const std::string& v, const std::string& where);
  std::vector<Entry>                 entries_;
  std::map<std::string, std::size_t> index_;
  std::string                        title_;
};

/// Command-line overrides "key=value" (`--set`, the report's `--isok-set`, ...): keys of section
/// mesh go to `mesh`, the others to `main`, each validated as in a file (ParameterSet::set with
/// `option` as the place). Returns the keys in order. InputError naming `option`, the entry and
/// `example` (when given) for an entry that is not key=value.
std::vector<std::string> apply_key_values(const std::vector<std::string>& sets,
                                          ParameterSet&                   main,
                                          ParameterSet&                   mesh,
                                          const std::string&              option,
                                          const std::string&              example = "");
} // namespace ccnbd
