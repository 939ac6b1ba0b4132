#include "analysis/export.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET((void)agewalk::read_c3d(text))
