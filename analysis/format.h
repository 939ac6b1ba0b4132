// One number into text with a printf format ("%.2f m/s"): the reports, tables, labels and exports share it.
#pragma once

#include <cstdio>
#include <string>

namespace agewalk {

inline std::string format_number(const char* printf_format, double value) {
  char b[96];
  std::snprintf(b, sizeof b, printf_format, value);
  return b;
}

}  // namespace agewalk
