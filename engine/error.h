// The one error type of every loader: a sentence naming the file, the key and the allowed range.
#pragma once

#include <stdexcept>
#include <string>

namespace agewalk {

class LoadError : public std::runtime_error {
 public:
  LoadError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(compose(file, key, what)), file_(file), key_(key), detail_(what) {}
  ~LoadError() override;  // out of line: one type identity across libraries and sanitizer builds
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }  // what is wrong, without the file and the key

 private:
  static std::string compose(const std::string& file, const std::string& key, const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!key.empty()) s += ": key '" + key + "'";
    return s + ": " + what;
  }
  std::string file_, key_, detail_;
};

}  // namespace agewalk
