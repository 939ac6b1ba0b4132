// The lab-file importer: the C3D reader and the force platforms computed from what it read.
#include "analysis/c3d_file.h"
#include "fuzz_common.h"
AGEWALK_FUZZ_TARGET((void)agewalk::force_plates(agewalk::read_c3d_file(text, "fuzz.c3d"), "fuzz.c3d"))
