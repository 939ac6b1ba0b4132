// The contract every parser is fuzzed against: any input either parses or is refused with a LoadError;
// nothing else may escape (a crash, a sanitizer report, another exception type, a hang).
#pragma once

#include "engine/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

#define AGEWALK_FUZZ_TARGET(body)                                                 \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    const std::string text(reinterpret_cast<const char*>(data), size);            \
    try {                                                                         \
      body;                                                                       \
    } catch (const agewalk::LoadError&) {                                         \
    }                                                                             \
    return 0;                                                                     \
  }
