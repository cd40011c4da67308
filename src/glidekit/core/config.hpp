// Configuration tree and schema reader.
//
// cfg::Node is a YAML-like tree (null, scalar, sequence, map with ordered keys) in which every
// node remembers where it came from (file, line, column). io/ builds it from YAML files and
// `--set` overrides; physics modules read it through cfg::Reader, so their schemas live next
// to the code that consumes them and carry no I/O.
//
// A schema is the sequence of Reader calls a module makes:
//
//   cfg::Reader r = root.section("hull");
//   double d = r.number("diameter_m", cfg::positive());
//   double n = r.number_or("myring_n", 2.0, cfg::range(0.5, 10));
//
// Every value read is checked (type, finite, range) and errors name file:line:column, the key
// path and what was expected:  run.yaml:12:5: vehicle.hull.diameter_m: expected a positive
// number, got -0.2
// After a section has been read, ReadLog::check_unknown() reports every key no reader asked
// for, suggesting the nearest key that was asked for in the same map.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glidekit::cfg {

/// Where a node came from. `file` may be a path, "--set KEY=VALUE", or "<builtin>".
struct Mark {
  std::shared_ptr<const std::string> file;
  int line = 0;             // 1-based; 0 when unknown (e.g. a --set value)
  int column = 0;           // 1-based
  std::string str() const;  // "file:line:column" or "file"
};

class Node {
 public:
  enum class Kind { Null, Scalar, Sequence, Map };

  Node() = default;
  static Node scalar(std::string value, Mark mark, bool quoted = false);
  static Node sequence(Mark mark);
  static Node map(Mark mark);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  bool is_map() const { return kind_ == Kind::Map; }
  const Mark& mark() const { return mark_; }
  void set_mark(Mark m) { mark_ = std::move(m); }

  /// Scalar text as written; `quoted` when it was a quoted YAML string (never a number).
  const std::string& text() const { return text_; }
  bool quoted() const { return quoted_; }

  // Maps: ordered (key, value) entries; keys are unique.
  const std::vector<std::pair<std::string, Node>>& entries() const { return map_; }
  const Node* find(std::string_view key) const;
  Node* find(std::string_view key);
  /// Insert or replace; returns the stored node.
  Node& set(const std::string& key, Node value);
  bool erase(std::string_view key);

  // Sequences.
  const std::vector<Node>& items() const { return seq_; }
  std::vector<Node>& items() { return seq_; }
  void push_back(Node n) { seq_.push_back(std::move(n)); }

  /// Deep merge: maps merge key by key (overlay wins), everything else is replaced.
  void merge(const Node& overlay);

  /// Short description for error messages: "a map", "a list", "'abc'", "nothing".
  std::string describe() const;

 private:
  Kind kind_ = Kind::Null;
  Mark mark_;
  std::string text_;
  bool quoted_ = false;
  std::vector<std::pair<std::string, Node>> map_;
  std::vector<Node> seq_;
};

/// Constraint on a number: bounds and the phrase used in errors ("a positive number").
struct Num {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string expected = "a number";
};
Num any();
Num positive();                            // > 0
Num nonnegative();                         // >= 0
Num range(double lo, double hi);           // lo <= x <= hi
Num range_open_low(double lo, double hi);  // lo < x <= hi

/// Shared record of what readers asked for; used for unknown-key errors and schema dumps.
class ReadLog {
 public:
  struct Field {
    std::string path;           // "vehicle.hull.diameter_m"
    std::string expected;       // "a positive number"
    std::string default_value;  // empty when required
  };
  void requested(const Node* map, const std::string& key);
  void consumed(const Node* map, const std::string& key);
  void field(Field f);
  /// Throws InputError for the first key of a visited map that no reader asked for.
  void check_unknown(const Node& root, const std::string& root_path) const;
  const std::vector<Field>& fields() const { return fields_; }

 private:
  std::map<const Node*, std::vector<std::string>> requested_;
  std::set<std::pair<const Node*, std::string>> consumed_;
  std::vector<Field> fields_;
  std::set<std::string> field_paths_;
};

class Reader {
 public:
  /// `path` is the dotted key path of `node` ("vehicle"); `node` must outlive the reader.
  Reader(const Node& node, std::string path, std::shared_ptr<ReadLog> log = nullptr);

  const Node& node() const { return *node_; }
  const std::string& path() const { return path_; }
  std::shared_ptr<ReadLog> log() const { return log_; }
  std::string key_path(std::string_view key) const;

  bool has(std::string_view key) const;

  double number(std::string_view key, const Num& c = any());
  double number_or(std::string_view key, double fallback, const Num& c = any());
  std::optional<double> optional_number(std::string_view key, const Num& c = any());
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo,
                          std::int64_t hi);
  bool boolean(std::string_view key);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  std::optional<std::string> optional_string(std::string_view key);
  /// One of `choices`; errors list them.
  std::string choice(std::string_view key, const std::vector<std::string>& choices);
  std::string choice_or(std::string_view key, const std::vector<std::string>& choices,
                        std::string fallback);
  /// A list of numbers; `size` 0 means any non-empty length.
  std::vector<double> numbers(std::string_view key, const Num& c = any(), std::size_t size = 0);
  std::optional<std::vector<double>> optional_numbers(std::string_view key, const Num& c = any(),
                                                      std::size_t size = 0);

  /// A nested map. section() requires it; optional_section() returns nullopt when absent.
  Reader section(std::string_view key);
  std::optional<Reader> optional_section(std::string_view key);
  /// A list of maps, each read with its own Reader ("vehicle.components[2]").
  std::vector<Reader> list(std::string_view key);
  /// Raw access to a child (marks it consumed); nullptr when absent.
  const Node* raw(std::string_view key);

  /// The mark of key's value (or of this map when absent), for errors raised by consumers.
  const Mark& mark_of(std::string_view key) const;
  /// Throws InputError "<mark>: <path.key>: <message>".
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;
  /// Throws InputError "<mark>: <path>: <message>" about this map as a whole.
  [[noreturn]] void fail_here(std::string_view message) const;

 private:
  const Node* child(std::string_view key, const std::string& expected,
                    const std::string& default_value);
  double to_number(const Node& n, std::string_view key, const Num& c) const;
  std::int64_t to_integer(const Node& n, std::string_view key, std::int64_t lo, std::int64_t hi,
                          const std::string& expected) const;
  [[noreturn]] void fail_at(const Node& n, std::string_view key, std::string_view message) const;

  const Node* node_;
  std::string path_;
  std::shared_ptr<ReadLog> log_;
};

/// Parse a YAML-typed scalar as a finite or non-finite double; nullopt when not a number.
std::optional<double> parse_number(const std::string& text);
/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate nearest to `word`, when close enough to be a plausible typo.
std::optional<std::string> nearest(std::string_view word,
                                   const std::vector<std::string>& candidates);

}  // namespace glidekit::cfg
