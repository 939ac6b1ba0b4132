#include "engine/profile.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET({
  const agewalk::Profile p = agewalk::Profile::from_json_text(text, "fuzz.gait.json");
  (void)p.at(1.0);
  (void)agewalk::Profile::from_json_text(p.to_json_text(), "again.gait.json");
})
