// A contact sheet of the feet over one stride: frame after frame, side on, each subject's legs from the knee
// down with the floor, every foot point that touches it (within 5 mm) marked. For looking at what the foot
// lock does where people look first: heel strike, roll-over, toe off and the swing foot's clearance.
// Drawn with OpenCV, no X server needed.
#pragma once

#include "analysis/study.h"

#include <string>

namespace agewalk {

struct ContactSheetOptions {
  int frames = 24;        // pictures per subject, evenly over one stride from a right heel strike
  int columns = 8;
  int cell_width = 260, cell_height = 190;
  int stride = 2;         // which recorded stride (0 = the first after the warm-up)
};

// PNG bytes of the sheet, one block of rows per subject. Throws std::invalid_argument for a study whose
// subjects have no complete stride.
std::string contact_sheet_png(const StudyResult& study, const ContactSheetOptions& options = {});

// Writes it (temporary file, then rename).
void write_contact_sheet(const StudyResult& study, const std::string& path, const ContactSheetOptions& options = {});

}  // namespace agewalk
