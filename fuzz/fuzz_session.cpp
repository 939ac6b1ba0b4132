#include "analysis/session.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET(agewalk::Session::from_json_text(text, "fuzz.agewalk.json").to_json_text())
