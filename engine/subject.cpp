#include "engine/subject.h"

#include "engine/age_model.h"

#include <algorithm>

namespace agewalk {

double ResolvedSubject::speed_at(double t) const {
  const SpeedSpec& sp = subject.speed;
  switch (sp.kind) {
    case SpeedSpec::Kind::Value: return sp.value;
    case SpeedSpec::Kind::Preferred: return preferred_speed;
    case SpeedSpec::Kind::Ramp: {
      const double w = sp.duration > 0 ? std::clamp(t / sp.duration, 0.0, 1.0) : 1.0;
      return sp.from + w * (sp.to - sp.from);
    }
  }
  return preferred_speed;
}

ResolvedSubject resolve(const Subject& s, const SpeedLaw& law) {
  ResolvedSubject r{s, Body::from_height(s.height, s.leg_length), Profile::identity(), "", 0, law.name()};
  r.preferred_speed = law.speed(s.age, s.sex);
  if (s.gait.empty()) {
    r.profile = AgeModel::builtin().profile_for(s.age);
    r.profile_source = "age model, " + AgeModel::stage_name(s.age);
  } else {
    r.profile = Profile::named_or_file(s.gait);
    r.profile_source = s.gait;
  }
  return r;
}

}  // namespace agewalk
