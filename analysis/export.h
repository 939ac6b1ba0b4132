// Writers of what a user takes away: metrics (table, CSV, JSON), curves (CSV, JSON), time series (CSV),
// BVH, OpenSim .mot and C3D; and readers of BVH, .mot and C3D, so that every export is checked by
// reading it back. Writers return the bytes; callers save them with write_file_atomic.
#pragma once

#include "analysis/study.h"

#include <map>
#include <string>
#include <vector>

namespace agewalk {

std::string metrics_json(const StudyResult& r);
std::string metrics_csv(const StudyResult& r);
std::string metrics_table(const StudyResult& r);
std::string curves_csv(const StudyResult& r);
std::string curves_json(const StudyResult& r);
std::string timeseries_csv(const SubjectResult& s);

// BVH: the LOA1 hierarchy in centimetres, HumanoidRoot with translation, ZXY Euler channels.
std::string bvh(const SubjectResult& s);
struct BvhData {
  std::vector<std::string> joints;          // in file order
  std::vector<std::vector<std::string>> channels;
  std::vector<std::array<double, 3>> offsets;
  int frames = 0;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;  // frames x all channels
};
BvhData read_bvh(const std::string& text);

// OpenSim motion file with gait2392 coordinate names and signs (knee_angle negative in flexion,
// pelvis_tilt positive backwards).
std::string mot(const SubjectResult& s);
// OpenSim external loads (.mot): each foot's ground reaction force (N), its point of application on the
// floor (m) and torque (N m; 0: the free moment is not estimated), per frame, in OpenSim's ground frame
// (x forward, y up, z right), with the identifiers an ExternalLoads file names: r_ground_force_v[xyz],
// r_ground_force_p[xyz], r_ground_torque_[xyz], and l_... for the left foot. Forces are the kinetics
// estimated from the motion times the subject's body mass (body_mass).
std::string grf_mot(const SubjectResult& s);
struct MotData {
  int rows = 0, columns = 0;
  bool in_degrees = false;
  std::vector<std::string> labels;
  std::vector<std::vector<double>> data;
};
MotData read_mot(const std::string& text);

// C3D (Intel, float data): joint centres as points (mm), Plug-in-Gait-style angle points (degrees) and gait
// events in the EVENT group. LPelvisAngles/RPelvisAngles carry tilt, obliquity and rotation (x, y, z); the
// leg angles (LHipAngles, LKneeAngles, LAnkleAngles, ...) carry flexion in x only, with y and z 0: a trial
// records the legs' sagittal angles (the model has no hip abduction or leg rotation degrees of freedom).
std::string c3d(const SubjectResult& s);
struct C3dData {
  int points = 0, first_frame = 0, last_frame = 0;
  float scale = 0, rate = 0;
  std::vector<std::string> labels;
  std::vector<std::vector<std::array<float, 4>>> frames;  // frame x point x (x, y, z, residual)
  std::vector<std::string> event_contexts, event_labels;
  std::vector<float> event_times;
  std::map<std::string, std::vector<std::string>> strings;  // GROUP:PARAM -> strings, for tests
};
C3dData read_c3d(const std::string& bytes);

}  // namespace agewalk
