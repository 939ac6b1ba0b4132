// Reading C3D files as labs write them (the C3D format, c3d.org): the three processor formats (Intel, DEC,
// SGI/MIPS), integer or float data with POINT:SCALE, residuals below 0 as gaps, analog channels interleaved
// with the points, LONG_FRAMES / TRIAL:ACTUAL_END_FIELD past 65,535 frames, labels in LABELS, LABELS2, ...,
// and every parameter kept by GROUP:NAME. Bad input is one LoadError naming the file and what is wrong.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace agewalk {

struct C3dParameter {
  int type = 0;               // -1 characters, 1 byte, 2 integer, 4 float
  std::vector<int> dims;
  std::vector<double> numbers;        // bytes, integers and floats, in order
  std::vector<std::string> strings;   // characters: one per row of the first dimension, trailing blanks cut
};

struct C3dEvent {
  std::string context, label;  // "Left", "Foot Strike"
  double time = 0;             // s
};

struct C3dFile {
  std::string processor;  // "Intel", "DEC" or "SGI/MIPS"
  bool float_data = false;
  double point_scale = 1, point_rate = 0, analog_rate = 0;
  int points = 0, analog_channels = 0, first_frame = 1;
  std::size_t frames = 0;            // held in the file
  std::size_t frames_announced = 0;  // by its header and parameters (more when the file was cut short)
  std::vector<std::string> labels;  // as written (a prefix such as "Subject:" kept)
  std::string units;                // POINT:UNITS, e.g. "mm"
  std::map<std::string, C3dParameter> parameters;  // "POINT:RATE" -> ...
  std::vector<C3dEvent> events;
  // Per frame, per point: x, y, z in `units`; NaN where the residual marks the point as missing.
  std::vector<std::vector<std::array<double, 3>>> positions;
  // Analog channels (ANALOG:LABELS, ANALOG:UNITS) and, per sample at analog_rate (analog_per_frame samples to a
  // point frame), every channel's value: (raw - ANALOG:OFFSET) x ANALOG:SCALE x ANALOG:GEN_SCALE.
  std::vector<std::string> analog_labels, analog_units;
  int analog_per_frame = 0;
  std::vector<std::vector<double>> analog;

  const C3dParameter* parameter(const std::string& group_name) const;
  std::string string_parameter(const std::string& group_name) const;  // the first string, or ""
  // Force platforms: how many (FORCE_PLATFORM:USED) and their types (2, 3, 4 ...).
  int force_platforms() const;
  std::vector<int> force_platform_types() const;
  // Metres per point unit: "m" 1, "cm" 0.01, else (mm, or nothing said) 0.001.
  double metres_per_unit() const;
  // MANUFACTURER:COMPANY and SOFTWARE, when the file says.
  std::string manufacturer() const;
};

// A force platform as the file describes it, and what it measured, per analog sample, in the lab's axes (the
// points' frame and units): the ground's force on the body (N), its centre of pressure on the plate's surface,
// and the free moment about the plate's normal (N and the point unit). The channels are read as the ground's
// force and moment on the body in the plate's axes, so that Fz is negative under a standing foot (the plate's
// z points into the floor): as the Qualisys sample's plates hold them (upward under the foot, backward at heel
// strike) and as the project's C3D export writes them. Types 2 and 4 (six channels Fx Fy Fz Mx My Mz; type 4
// through its CAL_MATRIX) and 3 (Kistler's eight). ORIGIN is the plate surface's centre from the measurement
// origin, in the plate's axes (x from corner 2 to corner 1, y from corner 4 to corner 1, z = x cross y).
struct ForcePlate {
  int type = 0;
  std::array<std::array<double, 3>, 4> corners{};  // lab, point units
  std::array<double, 3> origin{};                   // ORIGIN, plate axes
  std::vector<std::array<double, 3>> force, cop;    // per analog sample; the centre of pressure NaN below 10 N
  std::vector<double> free_moment;                  // about the plate's normal out of the floor (-z)
};
// Throws LoadError naming the file and the parameter missing or the type not read.
std::vector<ForcePlate> force_plates(const C3dFile& c3d, const std::string& name);

// `name` names the file in errors. Throws LoadError.
C3dFile read_c3d_file(const std::string& bytes, const std::string& name);

// A label without its subject prefix ("Daphnee:ASISr" -> "ASISr").
std::string bare_label(const std::string& label);

}  // namespace agewalk
