// The age model: stage profiles (gait files) anchored at ages, interpolated so that any age gives a
// profile. The stages are data, so an aged profile can be edited, saved and reloaded like any gait file.
#pragma once

#include "engine/profile.h"

#include <string>
#include <vector>

namespace agewalk {

// Values of a and b mixed: (1 - w) a + w b at every key velocity of either.
Profile blend(const Profile& a, const Profile& b, double w);

class AgeModel {
 public:
  struct Anchor {
    double age;
    Profile profile;
  };
  // Young adults (to 40 years), stage 1 (anchored at 66, the middle of 60-72), stage 2 (79, of 72-86) and
  // stage 3 (95, of 86-104) after Shumway-Cook & Woollacott 1995; the built-in stage gait files.
  static const AgeModel& builtin();

  // The profile for an age, interpolated linearly between the two nearest anchors.
  Profile profile_for(double age) const;
  // Which stage an age falls in, for display: "young adult", "stage 1 (60-72)", ...
  static std::string stage_name(double age);
  const std::vector<Anchor>& anchors() const { return anchors_; }

 private:
  std::vector<Anchor> anchors_;
};

}  // namespace agewalk
