#include "engine/pattern.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET({
  const agewalk::Pattern p = agewalk::Pattern::from_json_text(text, "fuzz.pattern.json");
  for (double rv : {0.1, 1.0, 2.5}) (void)p.evaluate(agewalk::Dof::HipFlexion, rv, 0.6, 0.3);
})
