// Strict reading of our JSON files: every access names its key path, so that a bad file is refused
// with one sentence saying which file, which key and what is allowed.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <initializer_list>
#include <string>
#include <string_view>

namespace agewalk {

// Parses text as JSON; a syntax error becomes a LoadError naming the line, column and the last key.
nlohmann::json parse_json(std::string_view text, const std::string& file);

// Reads a whole file (refusing directories, missing files and files over max_bytes).
std::string read_text_file(const std::string& path, std::size_t max_bytes = 16u << 20);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string file, std::string path = {});

  const nlohmann::json& json() const { return *j_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  bool has(std::string_view key) const;
  JsonReader at(std::string_view key) const;  // required member
  JsonReader at(std::size_t i) const;         // array element
  std::size_t size() const;                   // array length

  void expect_object() const;
  void expect_array(std::size_t min_size = 0, std::size_t max_size = 1u << 20) const;
  // Refuses members not in the list, naming the first unknown one and the allowed ones.
  void allow_only(std::initializer_list<std::string_view> keys) const;
  // The "format" member must be exactly `format` ("agewalk-pattern/1").
  void expect_format(const char* format) const;
  // The top of one of our data files: an object of only `keys` whose "format" is `format`.
  static JsonReader top(const nlohmann::json& j, const std::string& file, const char* format,
                        std::initializer_list<std::string_view> keys);

  double number(double lo, double hi, bool lo_open = false) const;
  double number(std::string_view key, double lo, double hi, bool lo_open = false) const;
  double number_or(std::string_view key, double fallback, double lo, double hi) const;
  int integer(std::string_view key, int lo, int hi) const;
  std::string string() const;
  std::string string(std::string_view key) const;
  bool boolean() const;  // true or false
  std::string string_or(std::string_view key, const std::string& fallback) const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string child(std::string_view key) const;
  const nlohmann::json* j_;
  std::string file_;
  std::string path_;
};

std::string format_number(double v);

// A number written in decimals ("1.3", "-2", "1e-3") and nothing else, finite, into v: strtod alone also reads
// hexadecimal ("0x20" is 32), "inf", "nan" and leading blanks. For numbers typed on a command line or in a
// field of text.
bool parse_decimal(const std::string& text, double& v);

// "a session" for "agewalk-session/1": the project's file kinds by their format, or nullptr.
const char* kind_of_format(const std::string& format);

}  // namespace agewalk
