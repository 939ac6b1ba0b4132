// The lab-file importer: the C3D reader, the force platforms computed from what it read, and the walk
// measured from its markers with each built-in marker set.
#include "analysis/c3d_file.h"
#include "analysis/marker_gait.h"
#include "fuzz_common.h"

namespace {
void import(const std::string& text) {
  const agewalk::C3dFile c = agewalk::read_c3d_file(text, "fuzz.c3d");
  (void)agewalk::force_plates(c, "fuzz.c3d");
  static const std::vector<agewalk::MarkerSet> sets = agewalk::builtin_marker_sets();
  for (const agewalk::MarkerSet& s : sets) try {
      (void)agewalk::gait_from_markers(c, s, "fuzz.c3d");
    } catch (const agewalk::LoadError&) {
    }
}
}  // namespace

AGEWALK_FUZZ_TARGET(import(text))
