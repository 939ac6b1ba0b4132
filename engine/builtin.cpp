#include "engine/builtin_data.h"
#include "engine/error.h"

namespace agewalk::builtin {

std::vector<std::string> names(std::string_view suffix) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < embedded_file_count(); ++i) {
    const std::string_view n = embedded_file_name(i);
    if (n.size() > suffix.size() && n.substr(n.size() - suffix.size()) == suffix)
      out.emplace_back(n.substr(0, n.size() - suffix.size()));
  }
  return out;
}

std::string_view text(std::string_view name, std::string_view suffix, const char* key, const char* kind) {
  const std::string_view t = embedded_file(std::string(name) + std::string(suffix));
  if (t.empty()) {
    std::string known;
    for (const auto& n : names(suffix)) known += (known.empty() ? "" : ", ") + n;
    throw LoadError("", key, "no built-in " + std::string(kind) + " named '" + std::string(name) +
                                 "'; built-in: " + known + ", or a path to a file");
  }
  return t;
}

bool is_path(std::string_view s) { return s.find('/') != std::string_view::npos || s.find(".json") != std::string_view::npos; }

}  // namespace agewalk::builtin
