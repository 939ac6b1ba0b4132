#include "engine/age_model.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace agewalk {

Profile blend(const Profile& a, const Profile& b, double w) {
  std::set<double> rvs;
  for (const auto& k : a.keys()) rvs.insert(k.rv);
  for (const auto& k : b.keys()) rvs.insert(k.rv);
  std::vector<ProfileKey> keys;
  for (double rv : rvs) {
    const Personification pa = a.at(rv), pb = b.at(rv);
    ProfileKey k;
    k.rv = rv;
    for (std::size_t d = 0; d < kDofCount; ++d) {
      k.values.scale[d] = (1 - w) * pa.scale[d] + w * pb.scale[d];
      k.values.offset[d] = (1 - w) * pa.offset[d] + w * pb.offset[d];
    }
    k.values.stance_offset = (1 - w) * pa.stance_offset + w * pb.stance_offset;
    k.values.stride_time_cv = (1 - w) * pa.stride_time_cv + w * pb.stride_time_cv;
    keys.push_back(k);
  }
  Profile p;
  p.set_keys(keys);
  return p;
}

const AgeModel& AgeModel::builtin() {
  static const AgeModel model = [] {
    AgeModel m;
    m.anchors_ = {{40.0, Profile::builtin("young")},
                  {66.0, Profile::builtin("stage1")},
                  {79.0, Profile::builtin("stage2")},
                  {95.0, Profile::builtin("stage3")}};
    return m;
  }();
  return model;
}

Profile AgeModel::profile_for(double age) const {
  Profile p;
  if (age <= anchors_.front().age) {
    p = anchors_.front().profile;
  } else if (age >= anchors_.back().age) {
    p = anchors_.back().profile;
  } else {
    std::size_t i = 1;
    while (anchors_[i].age < age) ++i;
    const Anchor& a = anchors_[i - 1];
    const Anchor& b = anchors_[i];
    p = blend(a.profile, b.profile, (age - a.age) / (b.age - a.age));
  }
  char name[64];
  std::snprintf(name, sizeof name, "age-%g", age);
  p.set_name(name);
  p.set_description("Age profile for " + std::string(name + 4) + " years, " + stage_name(age) +
                    ", interpolated between the built-in stage profiles.");
  return p;
}

std::string AgeModel::stage_name(double age) {
  if (age < 60) return "young adult";
  if (age < 72) return "stage 1 (60-72)";
  if (age < 86) return "stage 2 (72-86)";
  return "stage 3 (86-104)";
}

}  // namespace agewalk
