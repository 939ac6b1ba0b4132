#include "engine/speed_law.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET({
  const agewalk::SpeedLaw l = agewalk::SpeedLaw::from_json_text(text, "fuzz.speed-law.json");
  for (double age : {0.0, 30.0, 75.0, 120.0}) (void)l.speed(age, agewalk::Sex::Male);
})
